#!/usr/bin/env python3
# Resting grasps (a pointed P with facets) with long rationals: N contacts
# under a table-like object, normals within 17 degrees of vertical, every
# coordinate a rational with a `digits`-digit denominator (fixed seed).
# Usage: /usr/bin/python3 bench/limits/gen_tables.py OUTDIR
import json, random, math, sys, os
from fractions import Fraction
OUT = sys.argv[1] if len(sys.argv) > 1 else "."
os.makedirs(OUT, exist_ok=True)
random.seed(5)
def bigfr(x, digits):
    d = 10**(digits-1) + random.randrange(10**(digits-1))
    q = Fraction(x)*d
    return f"{q.numerator // q.denominator}/{d}"
for N, digits in [(4,1000),(12,50),(12,100),(12,200),(16,1000),(32,1000),(64,500),(127,200)]:
    cs=[]
    for i in range(N):
        a=random.uniform(0,2*math.pi); r=random.uniform(0.3,1.0)
        p=[r*math.cos(a), r*math.sin(a), -1.0]
        t=random.uniform(0,0.3); b=random.uniform(0,2*math.pi)
        n=[t*math.cos(b), t*math.sin(b), 1.0]
        cs.append({"name":f"c{i}","kind":"environment","position":[bigfr(x,digits) for x in p],"normal":[bigfr(x,digits) for x in n]})
    json.dump({"name":"table","dimension":3,"object":{"center_of_mass":[0,0,0],"weight":1,"gravity_direction":[0,0,-1]},"friction":{"mu":"1/3","edges":8},"contacts":cs},open(os.path.join(OUT, f"table_{N}x8_d{digits}.json"),"w"))
