#!/usr/bin/env python3
"""Copies the val patterns of SRC to DST with panels mirrored (x -> -x, curvatures flipped).

mode cw: only the clockwise panels (GarmentCode draws back panels mirrored, clockwise; this draws
them as seen from outside, as the 2021 dialect's templates do); mode all: every panel (the garment's
mirror image). Usage: mirror_panels.py SRC DST cw|all"""
import json,os,sys
src,dst,mode=sys.argv[1],sys.argv[2],sys.argv[3]   # mode: cw (mirror cw panels) | all
split=json.load(open(os.path.join(os.path.dirname(os.path.abspath(__file__)), '../../../splits/split.json'))); val=set(split['val'])
os.makedirs(dst,exist_ok=True)
def area(vs):
  return sum(vs[i][0]*vs[(i+1)%len(vs)][1]-vs[(i+1)%len(vs)][0]*vs[i][1] for i in range(len(vs)))/2
n=0
for f in os.listdir(src):
  if not f.endswith('.json'): continue
  pid=f.replace('_specification.json','')
  if pid not in val: continue
  d=json.load(open(os.path.join(src,f)))
  for name,p in d['pattern']['panels'].items():
    if mode=='cw' and area(p['vertices'])>0: continue
    p['vertices']=[[-v[0],v[1]] for v in p['vertices']]
    for e in p['edges']:
      c=e.get('curvature')
      if c is None: continue
      if isinstance(c,list): c[1]=-c[1]
      elif c['type'] in ('quadratic','cubic'):
        for q in c['params']: q[1]=-q[1]
      elif c['type']=='circle':
        c['params'][2]=0 if c['params'][2] else 1
  json.dump(d,open(os.path.join(dst,f),'w')); n+=1
print(n)
