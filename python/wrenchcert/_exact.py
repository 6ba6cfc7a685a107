"""ExactReal: a measure such as z, sign * sqrt(squared) with squared rational.

z is irrational in general (docs/theory.md §3: z² is rational, z need not
be), so it is kept as its sign and its exact square.  Comparisons with
numbers are decided exactly: an int, a Fraction or a Decimal is its exact
value, a float is its exact binary value (so ``z1 == 0.19705882352941177`` is
False for z1 = 67/340: no float equals 67/340).
"""

import math
import numbers
from decimal import Decimal
from fractions import Fraction

__all__ = ["ExactReal"]


def _sgn(x) -> int:
    return (x > 0) - (x < 0)


def _cmp_signed_sqrt(sign: int, squared: Fraction, r: Fraction) -> int:
    """Sign of sign*sqrt(squared) - r, exactly."""
    if sign == 0:
        return -_sgn(r)
    if sign > 0:
        return 1 if r < 0 else _sgn(squared - r * r)
    return -1 if r >= 0 else _sgn(r * r - squared)


def _nearest_double_sqrt(q: Fraction) -> float:
    """The double nearest sqrt(q) for q > 0 (round to odd, then one rounding)."""
    n, d = q.numerator, q.denominator
    k = 70 - (n.bit_length() - d.bit_length()) // 2  # sqrt(q) * 2^k has about 70 bits
    num, den = (n << (2 * k), d) if k >= 0 else (n, d << (-2 * k))
    r = math.isqrt(num // den)  # floor(sqrt(num / den))
    if r * r * den != num:
        r |= 1  # inexact: a sticky bit far below double precision
    return r / (1 << k) if k >= 0 else float(r << -k)


class ExactReal:
    """sign * sqrt(squared), exactly; or +inf; or a value known only by its sign.

    ``sign`` is -1, 0 or +1; ``squared`` the exact square (a Fraction; None
    for +inf and for an unavailable value); ``value`` the number itself when
    it is rational (a Fraction), else None.  ``str()`` is the exact text
    ("sqrt(4489/129200)", "67/340", "-sqrt(1/5)", "inf"), ``float()`` the
    nearest double.  A comparison that the available information cannot
    decide (an unavailable z1 against a number of its own sign) raises
    ValueError rather than guess.
    """

    __slots__ = ("_sign", "_squared", "_value", "_infinite", "_note", "_name")

    def __init__(self, sign: int, squared=None, *, infinite: bool = False, note: str = "", name: str = ""):
        if sign not in (-1, 0, 1):
            raise ValueError(f"sign must be -1, 0 or 1, got {sign!r}")
        if infinite and (sign != 1 or squared is not None):
            raise ValueError("+inf has sign 1 and no square")
        if squared is not None:
            squared = Fraction(squared)
            if squared < 0:
                raise ValueError(f"squared must be >= 0, got {squared}")
            if (squared == 0) != (sign == 0):
                raise ValueError(f"sign {sign} does not fit squared = {squared}")
        self._sign = sign
        self._squared = squared
        self._infinite = bool(infinite)
        self._note = note
        self._name = name
        self._value = None
        if squared is not None:
            root_n, root_d = math.isqrt(squared.numerator), math.isqrt(squared.denominator)
            if root_n * root_n == squared.numerator and root_d * root_d == squared.denominator:
                self._value = sign * Fraction(root_n, root_d)

    @classmethod
    def _from_measure(cls, sign, infinite, squared, note, name):
        return cls(sign, squared, infinite=infinite, note=note, name=name)

    # --- the exact value
    @property
    def sign(self) -> int:
        """-1, 0 or +1, exact (also for an unavailable value)."""
        return self._sign

    @property
    def squared(self):
        """The exact square (Fraction), or None (+inf, unavailable)."""
        return self._squared

    @property
    def value(self):
        """The value as a Fraction when it is rational, else None."""
        return self._value

    @property
    def is_rational(self) -> bool:
        return self._value is not None

    @property
    def is_infinite(self) -> bool:
        return self._infinite

    @property
    def available(self) -> bool:
        """False when only the sign is known exactly (note says why)."""
        return self._infinite or self._squared is not None

    @property
    def note(self) -> str:
        """How the value was computed, or why it is unavailable (the report's note)."""
        return self._note

    def _unavailable(self, what: str):
        name = self._name or "the value"
        return ValueError(f"{name} is not available exactly ({self._note or 'no exact square'}); "
                          f"only its sign ({self._sign:+d}) is known, which does not decide {what}")

    # --- conversions
    def __float__(self) -> float:
        if self._infinite:
            return math.inf
        if self._squared is None:
            raise self._unavailable("its float value")
        if self._value is not None:
            return float(self._value)
        return self._sign * _nearest_double_sqrt(self._squared)

    def __str__(self) -> str:
        if self._infinite:
            return "inf"
        if self._squared is None:
            return "unavailable"
        if self._value is not None:
            return str(self._value)
        return f"{'-' if self._sign < 0 else ''}sqrt({self._squared})"

    def __repr__(self) -> str:
        try:
            return f"ExactReal({str(self)!r})"
        except ValueError:  # more digits than Python prints (sys.set_int_max_str_digits)
            digits = self._squared.numerator.bit_length() * 30103 // 100000
            return f"ExactReal(<sign {self._sign:+d}, squared with a numerator of about {digits} digits>)"

    def __format__(self, spec: str) -> str:
        return format(str(self), spec) if not spec or spec[-1] == "s" else format(float(self), spec)

    def decimal(self, digits: int = 17) -> str:
        """Decimal text rounded from the exact value (as the JSON's decimal_text)."""
        if self._infinite:
            return "inf"
        if self._squared is None:
            return "unavailable"
        from . import _wrenchcert
        return _wrenchcert._signed_sqrt_decimal(self._sign, self._squared, digits)

    def __neg__(self) -> "ExactReal":
        if self._infinite:
            raise ValueError("-inf is not an ExactReal")
        return ExactReal(-self._sign, self._squared, note=self._note, name=f"-{self._name}" if self._name else "")

    def __abs__(self) -> "ExactReal":
        return self if self._sign >= 0 else -self

    def __bool__(self) -> bool:
        return self._sign != 0

    # --- exact comparisons
    def _cmp(self, other):
        """Sign of self - other, exactly; NotImplemented for non-numbers."""
        if isinstance(other, ExactReal):
            return self._cmp_exact(other)
        if isinstance(other, bool) or not isinstance(other, (numbers.Real, Decimal)):
            return NotImplemented
        if isinstance(other, numbers.Integral):
            other = int(other)  # numpy integers: Python ints, so that Fraction arithmetic stays exact Python
        if isinstance(other, Decimal) and not other.is_finite():
            other = float(other)  # Decimal("NaN"), Decimal("Infinity")
        if isinstance(other, float) or not isinstance(other, (numbers.Rational, Decimal)):
            other = float(other)
            if math.isnan(other):
                return None
            if math.isinf(other):
                return 0 if (other > 0 and self._infinite) else (1 if other < 0 else -1)
        if self._infinite:
            return 1
        r = Fraction(other)  # exact: ints, Fractions, Decimals, and floats by their binary value
        if self._squared is None:
            if self._sign > 0 and r <= 0:
                return 1
            if self._sign < 0 and r >= 0:
                return -1
            if self._sign == 0:
                return -_sgn(r)
            raise self._unavailable(f"a comparison with {other!r}")
        return _cmp_signed_sqrt(self._sign, self._squared, r)

    def _cmp_exact(self, other: "ExactReal") -> int:
        if self._infinite or other._infinite:
            return int(self._infinite) - int(other._infinite)
        if self._sign != other._sign:
            return _sgn(self._sign - other._sign)
        if self._sign == 0:
            return 0
        if self._squared is None or other._squared is None:
            raise (self if self._squared is None else other)._unavailable("a comparison of two values of the same sign")
        return self._sign * _sgn(self._squared - other._squared)

    def __eq__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else c == 0

    def __ne__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else c != 0

    def __lt__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else (c is not None and c < 0)

    def __le__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else (c is not None and c <= 0)

    def __gt__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else (c is not None and c > 0)

    def __ge__(self, other):
        c = self._cmp(other)
        return c if c is NotImplemented else (c is not None and c >= 0)

    def __hash__(self):
        if self._infinite:
            return hash(math.inf)
        if self._value is not None:
            return hash(self._value)  # equal to the Fraction, so hashed as it
        return hash(("wrenchcert.ExactReal", self._sign, self._squared))
