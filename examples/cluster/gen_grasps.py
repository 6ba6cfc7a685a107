#!/usr/bin/python3
"""Generate a deterministic JSONL corpus of grasps for `wrenchcert batch`.

    gen_grasps.py COUNT [--dimension 2|3] [--contacts 2,3] [--seed S] > corpus.jsonl

Each line is {"id": "g<i>", "case": {...}}: a box [-1, 1]^d (weight 1,
gravity -z in 3-D, -y in 2-D, the centre of mass moved by up to 1/4) held by
2 or 3 position-controlled fingers on its faces, normals pointing inwards,
friction mu in {1/4, 1/3, 1/2, 3/4} with exact 4-edge pyramids (2 edges in
the plane). Two-finger grasps are antipodal (opposite faces) three times in
four, as in grasp data sets. The numbers come from a 64-bit linear
congruential generator, so the corpus is the same on every machine and
every Python version (docs/scale-out.md#scaling-figures).
"""
import argparse
import json
import sys


class Lcg:
    def __init__(self, seed):
        self.state = (seed * 6364136223846793005 + 1442695040888963407) % 2**64

    def below(self, n):
        self.state = (self.state * 6364136223846793005 + 1442695040888963407) % 2**64
        return (self.state >> 33) % n


def frac(k, d):
    return str(k) if k % d == 0 else f"{k}/{d}"


def grasp(rng, dim, contacts):
    faces = [(axis, side) for axis in range(dim) for side in (-1, 1)]
    first = faces[rng.below(len(faces))]
    chosen = [first]
    if contacts == 2 and rng.below(4) != 0:
        chosen.append((first[0], -first[1]))  # antipodal
    while len(chosen) < contacts:
        f = faces[rng.below(len(faces))]
        if f not in chosen:
            chosen.append(f)
    mus = ["1/4", "1/3", "1/2", "3/4"]
    fingers = []
    for n, (axis, side) in enumerate(chosen):
        position = [frac(rng.below(15) - 7, 8) for _ in range(dim)]
        position[axis] = str(side)
        normal = [0] * dim
        normal[axis] = -side
        fingers.append({"name": f"finger{n}", "kind": "position_controlled", "position": position,
                        "normal": normal, "mu": mus[rng.below(4)]})
    com = [frac(rng.below(9) - 4, 16) for _ in range(dim)]
    gravity = [0] * dim
    gravity[-1] = -1
    return {"name": f"{contacts}-finger grasp", "dimension": dim,
            "object": {"center_of_mass": com, "weight": 1, "gravity_direction": gravity},
            "friction": {"mu": "1/2", "edges": 4 if dim == 3 else 2},
            "contacts": fingers}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("count", type=int)
    ap.add_argument("--dimension", type=int, choices=(2, 3), default=3)
    ap.add_argument("--contacts", default="2,3", help="finger counts to alternate, e.g. 2,3")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    counts = [int(c) for c in a.contacts.split(",")]
    rng = Lcg(a.seed)
    out = sys.stdout
    for i in range(a.count):
        line = {"id": f"g{i}", "case": grasp(rng, a.dimension, counts[i % len(counts)])}
        out.write(json.dumps(line, separators=(",", ":")) + "\n")


if __name__ == "__main__":
    main()
