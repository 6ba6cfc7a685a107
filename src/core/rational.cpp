#include "wrenchcert/rational.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace wrenchcert {
namespace {

// Parse one decimal "[+-]digits[.digits][(e|E)[+-]digits]" exactly.
std::optional<Rational> parse_decimal(std::string_view s, std::size_t max_digits) {
  std::size_t i = 0;
  bool negative = false;
  if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
  std::string digits;
  std::size_t frac_digits = 0;
  bool any = false;
  while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) { digits += s[i++]; any = true; }
  if (i < s.size() && s[i] == '.') {
    ++i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) {
      digits += s[i++];
      ++frac_digits;
      any = true;
    }
  }
  if (!any || digits.size() > max_digits) return std::nullopt;
  long exponent = 0;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    bool eneg = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
    std::string e;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) e += s[i++];
    if (e.empty() || e.size() > 9) return std::nullopt;
    exponent = std::stol(e);
    if (static_cast<std::size_t>(exponent) > max_digits) return std::nullopt;
    if (eneg) exponent = -exponent;
  }
  if (i != s.size()) return std::nullopt;
  Integer mantissa(digits, 10);
  exponent -= static_cast<long>(frac_digits);
  Integer ten_pow;
  mpz_ui_pow_ui(ten_pow.get_mpz_t(), 10, static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
  Rational q = exponent < 0 ? Rational(mantissa, ten_pow) : Rational(mantissa * ten_pow);
  q.canonicalize();
  if (negative) q = -q;
  return q;
}

// floor(sqrt(n)) for n >= 0.
Integer isqrt(const Integer& n) {
  Integer r;
  mpz_sqrt(r.get_mpz_t(), n.get_mpz_t());
  return r;
}

Integer pow10(long e) {
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(e));
  return p;
}

// Decimal digits of a positive integer.
long digit_count(const Integer& n) { return static_cast<long>(n.get_str().size()); }

// Format a positive value given as integer `digits` (exactly `significant`
// digits, possibly one more after rounding carry) times 10^exp10.
std::string format_scaled(bool negative, Integer digits, long exp10, int significant, bool exact) {
  std::string d = digits.get_str();
  if (static_cast<int>(d.size()) > significant) {  // rounding carried into a new digit (99.. -> 100..)
    d.pop_back();
    ++exp10;
  }
  // value = 0.d1d2... * 10^(exp10 + len)
  long point = exp10 + static_cast<long>(d.size());  // position of decimal point from the left of d
  std::string out = negative ? "-" : "";
  // Trailing zeros of an exact decimal carry no information; those of a
  // rounded one state its precision, so they stay.
  if (exact)
    while (d.size() > 1 && d.back() == '0') d.pop_back();
  if (point > 21 || point < -6) {
    out += d.substr(0, 1);
    if (d.size() > 1) out += "." + d.substr(1);
    out += "e" + std::to_string(point - 1);
    return out;
  }
  if (point <= 0) {
    out += "0." + std::string(static_cast<std::size_t>(-point), '0') + d;
  } else if (point >= static_cast<long>(d.size())) {
    out += d + std::string(static_cast<std::size_t>(point - static_cast<long>(d.size())), '0');
  } else {
    out += d.substr(0, static_cast<std::size_t>(point)) + "." + d.substr(static_cast<std::size_t>(point));
  }
  return out;
}

}  // namespace

std::optional<Rational> parse_rational(std::string_view text, std::size_t max_digits) {
  // Surrounding whitespace is not accepted: numbers are data, not prose.
  auto slash = text.find('/');
  if (slash == std::string_view::npos) return parse_decimal(text, max_digits);
  auto num = parse_decimal(text.substr(0, slash), max_digits);
  auto den = parse_decimal(text.substr(slash + 1), max_digits);
  if (!num || !den || *den == 0) return std::nullopt;
  return Rational(*num / *den);
}

std::string to_string(const Rational& q) {
  if (q.get_den() == 1) return q.get_num().get_str();
  return q.get_num().get_str() + "/" + q.get_den().get_str();
}

