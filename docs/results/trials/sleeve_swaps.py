#!/usr/bin/env python3
"""Are torso–sleeve seams missed or given to the sleeve's other half? A diagnostic, not the product.

Usage:
  seamnet predict IN_DIR -o OUT_DIR -j 2      # IN_DIR: GarmentCode patterns with stitches (file order)
  python3 sleeve_swaps.py IN_DIR OUT_DIR

For every ground-truth pair (torso panel, sleeve half) — panels named *torso* and *sleeve* (not
*cuff*) — it looks at the sleeve halves the prediction sews that torso to: the true half ("right"),
the same sleeve's other half ("front/back swapped"), the other sleeve's half of the same side
("left/right swapped"), another one, or none.
"""
import collections
import json
import os
import sys


def main(in_dir, out_dir):
    count = collections.Counter()
    for f in sorted(os.listdir(in_dir)):
        if not f.endswith(".json"):
            continue
        out = os.path.join(out_dir, f[: -len(".json")] + "_stitched.json")
        if not os.path.exists(out):
            continue
        gt = json.load(open(os.path.join(in_dir, f)))["pattern"]
        pred = json.load(open(out))["seamnet"]
        truth = {tuple(sorted((s[0]["panel"], s[1]["panel"]))) for s in gt["stitches"]}
        got = {tuple(sorted((s["a"]["panel"], s["b"]["panel"]))) for s in pred["seams"]}
        torsos = [n for n in gt["panels"] if "torso" in n]
        halves = [n for n in gt["panels"] if "sleeve" in n and "cuff" not in n]
        for t in torsos:
            sewn = [h for h in halves if tuple(sorted((t, h))) in got]
            for h in halves:
                if tuple(sorted((t, h))) not in truth:
                    continue
                if h in sewn:
                    count["right"] += 1
                elif not sewn:
                    count["torso sewn to no sleeve half"] += 1
                elif any(o[:-2] == h[:-2] for o in sewn):
                    count["front/back swapped"] += 1
                elif any(o.replace("left", "right") == h.replace("left", "right") for o in sewn):
                    count["left/right swapped"] += 1
                else:
                    count["another half"] += 1
    for k, n in count.most_common():
        print(f"{k:>30}  {n}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
