# Session 21 trial (issue 7): cut the one-piece trouser legs of a converted CAD pattern along the
# vertical centre line of their bounding box, after turning the pattern by TURN degrees (the
# predictor's grain turn), to see whether the networks read the halves as trouser fronts and backs.
# Pieces whose name contains KEY are cut; their outlines must be polylines (DXF imports are).
#   build/seamnet convert ../shared/data/dxf/ORILEGWB_AAMA.DXF -o /tmp/ori.json
#   python3 docs/results/trials/session21_split_legs.py /tmp/ori.json /tmp/ori_split.json 90 LL
#   build/seamnet predict /tmp/ori_split.json -o /tmp/ori_pred.json && build/seamnet render /tmp/ori_pred.json -o /tmp/ori.png
import json, math, sys

src, dst, turn, key = sys.argv[1], sys.argv[2], float(sys.argv[3]), sys.argv[4]
spec = json.load(open(src))
c, s = math.cos(math.radians(turn)), math.sin(math.radians(turn))
out = {}

def panel(loop):
    return {'vertices': loop, 'edges': [{'endpoints': [i, (i + 1) % len(loop)]} for i in range(len(loop))]}

for name, p in spec['pattern']['panels'].items():
    loop = [[c * x - s * y, s * x + c * y] for x, y in (p['vertices'][e['endpoints'][0]] for e in p['edges'])]
    if key not in name:
        out[name] = panel(loop)
        continue
    xs = [x for x, _ in loop]
    axis = 0.5 * (max(xs) + min(xs))
    crossings = []
    for i, (a, b) in enumerate(zip(loop, loop[1:] + loop[:1])):
        if (a[0] - axis) * (b[0] - axis) < 0:
            t = (axis - a[0]) / (b[0] - a[0])
            crossings.append((i, [axis, a[1] + t * (b[1] - a[1])]))
    assert len(crossings) == 2, f"{name}: the centre line crosses the outline {len(crossings)} times"
    (i0, p0), (i1, p1) = crossings
    out[name + '#1'] = panel([p0] + loop[i0 + 1:i1 + 1] + [p1])
    out[name + '#2'] = panel([p1] + loop[i1 + 1:] + loop[:i0 + 1] + [p0])
spec['pattern']['panels'] = out
json.dump(spec, open(dst, 'w'))
