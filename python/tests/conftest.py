"""Shared helpers of the Python tests (run by CTest: python/CMakeLists.txt sets
PYTHONPATH to the build tree's package, WRENCHCERT_CLI to the built CLI and
WRENCHCERT_SOURCE_DIR to the source tree)."""

import os
import pathlib
import subprocess

import pytest

pytest_plugins = ["pytester"]  # test_testing.py runs inner pytest sessions

SOURCE_DIR = pathlib.Path(os.environ.get("WRENCHCERT_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
CLI = os.environ.get("WRENCHCERT_CLI", str(SOURCE_DIR / "build" / "wrenchcert"))
SEED = SOURCE_DIR / "cases" / "seed" / "seed_force_controlled.json"


def run_cli(*args, cwd=None):
    """Run the built CLI; returns CompletedProcess with bytes stdout/stderr."""
    return subprocess.run([CLI, *map(str, args)], capture_output=True, cwd=cwd, check=False)


def all_cases():
    return sorted((SOURCE_DIR / "cases").rglob("*.json"))


@pytest.fixture
def seed_path():
    return SEED


def bowl_case(contacts=12, edges=8, mu="2/5"):
    """A ball of radius 1 in a bowl (like bench/families.cpp's spatial family):
    contact i at -n_i with the rational unit normal n_i = (a, b, c)/d of a
    Pythagorean quadruple within 53 degrees of vertical, so the pyramids are
    exact; centre of mass off-centre, weight 1."""
    import math
    import wrenchcert
    quads = sorted({(a, b, c, math.isqrt(a * a + b * b + c * c))
                    for a in range(-8, 9) for b in range(-8, 9) for c in range(1, 13)
                    if math.isqrt(a * a + b * b + c * c) ** 2 == a * a + b * b + c * c
                    and math.gcd(math.gcd(a, b), c) == 1 and 5 * c >= 3 * math.isqrt(a * a + b * b + c * c)},
                   key=lambda q: (math.atan2(q[1], q[0]), q[2]))
    step = len(quads) / contacts
    chosen = [quads[int(i * step)] for i in range(contacts)]
    positions = [[f"{-a}/{d}", f"{-b}/{d}", f"{-c}/{d}"] for a, b, c, d in chosen]
    normals = [[a, b, c] for a, b, c, _ in chosen]
    return wrenchcert.contacts_case(positions, normals, mu, edges=edges, com=["1/10", "-1/20", 0],
                                    reference_point=[0, 0, 0], weight=1, gravity=[0, 0, -1],
                                    name=f"bowl_{contacts}x{edges}")
