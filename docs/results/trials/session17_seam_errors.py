# Session 17: classifies every ground-truth seam side of a folder of predictions against its
# pattern, by pair of panel labels: "ok" (a predicted seam covers it with the right partner and
# the partner's side overlaps the true one), "cross" (right partner panel, other stretch of it:
# e.g. a skirt's left side sewn to the right one), "other" (a different partner panel), "missed"
# (nothing predicted there). Run from the repository root:
#   build/seamnet predict /tmp/gval -o /tmp/gval_pred0 -j 2 -q     # /tmp/gval: links to gcd val
#   python3 docs/results/trials/session17_seam_errors.py /tmp/gval /tmp/gval_pred0
import sys,os,collections,re
sys.path.insert(0,os.path.dirname(__file__))
import hashlib,subprocess
import session16_junction_rule as j16
_run=subprocess.run
def _cached_run(cmd,**kw):
  # `seamnet info` outputs cached under /tmp/info_cache (keyed by path and mtime)
  f=cmd[-1]; key=hashlib.md5(f"{os.path.realpath(f)}:{os.path.getmtime(f)}".encode()).hexdigest()
  c=f"/tmp/info_cache/{key}.txt"
  if not os.path.exists(c):
    os.makedirs('/tmp/info_cache',exist_ok=True)
    open(c,'w').write(_run(cmd,**kw).stdout)
  return subprocess.CompletedProcess(cmd,0,stdout=open(c).read())
j16.subprocess=type('m',(),{'run':staticmethod(_cached_run)})
load=j16.load
def overlap(L,a0,al,b0,bl):
  # length of the overlap of two arcs on a loop of length L
  tot=0.0
  for sh in (-L,0,L):
    lo=max(a0,b0+sh); hi=min(a0+al,b0+sh+bl); tot+=max(0.0,hi-lo)
  return tot
def sides(seams):
  out=[]
  for s in seams:
    out.append((s['a'],s['a0'],s['al'],s['b'],s['b0'],s['bl']))
    out.append((s['b'],s['b0'],s['bl'],s['a'],s['a0'],s['al']))
  return out
def classify(gt_dir,pred_dir):
  """Yields (pattern id, panels, side panel, start, length, partner, label pair, kind) per GT side."""
  for f in sorted(os.listdir(gt_dir)):
    pid=f.replace('.json','')
    pf=os.path.join(pred_dir,pid+'_stitched.json')
    if not os.path.exists(pf): continue
    panels,gt=load(os.path.join(gt_dir,f))
    _,pr=load(pf)
    ps=sides(pr)
    for (p,p0,pl,q,q0,ql) in sides(gt):
      if p==q: continue
      L=panels[p][0]; Lq=panels[q][0]
      key=' / '.join(sorted([panels[p][2],panels[q][2]]))
      cov={'ok':0.0,'cross':0.0,'other':0.0}
      for (pp,pp0,ppl,qq,qq0,qql) in ps:
        if pp!=p: continue
        o=overlap(L,p0,pl,pp0,ppl)
        if o<=0: continue
        if qq!=q: cov['other']+=o
        elif overlap(Lq,q0,ql,qq0,qql)>0: cov['ok']+=o
        else: cov['cross']+=o
      m=max(cov,key=cov.get)
      kind=m if cov[m]>=0.5*pl else ('missed' if sum(cov.values())<0.1*pl else 'part-'+m)
      yield pid,panels,p,p0,pl,q,key,kind
if __name__=='__main__':
  gt_dir,pred_dir=sys.argv[1],sys.argv[2]
  stats=collections.defaultdict(collections.Counter)
  examples=collections.defaultdict(list)
  for pid,panels,p,p0,pl,q,key,kind in classify(gt_dir,pred_dir):
    stats[key][kind]+=pl
    if kind!="ok": examples[(key,kind)].append((pid,p,round(p0,1),q,round(pl,1)))
  tot=collections.Counter()
  rows=[]
  for k,c in stats.items():
    bad=sum(v for kk,v in c.items() if kk!='ok')
    rows.append((bad,k,c)); tot.update(c)
  rows.sort(reverse=True)
  print('all', {k:round(v) for k,v in tot.items()})
  for bad,k,c in rows[:20]:
    print(f"{bad:8.0f} {k:40s}", {kk:round(v) for kk,v in c.items()})
  if len(sys.argv)>3:
    for (k,kind),ex in sorted(examples.items()):
      if sys.argv[3] in k: print(k,kind,len(ex),ex[:8])
