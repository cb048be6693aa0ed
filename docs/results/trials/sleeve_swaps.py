#!/usr/bin/env python3
"""Are torso–sleeve seams missed or given to the sleeve's other half? A diagnostic, not the product.

Usage:
  seamnet predict IN_DIR -o OUT_DIR -j 2      # IN_DIR: GarmentCode patterns with stitches (file order)
  python3 sleeve_swaps.py IN_DIR OUT_DIR

For every ground-truth pair (torso panel, sleeve half) — panels named *torso* and *sleeve* (not
*cuff*) — sewn along at least MIN_CM (chords of the stitched edges; GarmentCode often sews the
last centimetre of a front armhole to the back half, and those short pieces are left out) it looks
at the sleeve halves the prediction sews that torso to: the true half ("right"), the same sleeve's
other half ("front/back swapped"), the other sleeve's half of the same side ("left/right
swapped"), another one, or none.
"""
import collections
import json
import math
import os
import sys

MIN_CM = 3.0


def chord(panel, edge):
    v = panel["vertices"]
    a, b = panel["edges"][edge]["endpoints"][:2]
    return math.dist(v[a], v[b])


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
        sewn_cm = collections.Counter()
        for s in gt["stitches"]:
            sewn_cm[tuple(sorted((s[0]["panel"], s[1]["panel"])))] += chord(gt["panels"][s[0]["panel"]], s[0]["edge"])
        truth = {k for k, v in sewn_cm.items() if v >= MIN_CM}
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
