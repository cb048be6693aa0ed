# translate each panel's 2D vertices by a random offset (panel-local origin moved)
import json,sys,os,random
src,dst=sys.argv[1],sys.argv[2]; os.makedirs(dst,exist_ok=True)
for f in sorted(os.listdir(src)):
    if not f.endswith('.json'): continue
    d=json.load(open(os.path.join(src,f))); p=d['pattern']; rnd=random.Random(f)
    for name,pan in p['panels'].items():
        dx,dy=rnd.uniform(-50,50),rnd.uniform(-50,50)
        pan['vertices']=[[v[0]+dx,v[1]+dy] for v in pan['vertices']]
    json.dump(d,open(os.path.join(dst,f),'w'))
