#!/usr/bin/env python3
"""How many garments under ~ 0.95 would pass if their cuff pairs were right (RESULTS "Session 37").

  build/seamnet eval stitches --data /tmp/data/gcd-2682 --split splits/split.json --part val -j 2 \
    --anonymise 1 --by-names --models models --json gcd.json
  python3 docs/results/trials/session37_cuffs.py gcd.json

Per garment, `garments_by_names` holds the ground-truth and predicted samples of each pair of piece
kinds and how many are right. A garment counts when adding back the wrong samples of its pairs whose
names contain `cuff` brings its sample share right to 0.95 or more (the success threshold; the
share pools both sides, as point F1 does when precision and recall are close).
"""
import json
import sys


def main(path):
    d = json.load(open(path))
    names, scores = d['garments_by_names'], d['garments_interchangeable']
    under, passing = 0, []
    for garment, score in sorted(scores.items()):
        if score >= 0.95:
            continue
        under += 1
        rows = names[garment]
        total = sum(r['gt_samples'] + r['predicted_samples'] for r in rows)
        right = sum(r['gt_right'] + r['predicted_right'] for r in rows)
        cuff = sum(r['gt_samples'] - r['gt_right'] + r['predicted_samples'] - r['predicted_right']
                   for r in rows if any('cuff' in n for n in r['names']))
        if cuff > 0 and (right + cuff) / total >= 0.95:
            passing.append((garment.split('/')[-1].split('_spec')[0], round(score, 3)))
    print(f'{under} garments under 0.95, {len(passing)} would pass with their cuff pairs right')
    for g, s in passing:
        print(f'  {g} {s}')


if __name__ == '__main__':
    main(sys.argv[1])
