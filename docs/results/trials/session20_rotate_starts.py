# rotate each panel's edge list by a random offset (start vertex changes); stitches re-indexed
import json,sys,os,random
src,dst=sys.argv[1],sys.argv[2]; os.makedirs(dst,exist_ok=True)
for f in sorted(os.listdir(src)):
    if not f.endswith('.json'): continue
    d=json.load(open(os.path.join(src,f))); p=d['pattern']; rnd=random.Random(f)
    off={}
    for name,pan in p['panels'].items():
        n=len(pan['edges']); o=rnd.randrange(n); off[name]=(o,n)
        pan['edges']=pan['edges'][o:]+pan['edges'][:o]
    for st in p['stitches']:
        for side in st:
            if not isinstance(side,dict): continue
            o,n=off[side['panel']]; side['edge']=(side['edge']-o)%n
    json.dump(d,open(os.path.join(dst,f),'w'))
