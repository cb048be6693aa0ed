#!/usr/bin/env python3
"""GarmentCode's armhole tails: how often the front armhole runs past the sleeve's front half onto
its back half, how long that tail is, whether one gathering ratio holds over the whole ring, and at
which junction the tail sits. A diagnostic behind split_ring_tails, not the product.

Usage:
  python3 armhole_tails.py DIR [SPLIT]   # DIR: GarmentCode patterns with stitches; SPLIT: only its val ids

Reads `seamnet info` of each pattern (build/seamnet, from the repository root) and, per side
(left_/right_ names), the seams ftorso–sleeve_f (a1, b1), ftorso–sleeve_b (the tail), btorso–
sleeve_b (a2, b2). Prints the count of armholes with and without a tail, the tail lengths, the
largest difference of the gathering ratios b1/a1 and b2/a2, and where the tail's sleeve side
touches a sleeve_f–sleeve_b seam: the longer one (over-arm, the cap top) or the shorter (underarm).
"""
import collections
import json
import os
import re
import subprocess
import sys

SEAM = re.compile(r"seam \d+\s+.*?\s{2,}(\S+) \[([\d.]+) \+([\d.]+) cm\] <-> (\S+) \[([\d.]+) \+([\d.]+) cm\]")
PANEL = re.compile(r"^\s+(\S+)\s+\d+\s+([\d.]+) cm", re.M)


def main(root, split=None):
    if split:
        ids = json.load(open(split))["val"]
        files = [os.path.join(root, f"{i}_specification.json") for i in ids]
    else:
        files = [os.path.join(root, f) for f in sorted(os.listdir(root)) if f.endswith(".json")]
    where, tails, gather_diff = collections.Counter(), [], 0.0
    for f in files:
        if not os.path.exists(f):
            continue
        out = subprocess.run(["build/seamnet", "info", f], capture_output=True, text=True).stdout
        seams = [(m[0], float(m[1]), float(m[2]), m[3], float(m[4]), float(m[5])) for m in SEAM.findall(out)]
        perimeter = {name: float(length) for name, length in PANEL.findall(out)}

        def on(seam, panel):  # (start, length) of the seam's side on panel
            return (seam[1], seam[2]) if seam[0] == panel else (seam[4], seam[5])

        def between(p, q):
            return [s for s in seams if {s[0], s[3]} == {p, q}]

        for side in ("left", "right"):
            t1, t2, h1, h2 = (side + x for x in ("_ftorso", "_btorso", "_sleeve_f", "_sleeve_b"))
            s1, s2, tail = between(t1, h1), between(t2, h2), between(t1, h2)
            if not s1 or not s2:
                continue
            a1, b1 = sum(on(s, t1)[1] for s in s1), sum(on(s, h1)[1] for s in s1)
            a2, b2 = sum(on(s, t2)[1] for s in s2), sum(on(s, h2)[1] for s in s2)
            gather_diff = max(gather_diff, abs(b1 / a1 - b2 / a2))
            if not tail:
                where["no tail"] += 1
                continue
            start, length = on(tail[0], h2)
            tails.append(max(on(tail[0], t1)[1], length))
            loop = perimeter.get(h2, 1e9)

            def touches(x, y):
                d = abs(x - y) % loop
                return min(d, loop - d) < 0.2

            arm = [on(s, h2) for s in between(h1, h2)]
            near = [l for s, l in arm if any(touches(a, b) for a in (s, s + l) for b in (start, start + length))]
            if not near:
                where["tail, no sleeve seam at it"] += 1
            else:
                where["tail at the cap top (over-arm)" if max(near) == max(l for _, l in arm) else "tail at the underarm"] += 1
    print(dict(where))
    if tails:
        tails.sort()
        print(f"tail lengths (cm): min {tails[0]:.2f}, median {tails[len(tails) // 2]:.2f}, max {tails[-1]:.2f}")
    print(f"largest |b1/a1 - b2/a2| over the armholes: {gather_diff:.4f}")


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else None)
