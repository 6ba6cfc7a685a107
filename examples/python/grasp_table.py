"""A grasp fixture table, kept the way a Dex-Net-style project keeps one.

Each grasp is numpy arrays of contact points and inward contact normals, a
friction coefficient, the object's weight, and the qualities the project's
own floating-point code computed: the stability measure z (the seed paper's
distance to the boundary of the wrench polyhedron, M = I) and its LP variant
z1.  The arrays are float64, written from text with at most 6 decimals, so
the table is read with decimals=6: -0.3 means -3/10, as it was typed.

test_grasp_table.py certifies every row against wrenchcert's exact values.
The expected values here were not produced by wrenchcert: they are the hand
derivations of docs/derivations.md and docs/theory.md §8, rounded to floats.
"""

import math

import numpy as np

DECIMALS = 6       # the precision the table's numbers were written with
TOLERANCE = 1e-9   # how close the project's float qualities must be

GRASPS = [
    {
        # docs/derivations.md#planar_box_on_floor_friction: z^2 = 1/5, z1 = 1/2.
        "name": "box_on_floor",
        "points": np.array([[-1.0, -1.0], [1.0, -1.0]]),
        "normals": np.array([[0.0, 1.0], [0.0, 1.0]]),
        "mu": 0.5,
        "weight": 1.0,
        "z": 0.4472135954999579,
        "z1": 0.5,
    },
    {
        # docs/theory.md §8: the seed square with a robot pushing 0.3 N along -x;
        # z = 67 / sqrt(129200), z1 = 67/340.
        "name": "seed_square",
        "points": np.array([[0.0, -1.0], [-1.0, 0.0], [1.0, 0.5]]),
        "normals": np.array([[0.0, 1.0], [1.0, 0.0], [-1.0, 0.0]]),
        "mu": 0.25,
        "weight": 1.0,
        "forces": [None, None, np.array([-0.3, 0.0])],
        "z": 0.18639898616501017,
        "z1": 0.19705882352941177,
    },
    {
        # docs/derivations.md#planar_frictionless_slope: z = -3/5, z1 = -3/4
        # (no equilibrium: the block slides down).
        "name": "frictionless_slope",
        "points": np.array([[-0.6, -0.8]]),
        "normals": np.array([[3.0, 4.0]]),
        "mu": 0.0,
        "weight": 1.0,
        "z": -0.6,
        "z1": -0.75,
    },
    {
        # docs/derivations.md#spatial_four_finger_force_closure: P = R^6, z = z1 = +inf.
        "name": "four_fingers",
        "points": np.array([[-1.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 1.0, 0.0]]),
        "normals": np.array([[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, -1.0, 0.0]]),
        "mu": 0.5,
        "weight": 1.0,
        "z": math.inf,
        "z1": math.inf,
    },
]


def case_of(grasp):
    """The wrenchcert case of one row: gravity along -y (planar) or -z (spatial)."""
    import wrenchcert
    return wrenchcert.contacts_case(grasp["points"], grasp["normals"], grasp["mu"], forces=grasp.get("forces"),
                                    weight=grasp["weight"], name=grasp["name"], decimals=DECIMALS)
