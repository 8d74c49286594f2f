import numpy as np, itertools, random
dirs=[np.array(d,float)/np.linalg.norm(d) for d in itertools.product([-1,0,1],repeat=3) if any(d)]
dirs+= [np.array(d,float)/np.linalg.norm(d) for d in itertools.product([-2,-1,0,1,2],repeat=3) if any(d)]
def unb(N,step):
    anyEdge=False
    for a in range(len(N)):
        for b in range(a+step,len(N)):
            e=np.cross(N[a],N[b]); 
            if np.linalg.norm(e)<1e-12: continue
            anyEdge=True
            for s in (1,-1):
                if all(s*h.dot(e)<=1e-12*np.linalg.norm(e) for h in N): return True
    return not anyEdge
random.seed(1); found=0
for t in range(300000):
    n=random.randint(3,8)
    N=[random.choice(dirs) for _ in range(n)]
    if unb(N,1)!=unb(N,2):
        print(n,[tuple(np.round(x,3)) for x in N], unb(N,1)); found+=1
        if found>3: break
print("done",found)
random.seed(2); found=0; unbounded=0
for t in range(300000):
    r=random.choice(dirs); n=random.randint(3,8)
    cand=[d for d in dirs if d.dot(r)<=1e-12]
    N=[random.choice(cand) for _ in range(n)]
    u1=unb(N,1); unbounded+=u1
    if u1!=unb(N,2):
        print(n,[tuple(np.round(x,3)) for x in N], u1); found+=1
        if found>3: break
print("done2",found,unbounded)
