#!/usr/bin/env python3
"""Which sewn panel pairs does `seamnet predict` miss? A diagnostic, not part of the product.

Usage:
  seamnet predict IN_DIR -o OUT_DIR -j 2          # IN_DIR: GarmentCode patterns with stitches
  python3 pair_recall.py IN_DIR OUT_DIR

For every ground-truth sewn pair of different panels (by panel name) it checks whether the
prediction has at least one seam between the two panels, and groups the counts by the pair of
predicted labels. It also lists predicted pairs that are not sewn, and the stage-1 probability of
each missed pair (the `seamnet.pairs` field of the output).
"""
import collections
import json
import os
import sys


def main(in_dir, out_dir):
    missed, total, false = collections.Counter(), collections.Counter(), collections.Counter()
    for f in sorted(os.listdir(in_dir)):
        if not f.endswith(".json"):
            continue
        stem = f[: -len(".json")]
        out = os.path.join(out_dir, stem + "_stitched.json")
        if not os.path.exists(out):
            continue
        gt_pattern = json.load(open(os.path.join(in_dir, f)))["pattern"]
        pred = json.load(open(out))["seamnet"]
        gt = {tuple(sorted((s[0]["panel"], s[1]["panel"]))) for s in gt_pattern["stitches"] if s[0]["panel"] != s[1]["panel"]}
        got = {tuple(sorted((s["a"]["panel"], s["b"]["panel"]))) for s in pred["seams"] if s["a"]["panel"] != s["b"]["panel"]}
        label = {k: v["label"] for k, v in pred["panels"].items()}
        prob = {tuple(sorted(p["panels"])): p["probability"] for p in pred["pairs"]}
        for e in gt:
            key = tuple(sorted((label[e[0]], label[e[1]])))
            total[key] += 1
            if e not in got:
                missed[key] += 1
                print(f"missed {stem} {e[0]} – {e[1]}  stage-1 p {prob.get(e, -1):.3f}")
        for e in got - gt:
            false[tuple(sorted((label[e[0]], label[e[1]])))] += 1
    print("\npredicted labels          missed / sewn pairs")
    for key, n in total.most_common():
        print(f"{key[0]:>10} – {key[1]:<10}  {missed[key]:4d} / {n}")
    print("\npredicted pairs not sewn:", ", ".join(f"{a}–{b} {n}" for (a, b), n in false.most_common()))


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2])
