// Exact rational numbers: the one number type of wrenchcert's exact path.
//
// Every number a user writes is read from its text into a Rational; nothing
// passes through a double.  Rounding happens only in the to_decimal* printers,
// which round the exact value.
#pragma once

#include <gmpxx.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace wrenchcert {

/// GMP rational (gmpxx), always in canonical form (gcd 1, positive denominator).
using Rational = mpq_class;
using Integer = mpz_class;
/// A column vector of rationals.
using RVec = std::vector<Rational>;

/// Parse the exact value of a decimal or fraction text.
///
/// Accepted: optional sign, digits with an optional fractional part and an
/// optional exponent ("-0.25", "1e-9", "3.5E+2"), or a fraction "p/q" whose
/// parts are such decimals ("-3/10", "1.5/7").  Rejects everything else
/// (empty text, "nan", "inf", "0x10", a zero denominator) with std::nullopt.
/// `max_digits` bounds the digit count and |exponent| (a resource limit).
std::optional<Rational> parse_rational(std::string_view text,
                                       std::size_t max_digits = 100000);

/// Exact canonical text "p/q", or "p" when the denominator is 1.
std::string to_string(const Rational& q);

/// Decimal text of q rounded to `significant` significant digits (round half
/// away from zero), in plain notation when the exponent is moderate and in
/// scientific notation ("1.25e-12") otherwise.  Exactly 0 prints "0".
std::string to_decimal(const Rational& q, int significant = 17);

/// Decimal text of sign * sqrt(q) for q >= 0, rounded to `significant`
/// significant digits, computed from the exact q with integer square roots
/// (no floating point).  Throws std::invalid_argument if q < 0.
std::string sqrt_to_decimal(const Rational& q, int sign = 1, int significant = 17);

/// If q >= 0 is the square of a rational, that rational (>= 0); else nullopt.
std::optional<Rational> exact_sqrt(const Rational& q);

/// Sign of q: -1, 0 or +1.
inline int sign(const Rational& q) { return sgn(q); }

/// Closest double (for the floating-point comparison path and pictures only).
double to_double(const Rational& q);

/// q as a normal double (|q| between DBL_MIN and DBL_MAX, or 0), or nullopt
/// when q is outside that range (1e400, 1e-400, subnormals): for the
/// floating-point side only, which reports such data as not representable.
std::optional<double> to_normal_double(const Rational& q);

/// A decimal string ("1.5e-3") as a normal double, or nullopt when its value
/// overflows, underflows or is subnormal (the exact text is then the only
/// faithful form).  Never throws.
std::optional<double> decimal_to_normal_double(const std::string& text);

}  // namespace wrenchcert
