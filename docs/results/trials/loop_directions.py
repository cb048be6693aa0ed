#!/usr/bin/env python3
"""GarmentCode's loop directions: which pieces run clockwise, and which seams join pieces of one
loop direction. A diagnostic behind the loop-direction steps of the predictor, not the product.

Usage:
  python3 loop_directions.py DIR [N]     # DIR: GarmentCode patterns with stitches; the first N files (800)

Prints (1) per panel name (digits replaced by #) how many panels run counter-clockwise and
clockwise (signed area of the vertex polygon), and (2) per kind of seam (by panel name: torso,
sleeve, cuff, collar, waistband, skirt, pants) the stitched length (chords of the edges) joining
panels of the same and of opposite loop direction.
"""
import collections
import json
import math
import os
import re
import sys

KINDS = ["cuff_skirt", "cuff", "sleeve", "torso", "collar", "wb", "skirt", "pant"]


def signed_area(v):
    return sum(v[i][0] * v[(i + 1) % len(v)][1] - v[(i + 1) % len(v)][0] * v[i][1] for i in range(len(v))) / 2


def kind(name):
    return next((k for k in KINDS if k in name), "other")


def main(folder, limit):
    by_name, by_seam = collections.Counter(), collections.Counter()
    files = [f for f in sorted(os.listdir(folder)) if f.endswith(".json")][:limit]
    for f in files:
        pattern = json.load(open(os.path.join(folder, f)))["pattern"]
        ccw = {n: signed_area(p["vertices"]) > 0 for n, p in pattern["panels"].items()}
        for n in pattern["panels"]:
            by_name[(re.sub(r"\d+", "#", n), ccw[n])] += 1
        for s in pattern["stitches"]:
            a, b = s[0]["panel"], s[1]["panel"]
            if a == b:
                continue
            p = pattern["panels"][a]
            e = p["edges"][s[0]["edge"]]["endpoints"]
            length = math.dist(p["vertices"][e[0]], p["vertices"][e[1]])
            by_seam[(tuple(sorted((kind(a), kind(b)))), ccw[a] == ccw[b])] += length
    print(f"{len(files)} patterns\n\npanel name                     ccw     cw")
    names = sorted({k for k, _ in by_name}, key=lambda k: -(by_name[(k, True)] + by_name[(k, False)]))
    for n in names:
        print(f"{n:<28} {by_name[(n, True)]:6d} {by_name[(n, False)]:6d}")
    print("\nseam (by panel kinds)        same cm   opposite cm   same share")
    for k in sorted({k for k, _ in by_seam}):
        same, opp = by_seam[(k, True)], by_seam[(k, False)]
        print(f"{k[0] + ' – ' + k[1]:<26} {same:9.0f} {opp:12.0f} {same / (same + opp):10.2f}")


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 800)
