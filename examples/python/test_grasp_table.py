"""Certify the fixture table: every expected quality against the exact value.

Run from this folder: PYTHONPATH=<build>/python /usr/bin/python3 -m pytest
(CTest runs it as python.grasp_table).
"""

import pytest

from grasp_table import GRASPS, TOLERANCE, case_of


@pytest.mark.parametrize("grasp", GRASPS, ids=[g["name"] for g in GRASPS])
@pytest.mark.parametrize("quantity", ["z", "z1"])
def test_quality(wrenchcert_exact, grasp, quantity):
    wrenchcert_exact(case_of(grasp), quantity, grasp[quantity], tolerance=TOLERANCE)
