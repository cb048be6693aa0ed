#!/usr/bin/env python3
"""Where the wrong point samples are: sums `SEAMNET_DEBUG_POINTS=1` output of `eval stitches` by
kind of panel pair and by how far the predicted partner is from the true one.

  SEAMNET_DEBUG_POINTS=1 build/seamnet eval stitches --data /tmp/data/gcd-2682 \
    --split splits/split.json --part val -j 1 --anonymise 1 --by-names --models models 2> points.log
  python3 docs/results/trials/session34_points.py points.log

Each debug line is one seam side (ground truth: `missed`, predicted: `false`) with samples scored
wrong after the renaming of interchangeable panels: unpartnered (no predicted partner on that
panel) or misaligned (a partner, more than 2 cm from the true point). -j 1 keeps a garment's lines
together; --by-names prints the panel names.
"""
import collections
import re
import sys


def kind(name):
    name = re.sub(r'(^|_)(left|right)(_|$)', r'\1', name)
    name = re.sub(r'_(l|r)(_|$)', r'\2', name)
    name = re.sub(r'_(f|b)$', '', name)
    name = re.sub(r'_(l|r)$', '', name)
    return name.strip('_')


def main(path):
    names, garment = {}, None
    misaligned, unpartnered = collections.Counter(), collections.Counter()
    examples = collections.defaultdict(set)
    line_re = re.compile(r'points (missed|false) (panel_\d+) \[.*\] -> (panel_\d+): (\d+) / (\d+) wrong '
                         r'\((\d+) unpartnered, mean (-?[\d.]+) cm\)')
    for line in open(path):
        if line.startswith('points garment'):
            garment, names = line.split()[2].split('/')[-1].split('_spec')[0], {}
            continue
        m = re.match(r'points name (panel_\d+) (\S+)', line)
        if m:
            names[m.group(1)] = m.group(2)
            continue
        m = line_re.match(line)
        if not m:
            continue
        side, a, b = m.group(1), kind(names.get(m.group(2), '?')), kind(names.get(m.group(3), '?'))
        wrong, none, dist = int(m.group(4)), int(m.group(6)), float(m.group(7))
        pair = f'{a} - {b}'
        if wrong > none:
            band = '2-4 cm' if dist < 4 else ('4-8 cm' if dist < 8 else '8+ cm')
            misaligned[(side, pair, band)] += wrong - none
            examples[(side, pair, band)].add(garment)
        unpartnered[(side, pair)] += none
    print('misaligned samples (side, pair, distance): count, garments')
    for key, n in misaligned.most_common(25):
        print(f'{n:6d}  {key}  {sorted(examples[key])[:4]}')
    print('unpartnered samples (side, pair): count')
    for key, n in unpartnered.most_common(20):
        print(f'{n:6d}  {key}')


if __name__ == '__main__':
    main(sys.argv[1])
