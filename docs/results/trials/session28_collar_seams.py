#!/usr/bin/env python3
"""Session 28: directions and gathering of collar–torso seams (docs/RESULTS.md "Session 28").

  gt FILE...            count the collar–torso seams of GarmentCode files (panel names in them)
                        sewn start to start (`==>` in `seamnet info`) and start to end (`<->`)
  compare ORIG ANON PRED
                        for every ANON/ID.json (`seamnet convert ORIG/ID_specification.json -o
                        ANON/ID.json --anonymise 1`) with a prediction PRED/ID.json (`seamnet
                        predict ANON/ID.json -o PRED/ID.json`): each ground-truth collar–torso
                        seam against the predicted seam of the same two panels overlapping it
                        ≥ 30 % (same / reversed direction / none), and the predicted collar–torso
                        seams gathered > 1.05. Collar and torso panels are found by matching the
                        anonymised panels to the original ones by perimeter and area.

Session 28: `ls /tmp/data/gcd-2682/*_specification.json | head -600 | xargs python3 THIS gt`;
compare on the 34 gcd val garments with a collar, predicted with the session-27 predictor.
"""
import glob, os, re, subprocess, sys

SEAMNET = os.environ.get("SEAMNET", "build/seamnet")
SEAM = re.compile(r"\s+seam\s+\d+\s+.+?\s{2,}(\S+) \[([\d.]+) \+([\d.]+) cm\] (<->|==>) (\S+) "
                  r"\[([\d.]+) \+([\d.]+) cm\].*gathering ([\d.]+)")
PANEL = re.compile(r"\s+(\S+)\s+(\d+)\s+([\d.]+) cm\s+([\d.]+) cm²")


def info(path):
    return subprocess.run([SEAMNET, "info", path], capture_output=True, text=True, check=True).stdout


def seams(text):
    return [(m[1], float(m[2]), float(m[3]), m[4], m[5], float(m[6]), float(m[7]), float(m[8]))
            for m in (SEAM.match(l) for l in text.splitlines()) if m]


def panels(text):
    return [(m[1], float(m[3]), float(m[4])) for m in (PANEL.match(l) for l in text.splitlines()) if m]


def kind(name):
    return "collar" if "collar" in name else "torso" if "torso" in name else "other"


def gt(files):
    counts = {}
    for f in files:
        for s in seams(info(f)):
            if sorted([kind(s[0]), kind(s[4])]) == ["collar", "torso"]:
                counts[s[3]] = counts.get(s[3], 0) + 1
    print("collar-torso seams:", counts)


def compare(orig_dir, anon_dir, pred_dir):
    total = {"same": 0, "reversed": 0, "none": 0}
    gathered = predicted = 0
    for anon in sorted(glob.glob(os.path.join(anon_dir, "*.json"))):
        ident = os.path.basename(anon)[:-5]
        pred = os.path.join(pred_dir, ident + ".json")
        if not os.path.exists(pred):
            continue
        orig = panels(info(os.path.join(orig_dir, ident + "_specification.json")))
        kinds = {}
        for name, perimeter, area in panels(info(anon)):
            match = [o[0] for o in orig if abs(o[1] - perimeter) < 0.02 and abs(o[2] - area) < 0.2]
            kinds[name] = kind(match[0]) if match else "other"
        both = lambda s: sorted([kinds[s[0]], kinds[s[4]]]) == ["collar", "torso"]
        ps = seams(info(pred))
        for t in filter(both, seams(info(anon))):
            best = None
            for p in ps:
                if {p[0], p[4]} != {t[0], t[4]}:
                    continue
                start, length = (p[1], p[2]) if p[0] == t[0] else (p[5], p[6])
                overlap = max(0.0, min(t[1] + t[2], start + length) - max(t[1], start))
                if overlap > 0.3 * t[2] and (best is None or overlap > best[0]):
                    best = (overlap, p)
            total["none" if best is None else "same" if best[1][3] == t[3] else "reversed"] += 1
        for p in filter(both, ps):
            predicted += 1
            gathered += p[7] > 1.05
    print("ground-truth collar-torso seams:", total)
    print("predicted collar-torso seams:", predicted, "gathered > 1.05:", gathered)


if __name__ == "__main__":
    if len(sys.argv) >= 2 and sys.argv[1] == "gt":
        gt(sys.argv[2:])
    elif len(sys.argv) == 5 and sys.argv[1] == "compare":
        compare(*sys.argv[2:])
    else:
        sys.exit(__doc__)
