#!/usr/bin/env python3
"""Session-14 counts quoted in docs/RESULTS.md "Session 14".

pants DIR...          back vs front trouser areas (polygon of the vertices) over the first 1,500
                      gcd and 1,000 gc-mean patterns: python3 session14_counts.py pants
                      /tmp/data/gcd-2682 /tmp/data/gc-mean-1996
stitches OLD NEW      stitch counts per predicted DXF file in two `predict ../shared/data/dxf -o DIR`
                      folders (e.g. with and without --no-convention)."""
import glob, json, os, sys

def area(vs):
    return abs(sum(vs[i][0] * vs[(i + 1) % len(vs)][1] - vs[(i + 1) % len(vs)][0] * vs[i][1] for i in range(len(vs))) / 2)

if sys.argv[1] == 'pants':
    files = sorted(glob.glob(sys.argv[2] + '/*.json'))[:1500] + sorted(glob.glob(sys.argv[3] + '/*.json'))[:1000]
    ratios = []
    for f in files:
        panels = json.load(open(f))['pattern']['panels']
        if 'pant_b_l' in panels and 'pant_f_l' in panels:
            ratios.append(area(panels['pant_b_l']['vertices']) / area(panels['pant_f_l']['vertices']))
    print(len(ratios), 'pants; back larger in', sum(r > 1 for r in ratios), '; smallest back/front', min(ratios))
else:
    old, new = sys.argv[2], sys.argv[3]
    for f in sorted(os.listdir(old)):
        if not f.endswith('.json'):
            continue
        a, b = json.load(open(os.path.join(old, f))), json.load(open(os.path.join(new, f)))
        print(f"{f:40s} {len(a['pattern'].get('stitches', [])):4d} -> {len(b['pattern'].get('stitches', [])):4d}",
              'same' if a == b else 'changed')
