# Session 21: how GarmentCode draws the loops of panels it sews together. For every stitch between
# two different panels of a corpus folder, whether the two stored loops run the same way (both
# clockwise or both counter-clockwise, by the shoelace sign of the edges' start vertices) or
# opposite ways, by the kind of the two panels (from their names: torso, skirt, wb, sleeve, cuff,
# collar, pant, hood) and their side (F front, B back, ? neither). Names are read here only to
# measure the convention; the predictor never sees them.
#   python3 docs/results/trials/session21_loop_directions.py /tmp/data/gcd-2682 [/tmp/data/gc-mean-1996]
import collections, glob, json, re, sys

def loop_direction(panel):
    v, es = panel['vertices'], panel['edges']
    pts = [v[e['endpoints'][0]] for e in es]
    a = sum(pts[i][0] * pts[(i + 1) % len(pts)][1] - pts[(i + 1) % len(pts)][0] * pts[i][1] for i in range(len(pts)))
    return 'ccw' if a > 0 else 'cw'

def side(name):
    if re.search(r'ftorso|front|_f$|_f_', name): return 'F'
    if re.search(r'btorso|back|_b$|_b_', name): return 'B'
    return '?'

def kind(name):
    for k in ['torso', 'skirt', 'wb', 'sleeve', 'cuff', 'collar', 'pant', 'hood']:
        if k in name: return k
    return name

counts = collections.Counter()
for root in sys.argv[1:]:
    for f in glob.glob(root + '/*specification.json'):
        pattern = json.load(open(f))['pattern']
        panels = pattern['panels']
        direction = {n: loop_direction(p) for n, p in panels.items()}
        for s in pattern['stitches']:
            a, b = s[0]['panel'], s[1]['panel']
            if a == b: continue
            key = tuple(sorted([(kind(a), side(a)), (kind(b), side(b))]))
            counts[(key, direction[a] == direction[b])] += 1
for key in sorted(set(k for k, _ in counts)):
    same, opposite = counts[(key, True)], counts[(key, False)]
    print(f"{key[0][0]:7s}{key[0][1]} – {key[1][0]:7s}{key[1][1]}   same {same:6d}   opposite {opposite:6d}")
