// Exact integer kernels on machine words first, GMP only on overflow
// (internal; docs/notes.md, "Performance (issue 13)").
//
// Most inputs have short integers once scaled (planar tasks and 4-edge
// pyramids: entries of about 10 bits), where GMP's allocation and gcds cost far
// more than the arithmetic.  Every kernel here therefore runs on int64 with
// __int128 products first and redoes the whole computation in GMP integers as
// soon as a value leaves the range (__builtin_*_overflow, or a range check
// before narrowing).  The fast path never changes a result: both paths compute
// the same exact integers, and the tests (tests/core/small_int_test.cpp)
// compare them on random and extreme inputs (entries near 2^63).
//
// The int64 range used is [-(2^63 - 1), 2^63 - 1]: -2^63 is treated as an
// overflow, so that negation and absolute values can never overflow.
#pragma once

#include "wrenchcert/rational.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wrenchcert::internal {

using i64 = std::int64_t;
using i128 = __int128;

static_assert(sizeof(long) == 8, "the int64 fast paths read GMP integers through long");

constexpr i64 kSmallMax = INT64_MAX;  // |x| <= kSmallMax on the fast path

/// z as int64 when |z| <= 2^63 - 1.
inline bool to_small(const Integer& z, i64& out) {
  if (!mpz_fits_slong_p(z.get_mpz_t())) return false;
  const long v = mpz_get_si(z.get_mpz_t());
  if (v == INT64_MIN) return false;
  out = v;
  return true;
}

/// x as int64 when |x| <= 2^63 - 1.
inline bool narrow(i128 x, i64& out) {
  if (x > kSmallMax || x < -kSmallMax) return false;
  out = static_cast<i64>(x);
  return true;
}

/// An exact Integer from an __int128.
Integer to_integer(i128 x);

/// out = a * b and out = a + sign b (sign = +-1) on machine words, for
/// canonical a, b with int64 parts; the result is canonical, the value GMP
/// gives.  False (out unspecified) when a part or the result leaves int64:
/// the caller then uses GMP.  (src/core/linalg.cpp; out must not alias.)
bool mul_small_rational(Rational& out, const Rational& a, const Rational& b);
bool add_small_rational(Rational& out, const Rational& a, const Rational& b, int sign);

/// sum a[k] b[k] exactly in __int128; false when a partial sum overflows.
/// (Each product of two values in the int64 range fits: |a b| < 2^126.)
inline bool dot_small(const i64* a, const i64* b, std::size_t n, i128& out) {
  i128 s = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (__builtin_add_overflow(s, static_cast<i128>(a[k]) * b[k], &s)) return false;
  out = s;
  return true;
}

/// A rational vector scaled to integers: v = num / den with den > 0 the lcm
/// of v's denominators.  Built once for vectors used in many dot products;
/// the numerators and the denominator are also kept as int64 when all fit.
class ScaledVector {
 public:
  ScaledVector() = default;
  explicit ScaledVector(const RVec& v);
  /// An integer vector (den = 1).
  explicit ScaledVector(const std::vector<Integer>& v);

  std::size_t size() const { return num_.size(); }
  const std::vector<Integer>& numerators() const { return num_; }
  const Integer& denominator() const { return den_; }
  /// Numerators and denominator all in the int64 range.
  bool small() const { return small_; }
  const i64* small_numerators() const { return small_num_.data(); }
  i64 small_denominator() const { return small_den_; }

 private:
  void make_small();
  std::vector<Integer> num_;
  Integer den_ = 1;
  bool small_ = false;
  std::vector<i64> small_num_;
  i64 small_den_ = 1;
};

/// sign(a . b) exactly (a, b of one length).
int dot_sign(const ScaledVector& a, const ScaledVector& b);
/// sign(a . b - c) exactly.
int dot_compare(const ScaledVector& a, const ScaledVector& b, const Rational& c);
/// a . b exactly.
Rational dot_exact(const ScaledVector& a, const ScaledVector& b);

/// Fraction-free (Bareiss) elimination of the rows x cols integer matrix m
/// (row-major), in place.  Pivots: for each column in turn, the first
/// remaining row with a nonzero entry there is swapped up; `pivots` gets the
/// pivot column of each nonzero row (its size is the rank).  With `reduce`
/// (Gauss-Jordan form) the rows above each pivot are eliminated as well, so
/// that at the end every pivot row i has the same entry d (the last pivot)
/// in its pivot column and zeros in the other pivot columns: the reduced row
/// echelon form is m / d.  Without it the result is the Bareiss echelon form
/// (row k's pivot is the k-th leading minor of the row-permuted matrix).
/// Rows from the rank down are zero at the end.  `swaps` (if given) counts the
/// row exchanges.  Every division is exact (the entries are minors).
///
/// The int64 version returns false as soon as a value leaves the int64 range
/// (m is then unspecified: restart from the input with the GMP version).
bool bareiss_small(std::vector<i64>& m, std::size_t rows, std::size_t cols, bool reduce,
                   std::vector<std::size_t>& pivots, std::size_t* swaps = nullptr);
void bareiss_big(std::vector<Integer>& m, std::size_t rows, std::size_t cols, bool reduce,
                 std::vector<std::size_t>& pivots, std::size_t* swaps = nullptr);

/// The primitive integer generator of the null space of the integer rows
/// (all of length cols) when it is one-dimensional, first nonzero entry
/// positive, on int64: `status` is ok (x set), not_one_dimensional, or
/// overflow (redo in GMP: linalg.h integer_kernel).
enum class SmallStatus { ok, not_one_dimensional, overflow };
SmallStatus small_integer_kernel(std::vector<i64> m, std::size_t rows, std::size_t cols, std::vector<i64>& x);

}  // namespace wrenchcert::internal
