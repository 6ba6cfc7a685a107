#!/usr/bin/env python3
# Many contacts with long rationals (50-400 digits), within the default limits.
# Usage: /usr/bin/python3 bench/limits/gen_digits.py OUTDIR
import json, random, math, sys, os
OUT = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(OUT, exist_ok=True)
from fractions import Fraction
random.seed(11)
def bigfr(x, digits):
    d = 10**(digits-1) + random.randrange(10**(digits-1))
    q = Fraction(x)*d
    return f"{q.numerator // q.denominator}/{d}"
def sphere_pt(lower=True):
    while True:
        v=[random.gauss(0,1) for _ in range(3)]
        r=math.sqrt(sum(x*x for x in v)); v=[x/r for x in v]
        if not lower or v[2] < -0.2: return v
for digits in [int(x) for x in (sys.argv[2].split(",") if len(sys.argv)>2 else ["50","100","200","400"])]:
    cs=[]
    for i in range(255):
        a=random.uniform(math.pi*1.1, math.pi*1.9); p=[math.cos(a), math.sin(a)]
        cs.append({"name":f"c{i}","kind":"environment","position":[bigfr(x,digits) for x in p],"normal":[bigfr(-x,digits) for x in p]})
    json.dump({"name":"p","dimension":2,"object":{"center_of_mass":[0,0],"weight":1,"gravity_direction":[0,-1]},"friction":{"mu":"1/3"},"contacts":cs},open(OUT + f"/planar_255_d{digits}.json","w"))
    for N,E,lower in [(127,8,True),(127,8,False)]:
        cs=[]
        for i in range(N):
            p=sphere_pt(lower)
            cs.append({"name":f"c{i}","kind":"environment","position":[bigfr(x,digits) for x in p],"normal":[bigfr(-x,digits) for x in p]})
        json.dump({"name":"b","dimension":3,"object":{"center_of_mass":[0,0,0],"weight":1,"gravity_direction":[0,0,-1]},"friction":{"mu":"1/3","edges":E},"contacts":cs},open(OUT + f"/{'bowl' if lower else 'ball'}_{N}x{E}_d{digits}.json","w"))
