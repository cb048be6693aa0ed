#!/usr/bin/env python3
"""Counts the patterns with trouser cuffs whose back leg is sewn to a front cuff piece (a ring tail).

Usage: python3 docs/results/trials/session29_cuff_tails.py /tmp/data/gcd-2682 [/tmp/data/gc-mean-1996 …]
Prints, per corpus folder, how many patterns with a `pant_l_cuff…` panel have a stitch between
`pant_b_l` and a cuff piece whose name ends in `_f` (tail) and how many do not.
"""
import glob
import json
import sys

for corpus in sys.argv[1:]:
    tail = no_tail = 0
    for path in glob.glob(f"{corpus}/**/*_specification.json", recursive=True):
        pattern = json.load(open(path))["pattern"]
        if not any("pant_l_cuff" in name for name in pattern["panels"]):
            continue
        pairs = {frozenset((s[0]["panel"], s[1]["panel"])) for s in pattern.get("stitches", [])}
        if any("pant_b_l" in p and any("cuff" in n and n.endswith("_f") for n in p) for p in pairs):
            tail += 1
        else:
            no_tail += 1
    print(f"{corpus}: {tail} with a tail, {no_tail} without")
