#!/usr/bin/env python3
"""Session 13 diagnostics quoted in docs/RESULTS.md "Session 13". Not part of the product.

Usage:
  python3 session13_diagnostics.py CORPUS_DIR... [--val SPLIT_JSON PRED_DIR]
    CORPUS_DIR: GarmentCode folders with index.csv (e.g. /tmp/data/gcd-2682 /tmp/data/gc-mean-1996)
    PRED_DIR:   `seamnet predict <gcd val patterns> -o PRED_DIR` outputs (file order)

Prints (1) loop directions of skirt_front / skirt_back per skirt type over the corpora;
(2) with --val, on the gcd val skirts: how often stage 1's front/back skirt label and the loop
rule (counter-clockwise = front) are right; (3) sleeve back/front area ratios on gcd val.
Loops and areas are from the stored vertices (shoelace; edge curvature ignored).
"""
import collections, csv, json, os, sys


def area(vs):
    return 0.5 * sum(vs[i][0] * vs[(i + 1) % len(vs)][1] - vs[(i + 1) % len(vs)][0] * vs[i][1] for i in range(len(vs)))


def main(argv):
    val = None
    if "--val" in argv:
        k = argv.index("--val")
        val = (argv[k + 1], argv[k + 2])
        argv = argv[:k]
    loops = collections.Counter()
    for d in argv:
        idx = {r["id"]: r for r in csv.DictReader(open(os.path.join(d, "index.csv")))}
        for f in os.listdir(d):
            if not f.endswith(".json"):
                continue
            panels = json.load(open(os.path.join(d, f)))["pattern"]["panels"]
            bottom = idx.get(f.replace("_specification.json", ""), {}).get("bottom", "?")
            for n in ("skirt_front", "skirt_back"):
                if n in panels:
                    loops[(bottom, n, "cw" if area(panels[n]["vertices"]) < 0 else "ccw")] += 1
    print("(1) skirt loops per type")
    for k, v in sorted(loops.items()):
        print("   ", k, v)
    if not val:
        return
    split, pred_dir = val
    right = collections.Counter()
    ratios = []
    for f in os.listdir(pred_dir):
        if not f.endswith("_stitched.json"):
            continue
        d = json.load(open(os.path.join(pred_dir, f)))
        panels, labels = d["pattern"]["panels"], d["seamnet"]["panels"]
        for n in ("skirt_front", "skirt_back"):
            if n not in panels:
                continue
            truth = "skirt_f" if n == "skirt_front" else "skirt_b"
            by_loop = "skirt_f" if area(panels[n]["vertices"]) > 0 else "skirt_b"
            right["panels"] += 1
            right["stage 1 right"] += labels[n]["label"] == truth
            right["loop rule right"] += by_loop == truth
        for side in ("left", "right"):
            fr, bk = panels.get(f"{side}_sleeve_f"), panels.get(f"{side}_sleeve_b")
            if fr and bk:
                ratios.append(abs(area(bk["vertices"])) / abs(area(fr["vertices"])))
    print("(2) gcd val skirt panels:", dict(right))
    ratios.sort()
    if ratios:
        q = lambda p: round(ratios[int(p * (len(ratios) - 1))], 3)
        print(f"(3) sleeve back/front area ratio over {len(ratios)} sleeves: min {q(0)} 10% {q(0.1)} median {q(0.5)} 90% {q(0.9)} max {q(1)}; "
              f"outside 3 %: {sum(abs(1 - r) > 0.03 for r in ratios)}")


if __name__ == "__main__":
    main(sys.argv[1:])
