# Session 16: checks the junction rule for seam directions (reconstruct/directions.h) on
# ground-truth seams. For every seam between two panels of the first N training patterns, scores
# both directions by the agreement of its ends with the neighbouring seams (as junction_agreement)
# and prints (kind, true direction, picked direction) counts; run from the repository root with
# the corpus unpacked in /tmp/data:
#   python3 docs/results/trials/session16_junction_rule.py 300 train
# (juncrule2-style variants in docs/RESULTS.md "Session 16" change the `pick` line.)
import json,subprocess,collections,re,sys,os
def load(f):
  out=subprocess.run(['build/seamnet','info',f],capture_output=True,text=True).stdout
  panels={}; seams=[]
  for line in out.splitlines():
    m=re.match(r'\s\s(\S+)\s+\d+\s+([\d.]+) cm\s+[\d.]+ cm²\s+(cw|ccw)\s+(.*)$',line)
    if m: panels[m.group(1)]=(float(m.group(2)),m.group(3),m.group(4).strip())
    m=re.match(r'\s\sseam \d+\s+(\S.*?)\s{2,}(\S+) \[([\d.]+) \+([\d.]+) cm\] (<->|==>) (\S+) \[([\d.]+) \+([\d.]+) cm\]',line)
    if m:
      t,a,a0,al,arrow,b,b0,bl=m.groups()
      seams.append(dict(type=t,a=a,a0=float(a0),al=float(al),rev=arrow=='<->',b=b,b0=float(b0),bl=float(bl)))
  return panels,seams
def dist(L,x,y):
  d=abs(x-y)%L; return min(d,L-d)
def neighbours(panels,seams,skip,p,pos,tol):
  out=set()
  for k,s in enumerate(seams):
    if k==skip: continue
    for side in ('a','b'):
      q=s[side]; other=s['b' if side=='a' else 'a']
      if q!=p: continue
      L=panels[p][0]; st=s[side+'0']; en=st+s[side+'l']
      if dist(L,st,pos)<tol or dist(L,en,pos)<tol: out.add(other)
  return out
def sewn(seams,c,d):
  return any((s['a']==c and s['b']==d) or (s['a']==d and s['b']==c) for s in seams)
def score(panels,seams,k,rev,tol=1.5):
  s=seams[k]; A,B=s['a'],s['b']
  a_ends=[s['a0'],s['a0']+s['al']]; b_ends=[s['b0'],s['b0']+s['bl']]
  if rev: b_ends=b_ends[::-1]
  sc=0
  for pa,pb in zip(a_ends,b_ends):
    C=neighbours(panels,seams,k,A,pa,tol)-{B}; D=neighbours(panels,seams,k,B,pb,tol)-{A}
    if not C or not D: continue
    if C & D or any(sewn(seams,c,d) for c in C for d in D): sc+=1
    else: sc-=1
  return sc
if __name__=='__main__':
  sp=json.load(open('splits/split.json'))
  ids=sp[sys.argv[2]][:int(sys.argv[1])]
  st=collections.Counter()
  for pid in ids:
    f=None
    for d in ['/tmp/data/gcd-2682','/tmp/data/gc-mean-1996']:
      c=f'{d}/{pid}_specification.json'
      if os.path.exists(c): f=c
    if not f: continue
    panels,seams=load(f)
    for k,s in enumerate(seams):
      if s['a']==s['b']: continue
      r=score(panels,seams,k,True); n=score(panels,seams,k,False)
      pick = 'rev' if r>=n else 'fwd'
      truth='rev' if s['rev'] else 'fwd'
      lab=tuple(sorted([panels[s['a']][2],panels[s['b']][2]]))
      coll='collar' if 'collar' in lab else 'other'
      st[(coll,truth,pick)]+=1
  for k,v in sorted(st.items()): print(v,k)
