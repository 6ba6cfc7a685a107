#!/usr/bin/env python3
# Hostile-but-valid inputs within the default limits (docs/robustness.md#input-limits):
# cyclic and random matrices, many-edged spatial grasps, force-controlled Minkowski sums.
# Usage: /usr/bin/python3 bench/limits/gen_limits.py OUTDIR
# Generate hostile-but-valid inputs within the default limits.
import json, random, math, sys, os
OUT = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(OUT, exist_ok=True)
from fractions import Fraction
random.seed(7)
def fr(x, digits=6):
    return str(Fraction(round(x*10**digits), 10**digits))
def bigfr(x, digits):
    # a rational with ~digits digits in numerator and denominator
    d = 10**(digits-1) + random.randrange(10**(digits-1))
    return f"{(Fraction(x)*d).numerator // (Fraction(x)*d).denominator}/{d}"
out = {}
# 1. matrix mode, moment curve (cyclic polytope), rows n, cols c: W columns (1, t, t^2, ..., t^(n-1))
for n, c in [(6,1000),(6,400),(8,40),(8,80),(8,256),(10,128),(12,64),(16,48),(24,40),(64,70),(64,1000)]:
    W = [[str(t**i) for t in range(1, c+1)] for i in range(n)]
    out[f"cyclic_{n}x{c}"] = {"name": f"cyclic {n}x{c}", "matrix": {"W0": W, "W": W}}
# 2. matrix mode random small integers, pointed (first row positive)
for n, c in [(6,1000),(12,1000),(20,1000),(64,1000)]:
    W = [[str(random.randint(1,1000)) if i==0 else str(random.randint(-1000,1000)) for _ in range(c)] for i in range(n)]
    out[f"rand_{n}x{c}"] = {"name": f"rand {n}x{c}", "matrix": {"W0": W, "W": W}}
# 3. spatial bowl-like: 128 contacts x 8 edges on lower hemisphere of sphere, normals inward (pointed? weight present)
def sphere_pt():
    while True:
        v=[random.gauss(0,1) for _ in range(3)]
        r=math.sqrt(sum(x*x for x in v))
        v=[x/r for x in v]
        if v[2] < -0.2: return v
for N, E, digits in [(127,8,6),(255,4,6),(63,16,6),(127,8,200),(15,64,6),(1,64,6)]:
    cs=[]
    for i in range(N):
        p=sphere_pt()
        if digits>20:
            pos=[bigfr(x,digits) for x in p]; nor=[bigfr(-x,digits) for x in p]
        else:
            pos=[fr(x) for x in p]; nor=[fr(-x) for x in p]
        cs.append({"name":f"c{i}","kind":"environment","position":pos,"normal":nor})
    out[f"bowl_{N}x{E}_d{digits}"]={"name":"bowl","dimension":3,
        "object":{"center_of_mass":[0,0,0],"weight":1,"gravity_direction":[0,0,-1]},
        "friction":{"mu":"1/3","edges":E},"contacts":cs}
# 4. planar 512 contacts with 1000-digit numbers
cs=[]
for i in range(255):
    a=random.uniform(math.pi*1.1, math.pi*1.9)
    p=[math.cos(a), math.sin(a)]
    cs.append({"name":f"c{i}","kind":"environment","position":[bigfr(x,1000) for x in p],"normal":[bigfr(-x,1000) for x in p]})
out["planar_255_d1000"]={"name":"planar big","dimension":2,"object":{"center_of_mass":[0,0],"weight":1,"gravity_direction":[0,-1]},"friction":{"mu":"1/3"},"contacts":cs}
# 5. spatial with 1000-digit numbers, 128x8
cs=[]
for i in range(127):
    p=sphere_pt()
    cs.append({"name":f"c{i}","kind":"environment","position":[bigfr(x,1000) for x in p],"normal":[bigfr(-x,1000) for x in p]})
out["bowl_127x8_d1000"]={"name":"bowl big","dimension":3,"object":{"center_of_mass":[0,0,0],"weight":1,"gravity_direction":[0,0,-1]},"friction":{"mu":"1/3","edges":8},"contacts":cs}
# 6. force-controlled Minkowski up to ~1024 generators: 5 force-controlled contacts with 4 edges (4^5=1024)
cs=[{"name":"floor","kind":"environment","position":[0,0,-1],"normal":[0,0,1]}]
for i in range(5):
    p=sphere_pt()
    cs.append({"name":f"f{i}","kind":"force_controlled","position":[fr(x) for x in p],"normal":[fr(-x) for x in p],"force":[fr(-x/10) for x in p]})
out["fc_5x4"]={"name":"fc","dimension":3,"object":{"center_of_mass":[0,0,0],"weight":1,"gravity_direction":[0,0,-1]},"friction":{"mu":"1/3","edges":4},"contacts":cs}
for k,v in out.items():
    json.dump(v, open(OUT + f"/{k}.json","w"))
print(len(out))
