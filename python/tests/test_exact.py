"""ExactReal: exact comparisons, str, float, squares; values from hand derivations."""

import math
from decimal import Decimal
from fractions import Fraction

import numpy as np
import pytest

import wrenchcert
from wrenchcert import ExactReal
from conftest import SEED, SOURCE_DIR


def test_seed_z_compares_exactly():
    z = wrenchcert.analyze(SEED).z  # z = 67 / sqrt(129200) = 0.186398986165010171...
    assert z.sign == 1 and z.squared == Fraction(4489, 129200) and not z.is_rational
    assert str(z) == "sqrt(4489/129200)"
    assert z > Fraction(186398986165010, 10 ** 15) and z < Fraction(186398986165011, 10 ** 15)
    assert z > 0 and z < 1 and z != 0 and z >= -5
    assert z != 0.18639898616501016 and z > 0.18639898616501016  # the nearest double is below z
    assert z < 0.1863989861650101886869634881804813630878925323486328125  # the next double up (exactly)
    assert z > Decimal("0.1863989861650101713") and z < Decimal("0.1863989861650101714")
    assert float(z) == 0.18639898616501016
    assert z.decimal() == "0.18639898616501017" and z.decimal(5) == "0.18640"
    assert -z < 0 and str(-z) == "-sqrt(4489/129200)" and abs(-z) == z
    assert z == ExactReal(1, Fraction(4489, 129200)) and hash(z) == hash(ExactReal(1, Fraction(4489, 129200)))
    assert z < ExactReal(1, Fraction(1, 25)) and z > ExactReal(-1, Fraction(1, 25))
    assert f"{z:.3f}" == "0.186" and f"{z}" == "sqrt(4489/129200)"


def test_rational_value_and_float_binary_value():
    z1 = wrenchcert.analyze(SEED).z1
    assert z1.is_rational and z1.value == Fraction(67, 340) and str(z1) == "67/340"
    assert z1 == Fraction(67, 340) and hash(z1) == hash(Fraction(67, 340))
    assert z1 != 67 / 340  # no float equals 67/340: the float is its binary value
    assert float(z1) == 67 / 340
    assert z1 != Decimal(67) / Decimal(340)  # a Decimal rounded to 28 digits is not 67/340 either
    assert z1 == ExactReal(1, Fraction(4489, 115600))


def test_negative_zero_infinite():
    slope = wrenchcert.analyze(SOURCE_DIR / "cases/planar_frictionless_slope.json")
    # docs/derivations.md#planar_frictionless_slope: z = -3/5, z1 = -3/4.
    assert slope.verdict == "non_equilibrium"
    assert slope.z != -0.6  # the float -0.6 is not -3/5
    assert slope.z == Fraction(-3, 5) and str(slope.z) == "-3/5" and slope.z.sign == -1
    assert slope.z1 == Fraction(-3, 4) and slope.z1 == -0.75  # -3/4 is a binary fraction
    tip = wrenchcert.analyze(SOURCE_DIR / "cases/planar_box_tipping_limit.json")
    assert tip.z == 0 and tip.z.sign == 0 and not tip.z and str(tip.z) == "0" and tip.z == 0.0
    closure = wrenchcert.analyze(SOURCE_DIR / "cases/spatial_four_finger_force_closure.json")
    assert closure.z.is_infinite and closure.z == math.inf and closure.z > 10 ** 100 and str(closure.z) == "inf"
    assert float(closure.z) == math.inf and closure.z.squared is None


def test_nan_and_non_numbers():
    z = ExactReal(1, Fraction(1, 2))
    nan = float("nan")
    assert not (z == nan) and z != nan and not (z < nan) and not (z >= nan)
    assert (z == "0.5") is False and z != "x"
    with pytest.raises(TypeError):
        z < "1"
    assert z > np.float64(0.7) and z < np.float32(0.75) and z > np.int64(0)


def test_unavailable_value_decides_only_by_sign():
    u = ExactReal(1, None, note="unavailable: the inertia has no rational factor K", name="z1")
    assert not u.available and str(u) == "unavailable"
    assert u > 0 and u > -1 and u != 0 and u < math.inf
    with pytest.raises(ValueError, match="z1 is not available exactly .* only its sign"):
        u < 1
    with pytest.raises(ValueError, match="not available exactly"):
        float(u)


def test_constructor_checks():
    with pytest.raises(ValueError):
        ExactReal(2, Fraction(1))
    with pytest.raises(ValueError):
        ExactReal(1, Fraction(-1))
    with pytest.raises(ValueError):
        ExactReal(0, Fraction(1))
    assert ExactReal(1, 4).value == 2 and ExactReal(-1, Fraction(9, 4)) == Fraction(-3, 2)


def test_nearest_double_of_square_roots():
    # float() rounds sqrt(q) once, from the exact q: compare with the exact
    # neighbours of the result (squares of the double and of its neighbours).
    for q in (Fraction(2), Fraction(1, 3), Fraction(4489, 129200), Fraction(10 ** 40 + 1, 7),
              Fraction(1, 10 ** 300), Fraction(3, 2 ** 1070)):
        f = float(ExactReal(1, q))
        lo, hi = math.nextafter(f, 0), math.nextafter(f, math.inf)
        # f is nearest iff sqrt(q) lies between the midpoints (f+lo)/2 and (f+hi)/2.
        assert (Fraction(f) + Fraction(lo)) ** 2 / 4 <= q <= (Fraction(f) + Fraction(hi)) ** 2 / 4, q


def test_huge_integers_cross_without_text():
    # More than the 4300 digits Python converts to and from text by default.
    q = Fraction(10 ** 5000 + 1, 3)
    r = ExactReal(1, q)
    assert r.decimal(20) == "5.7735026918962576451e2499"  # 10^2500 / sqrt(3)
    assert r > ExactReal(1, Fraction(10 ** 5000, 3)) and float(ExactReal(1, Fraction(1, 10 ** 5000))) == 0.0
    assert repr(r).startswith("ExactReal(<sign +1")
