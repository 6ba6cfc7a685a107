"""wrenchcert.testing: assert_exact and the pytest fixture, with their failure messages."""

import math
from fractions import Fraction

import pytest

import wrenchcert
from wrenchcert.testing import ExactChecker, assert_exact
from conftest import SEED, SOURCE_DIR


@pytest.fixture(scope="module")
def seed():
    return wrenchcert.analyze(SEED)


def test_exact_values_pass(seed):
    assert_exact(seed, "z_squared", Fraction(4489, 129200))
    assert_exact(seed, "z_squared", "4489/129200")
    assert_exact(seed, "z1", Fraction(67, 340))
    assert_exact(seed, "z1", "67/340")
    assert_exact(seed, "z1_squared", "4489/115600")
    assert_exact(seed, "verdict", "stable")
    assert_exact(seed, "stability.verdict", "stable")
    assert_exact(seed, "internal_force", "never")
    assert_exact(seed, "facets", 4)
    assert_exact(SEED, "z", 0.1864, tolerance=1e-4)  # a path: analysed here
    assert_exact(seed, "z", "0.18639898616501017", tolerance="1e-17")
    closure = wrenchcert.analyze(SOURCE_DIR / "cases/spatial_four_finger_force_closure.json")
    assert_exact(closure, "z", math.inf)
    assert_exact(closure, "z1", "inf")


def test_irrational_z_needs_a_tolerance(seed):
    with pytest.raises(AssertionError) as e:
        assert_exact(seed, "z", 0.1864)
    assert str(e.value) == ("seed square, force-controlled robot: z is irrational (sqrt(4489/129200) = "
                            "0.18639898616501017); no number written as a float or fraction equals it: give a "
                            "tolerance, or compare z_squared")


def test_a_float_is_its_binary_value(seed):
    with pytest.raises(AssertionError) as e:
        assert_exact(seed, "z1", 67 / 340)
    message = str(e.value)
    assert "z1 is 67/340 = 0.19705882352941176 exactly" in message
    assert f"the float {67 / 340!r} is {Fraction(67 / 340)} as a binary number, not 67/340" in message
    assert "compare with the string '67/340' or Fraction('67/340'), or give a tolerance" in message
    assert_exact(seed, "z1", 67 / 340, tolerance=1e-15)


def test_other_failures(seed):
    with pytest.raises(AssertionError, match=r"z is sqrt\(4489/129200\) = 0.18639898616501017, not within 1e-07 "
                                             r"of 0.1864 \(not within tolerance"):
        assert_exact(seed, "z", 0.1864, tolerance=1e-7)
    with pytest.raises(AssertionError, match="stability verdict is stable, expected 'non_equilibrium'"):
        assert_exact(seed, "verdict", "non_equilibrium")
    with pytest.raises(AssertionError, match="facets is 4, expected 5"):
        assert_exact(seed, "facets", 5)
    with pytest.raises(AssertionError, match="z_squared is 4489/129200 = 0.034744582043343653, expected"):
        assert_exact(seed, "z_squared", Fraction(1, 29))
    infeasible = wrenchcert.analyze(SOURCE_DIR / "cases/planar_pusher_commanded_to_pull_infeasible.json")
    with pytest.raises(AssertionError, match="z has no exact value to compare: P is empty"):
        assert_exact(infeasible, "z", 0)


def test_argument_errors(seed):
    with pytest.raises(ValueError, match="quantity must be one of"):
        assert_exact(seed, "Z", 1)
    with pytest.raises(ValueError, match="a verdict takes no tolerance"):
        assert_exact(seed, "verdict", "stable", tolerance=0)
    with pytest.raises(ValueError, match="assert_exact: a number"):
        assert_exact(seed, "z", "about 0.19")
    with pytest.raises(ValueError, match="assert_exact: a tolerance >= 0"):
        assert_exact(seed, "z", "0.19", tolerance=-1)
    with pytest.raises(ValueError, match="assert_exact: a stability.verdict value: one of"):
        assert_exact(seed, "verdict", "stabel")


def test_checker_analyses_each_case_once():
    check = ExactChecker()
    check(SEED, "z1", "67/340")
    check(str(SEED), "z_squared", "4489/129200")
    assert len(check._analyses) == 1


def test_pytest_plugin(pytester):
    pytester.makeconftest('pytest_plugins = ["wrenchcert.testing"]\n')
    pytester.makepyfile(f'''
        from fractions import Fraction

        def test_exact(wrenchcert_exact):
            wrenchcert_exact({str(SEED)!r}, "z1", Fraction(67, 340))
            wrenchcert_exact({str(SEED)!r}, "z", 0.1864, tolerance=1e-4)

        def test_float(wrenchcert_exact):
            wrenchcert_exact({str(SEED)!r}, "z", 0.1864)
    ''')
    result = pytester.runpytest_inprocess("-p", "no:cacheprovider")
    result.assert_outcomes(passed=1, failed=1)
    result.stdout.fnmatch_lines(["*z is irrational (sqrt(4489/129200) = 0.18639898616501017)*give a tolerance*"])
