# Session 17: where the ground-truth seam sides that the prediction misses entirely were lost.
# For each side classified "missed" by session17_seam_errors.py, reads the predictor's evidence dump
# (SEAMNET_DEBUG_EVIDENCE=1, first reading only) and says: "no candidate" (stage 1 gave the pair no
# candidate), "no map" (the pair's raw map has no run over the side), "exclusive" (a raw run was
# there, exclusive samples took it), "reconstruction" (the run survived exclusive samples; matching,
# confidence or the filters after dropped it). Run from the repository root:
#   cd /tmp/gval && for f in *.json; do SEAMNET_DEBUG_EVIDENCE=1 ../../work/main/build/seamnet predict $f \
#     -o /tmp/dbg/x.json -q -j 1 2> /tmp/dbg/${f%.json}.txt; done
#   python3 docs/results/trials/session17_missed.py /tmp/gval /tmp/gval_pred0 /tmp/dbg
import sys,os,re,collections
sys.path.insert(0,os.path.dirname(__file__))
import session17_seam_errors as se  # noqa: E402
def parse_dump(path):
  # {'raw'|'exclusive': {(a,b): {'a': [(lo,hi)], 'b': [...]}}} of the first reading
  out={'raw':{},'exclusive':{}}; phase=None; seen=set(); pair=None
  for line in open(path):
    m=re.match(r'== (raw|exclusive)',line)
    if m:
      if m.group(1) in seen: break
      phase=m.group(1); seen.add(phase); continue
    m=re.match(r'(\S+) - (\S+) p([\d.]+)',line)
    if m and phase: pair=(m.group(1),m.group(2)); out[phase][pair]={'a':[],'b':[]}; continue
    m=re.match(r'\s+(a|b):(.*)',line)
    if m and phase and pair:
      out[phase][pair][m.group(1)]=[(float(x),float(y)) for x,y in re.findall(r'\[([\d.]+)\.\.([\d.]+) m',m.group(2))]
  return out
def covered(runs,L,p0,pl):
  return sum(se.overlap(L,lo,hi-lo,p0,pl) for lo,hi in runs)>=0.3*pl
if __name__=='__main__':
  gt_dir,pred_dir,dump_dir=sys.argv[1:4]
  dumps={}
  stats=collections.defaultdict(collections.Counter)
  for pid,panels,p,p0,pl,q,key,kind in se.classify(gt_dir,pred_dir):
    if kind!='missed': continue
    if pid not in dumps: dumps[pid]=parse_dump(os.path.join(dump_dir,pid+'.txt'))
    d=dumps[pid]
    L=panels[p][0]
    def where(phase):
      e=d[phase].get((p,q)); side='a'
      if e is None: e=d[phase].get((q,p)); side='b'
      return None if e is None else e[side]
    raw=where('raw'); ex=where('exclusive')
    if raw is None: why='no candidate'
    elif not covered(raw,L,p0,pl): why='no map'
    elif ex is None or not covered(ex,L,p0,pl): why='exclusive'
    else: why='reconstruction'
    stats[key][why]+=pl; stats['all'][why]+=pl
  for k,c in sorted(stats.items(),key=lambda x:-sum(x[1].values()))[:16]:
    print(f"{sum(c.values()):7.0f} {k:40s}",{kk:round(v) for kk,v in c.items()})
