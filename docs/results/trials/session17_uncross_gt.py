# Session 17: how often uncross_by_junctions (reconstruct/directions.h) would exchange ground-truth
# seams. For every pair of panels sewn by exactly two seams with equally long B sides (10 %) in the
# first N patterns of a split part, scores the two seams as sewn and with their B sides exchanged
# (junction_agreement summed) and counts the exchanges the rule would make (crossed ≥ as sewn + 2
# and crossed ≥ 1). Run from the repository root:
#   python3 docs/results/trials/session17_uncross_gt.py 150 train
import sys,os,json,collections
sys.path.insert(0,os.path.dirname(__file__))
from session16_junction_rule import load, score
n,part=int(sys.argv[1]),sys.argv[2]
ids=json.load(open('splits/split.json'))[part][:n]
c=collections.Counter()
for pid in ids:
  f=next((f'{d}/{pid}_specification.json' for d in ['/tmp/data/gcd-2682','/tmp/data/gc-mean-1996']
          if os.path.exists(f'{d}/{pid}_specification.json')),None)
  if not f: continue
  panels,seams=load(f)
  pairs=collections.defaultdict(list)
  for k,s in enumerate(seams):
    if s['a']!=s['b']: pairs[frozenset((s['a'],s['b']))].append(k)
  for key,ks in pairs.items():
    if len(ks)!=2: continue
    i,j=ks; s,t=seams[i],seams[j]
    if s['a']!=t['a']:  # store both from the same panel
      t=dict(t,a=t['b'],a0=t['b0'],al=t['bl'],b=t['a'],b0=t['a0'],bl=t['al']); seams[j]=t
    if abs(s['bl']-t['bl'])>0.1*max(s['bl'],t['bl']): c['unequal']+=1; continue
    as_sewn=score(panels,seams,i,s['rev'])+score(panels,seams,j,t['rev'])
    s2=dict(s,b0=t['b0'],bl=t['bl']); t2=dict(t,b0=s['b0'],bl=s['bl'])
    seams[i],seams[j]=s2,t2
    crossed=score(panels,seams,i,s['rev'])+score(panels,seams,j,t['rev'])
    seams[i],seams[j]=s,t
    c['pairs']+=1
    if crossed>=as_sewn+2 and crossed>=1: c['would exchange']+=1; print(pid,sorted(key),as_sewn,crossed)
print(dict(c))
