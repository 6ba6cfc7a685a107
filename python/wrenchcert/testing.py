"""Exact references inside another project's test suite (docs/python.md#testing).

``assert_exact(case, quantity, value, tolerance=None)`` checks one expected
value against the exact analysis, with the comparison the `verify-fixtures`
command makes (exact, or within an exact tolerance), and fails with a message
that shows the exact value and why the expectation fails::

    from wrenchcert.testing import assert_exact
    assert_exact(case, "z", 0.1864, tolerance=1e-4)

As a pytest plugin (``pytest_plugins = ["wrenchcert.testing"]`` in the
project's top-level conftest.py, or ``-p wrenchcert.testing``; installed with
pip it registers itself) it provides the fixture ``wrenchcert_exact``: the
same check, with each case analysed once per test session.

Quantities: "z", "z_squared", "z1", "z1_squared", "verdict" (or
"stability.verdict"), "internal_force" (or "internal_force.verdict"),
"facets".  Values follow the float rule (a float is its exact binary
value); verdicts are the JSON strings ("stable", "never", ...); +inf is
float("inf") or "inf".
"""

import json
import math
import numbers
from decimal import Decimal
from fractions import Fraction

from . import _wrenchcert
from ._build import exact_number
from ._errors import InputError
from ._wrenchcert import Analysis

__all__ = ["assert_exact", "ExactChecker", "wrenchcert_exact"]

_QUANTITIES = {
    "z": "z", "z_squared": "z_squared", "z1": "z1", "z1_squared": "z1_squared",
    "verdict": "stability.verdict", "stability.verdict": "stability.verdict",
    "internal_force": "internal_force.verdict", "internal_force.verdict": "internal_force.verdict",
    "facets": "facets",
}


def _quantity(quantity):
    try:
        return _QUANTITIES[quantity]
    except (KeyError, TypeError):
        raise ValueError(f"quantity must be one of {', '.join(_QUANTITIES)}; got {quantity!r}") from None


def _value_text(value, name):
    """The fixture text of a value: exact, floats by their binary value."""
    if isinstance(value, str):
        return value
    if isinstance(value, numbers.Real) and not isinstance(value, (bool, numbers.Rational, Decimal)):
        if math.isinf(float(value)) and float(value) > 0:
            return "inf"
    return str(exact_number(value, None, name))


def _analysis_of(case):
    if isinstance(case, Analysis):
        return case
    import wrenchcert
    return wrenchcert.analyze(case)


def _failure_message(analysis, quantity, value, tolerance, outcome):
    label = quantity.replace(".verdict", " verdict")
    ref, dec = outcome.reference, outcome.reference_decimal
    shown = f"{ref} = {dec}" if dec and dec != ref else ref
    where = f"{analysis.case.name}: "
    if quantity.endswith("verdict"):
        return f"{where}{label} is {ref}, expected {value!r}"
    if ref in ("none", "infeasible", "unavailable"):
        return f"{where}{label} has no exact value to compare: {outcome.reason}"
    if tolerance is not None:
        return (f"{where}{label} is {shown}, not within {tolerance!r} of {value!r} "
                f"({outcome.reason})")
    if "irrational" in outcome.reason:
        return (f"{where}{label} is irrational ({ref} = {dec}); no number written as a float or fraction equals it: "
                f"give a tolerance, or compare {label}_squared")
    if isinstance(value, float) and not isinstance(value, bool):
        binary = Fraction(value)
        return (f"{where}{label} is {shown} exactly; the float {value!r} is {binary} as a binary number, not {ref}: "
                f"compare with the string {ref!r} or Fraction({ref!r}), or give a tolerance")
    return f"{where}{label} is {shown}, expected {value!r} ({outcome.reason})"


def assert_exact(case, quantity, value, tolerance=None):
    """Assert that `quantity` of `case` equals `value` exactly, or within `tolerance` (decided exactly).

    ``case``: an Analysis (reused) or anything wrenchcert.analyze takes.
    Raises AssertionError with the exact value and the reason on failure;
    returns the FixtureOutcome on success.
    """
    q = _quantity(quantity)
    fixture = {"case": "<assert_exact>", "quantity": q, "value": _value_text(value, "value")}
    if tolerance is not None:
        if q.endswith("verdict"):
            raise ValueError("a verdict takes no tolerance (verdicts compare exactly)")
        fixture["tolerance"] = _value_text(tolerance, "tolerance")
    analysis = _analysis_of(case)
    try:
        outcome = _wrenchcert._check_fixture(analysis, json.dumps({"fixtures": [fixture]}), "<assert_exact>")
    except InputError as e:  # a malformed value or tolerance: the caller's argument
        raise ValueError(f"assert_exact: {e.expected} (value {value!r}, tolerance {tolerance!r})") from None
    if not outcome.passed:
        raise AssertionError(_failure_message(analysis, q, value, tolerance, outcome))
    return outcome


class ExactChecker:
    """assert_exact with each case analysed once (the pytest fixture wrenchcert_exact)."""

    def __init__(self):
        self._analyses = {}

    def analysis(self, case):
        """The Analysis of `case`, computed on first use (keyed by the case's JSON text)."""
        if isinstance(case, Analysis):
            return case
        import wrenchcert
        c = wrenchcert.load_case(case)
        key = (c.source, c.text)
        if key not in self._analyses:
            self._analyses[key] = wrenchcert.analyze(c)
        return self._analyses[key]

    def __call__(self, case, quantity, value, tolerance=None):
        return assert_exact(self.analysis(case), quantity, value, tolerance)


try:
    import pytest as _pytest
except ImportError:  # wrenchcert.testing.assert_exact works without pytest
    _pytest = None

if _pytest is not None:
    @_pytest.fixture(scope="session")
    def wrenchcert_exact():
        """A callable (case, quantity, value, tolerance=None) asserting exact references; each case analysed once per session."""
        return ExactChecker()