std::string to_decimal(const Rational& q, int significant) {
  if (q == 0) return "0";
  if (significant < 1) significant = 1;
  bool negative = q < 0;
  Rational a = abs(q);
  Integer num = a.get_num(), den = a.get_den();
  // Find e with 10^(significant-1) <= a * 10^-e < 10^significant.
  long e = digit_count(num) - digit_count(den) - significant;
  auto scaled_floor = [&](long ex) {
    Integer n = num, d = den;
    if (ex < 0) n *= pow10(-ex); else d *= pow10(ex);
    Integer f;
    mpz_fdiv_q(f.get_mpz_t(), n.get_mpz_t(), d.get_mpz_t());
    return f;
  };
  while (digit_count(scaled_floor(e)) > significant) ++e;
  while (digit_count(scaled_floor(e)) < significant) --e;
  // Round half away from zero: floor(a*10^-e + 1/2).
  Integer n = num * 2, d = den * 2;
  if (e < 0) n *= pow10(-e); else d *= pow10(e);
  n += den * (e < 0 ? Integer(1) : pow10(e));  // + 1/2 in units of the scaled denominator
  Integer r;
  mpz_fdiv_q(r.get_mpz_t(), n.get_mpz_t(), d.get_mpz_t());
  Rational scaled = e < 0 ? Rational(a * Rational(pow10(-e))) : Rational(a / Rational(pow10(e)));
  return format_scaled(negative, r, e, significant, scaled.get_den() == 1);
}

std::string sqrt_to_decimal(const Rational& q, int sign_, int significant) {
  if (q < 0) throw std::invalid_argument("sqrt_to_decimal of a negative number");
  if (q == 0 || sign_ == 0) return "0";
  if (auto r = exact_sqrt(q)) return to_decimal(sign_ < 0 ? Rational(-*r) : *r, significant);
  // sqrt(p/q) * 10^-e  = sqrt(p * 10^-2e / q): pick e so the integer part has
  // `significant` digits, then round with one guard comparison done exactly.
  Integer num = q.get_num(), den = q.get_den();
  long e = (digit_count(num) - digit_count(den)) / 2 - significant;
  auto scaled_floor = [&](long ex) {
    Integer n = num, d = den;
    if (ex < 0) n *= pow10(-2 * ex); else d *= pow10(2 * ex);
    Integer f;
    mpz_fdiv_q(f.get_mpz_t(), n.get_mpz_t(), d.get_mpz_t());
    return isqrt(f);  // floor(sqrt(floor(x))) == floor(sqrt(x))
  };
  while (digit_count(scaled_floor(e)) > significant) ++e;
  while (digit_count(scaled_floor(e)) < significant) --e;
  Integer f = scaled_floor(e);
  // Round: compare sqrt(x) with f + 1/2  <=>  4x with (2f+1)^2 (x irrational-root, never equal).
  Integer n = num * 4, d = den;
  if (e < 0) n *= pow10(-2 * e); else d *= pow10(2 * e);
  Integer h = 2 * f + 1;
  if (n > h * h * d) f += 1;
  return format_scaled(sign_ < 0, f, e, significant, false);
}

std::optional<Rational> exact_sqrt(const Rational& q) {
  if (q < 0) return std::nullopt;
  if (!mpz_perfect_square_p(q.get_num().get_mpz_t()) || !mpz_perfect_square_p(q.get_den().get_mpz_t()))
    return std::nullopt;
  Rational r(isqrt(q.get_num()), isqrt(q.get_den()));
  r.canonicalize();
  return r;
}

// mpq_get_d (truncation toward zero) without GMP when both parts are below
// 2^53: then they are exact doubles, n / d is the rounded quotient, and the
// fma residual n - q d is exact, so its sign says whether rounding went away
// from zero; one step toward zero then gives the truncated value.  The same
// double as get_d() bit for bit (GLPK's input, hence its bases, unchanged).
double to_double(const Rational& q) {
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  constexpr mp_limb_t kExact = mp_limb_t(1) << 53;
  if (mpz_size(num) <= 1 && mpz_size(den) == 1 && mpz_getlimbn(num, 0) < kExact && mpz_getlimbn(den, 0) < kExact) {
    const double n = static_cast<double>(mpz_getlimbn(num, 0)), d = static_cast<double>(mpz_getlimbn(den, 0));
    double v = n / d;
    if (std::fma(-v, d, n) < 0) v = std::nextafter(v, 0.0);  // v > n / d >= 0
    return mpz_sgn(num) < 0 ? -v : v;
  }
  return q.get_d();
}

std::optional<double> to_normal_double(const Rational& q) {
  if (q == 0) return 0.0;
  // Compare exactly before converting: get_d() would wrap or flush silently.
  static const Rational max_normal(std::numeric_limits<double>::max());
  static const Rational min_normal(std::numeric_limits<double>::min());
  const Rational a = abs(q);
  if (a > max_normal || a < min_normal) return std::nullopt;
  return q.get_d();
}

std::optional<double> decimal_to_normal_double(const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(d)) return std::nullopt;
  if (d != 0 && std::fabs(d) < std::numeric_limits<double>::min()) return std::nullopt;
  return d;
}

}  // namespace wrenchcert
