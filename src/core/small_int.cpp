#include "core/small_int.h"

#include <numeric>
#include <utility>

namespace wrenchcert::internal {

Integer to_integer(i128 x) {
  const bool negative = x < 0;
  // The magnitude as unsigned: well defined for every value, -2^127 included.
  const unsigned __int128 u = negative ? -static_cast<unsigned __int128>(x) : static_cast<unsigned __int128>(x);
  Integer z;
  mpz_set_ui(z.get_mpz_t(), static_cast<unsigned long>(u >> 64));
  mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), 64);
  mpz_add_ui(z.get_mpz_t(), z.get_mpz_t(), static_cast<unsigned long>(u));
  if (negative) mpz_neg(z.get_mpz_t(), z.get_mpz_t());
  return z;
}

// --- scaled vectors ------------------------------------------------------------

ScaledVector::ScaledVector(const RVec& v) {
  for (const auto& q : v) mpz_lcm(den_.get_mpz_t(), den_.get_mpz_t(), q.get_den().get_mpz_t());
  num_.resize(v.size());
  Integer f;
  for (std::size_t k = 0; k < v.size(); ++k) {
    mpz_divexact(f.get_mpz_t(), den_.get_mpz_t(), v[k].get_den().get_mpz_t());
    mpz_mul(num_[k].get_mpz_t(), v[k].get_num().get_mpz_t(), f.get_mpz_t());
  }
  make_small();
}

ScaledVector::ScaledVector(const std::vector<Integer>& v) : num_(v) { make_small(); }

void ScaledVector::make_small() {
  small_ = to_small(den_, small_den_);
  small_num_.assign(num_.size(), 0);
  for (std::size_t k = 0; k < num_.size() && small_; ++k) small_ = to_small(num_[k], small_num_[k]);
  if (!small_) small_num_.clear();
}

namespace {

// The GMP path: sum of the numerator products, into a reused accumulator
// (no allocation once it has grown).
const Integer& numerator_dot(const ScaledVector& a, const ScaledVector& b) {
  thread_local Integer acc;
  acc = 0;
  const auto& x = a.numerators();
  const auto& y = b.numerators();
  for (std::size_t k = 0; k < x.size(); ++k) mpz_addmul(acc.get_mpz_t(), x[k].get_mpz_t(), y[k].get_mpz_t());
  return acc;
}

}  // namespace

int dot_sign(const ScaledVector& a, const ScaledVector& b) {
  i128 s;
  if (a.small() && b.small() && dot_small(a.small_numerators(), b.small_numerators(), a.size(), s))
    return (s > 0) - (s < 0);
  return sgn(numerator_dot(a, b));  // the denominators are positive
}

int dot_compare(const ScaledVector& a, const ScaledVector& b, const Rational& c) {
  // a.b - c = N / (Da Db) - p / q has the sign of N q - p Da Db (q, Da, Db > 0).
  i128 s;
  i64 p, q;
  if (a.small() && b.small() && to_small(c.get_num(), p) && to_small(c.get_den(), q) &&
      dot_small(a.small_numerators(), b.small_numerators(), a.size(), s)) {
    i128 lhs, rhs = static_cast<i128>(p) * a.small_denominator();
    if (!__builtin_mul_overflow(s, static_cast<i128>(q), &lhs) &&
        !__builtin_mul_overflow(rhs, static_cast<i128>(b.small_denominator()), &rhs))
      return (lhs > rhs) - (lhs < rhs);
  }
  thread_local Integer lhs, rhs;
  mpz_mul(lhs.get_mpz_t(), numerator_dot(a, b).get_mpz_t(), c.get_den().get_mpz_t());
  mpz_mul(rhs.get_mpz_t(), c.get_num().get_mpz_t(), a.denominator().get_mpz_t());
  mpz_mul(rhs.get_mpz_t(), rhs.get_mpz_t(), b.denominator().get_mpz_t());
  return mpz_cmp(lhs.get_mpz_t(), rhs.get_mpz_t()) > 0 ? 1 : (mpz_cmp(lhs.get_mpz_t(), rhs.get_mpz_t()) < 0 ? -1 : 0);
}

Rational dot_exact(const ScaledVector& a, const ScaledVector& b) {
  Rational r;
  i128 s;
  if (a.small() && b.small() && dot_small(a.small_numerators(), b.small_numerators(), a.size(), s))
    r.get_num() = to_integer(s);
  else
    r.get_num() = numerator_dot(a, b);
  mpz_mul(r.get_den_mpz_t(), a.denominator().get_mpz_t(), b.denominator().get_mpz_t());
  r.canonicalize();
  return r;
}

// --- Bareiss elimination ---------------------------------------------------------

bool bareiss_small(std::vector<i64>& m, std::size_t rows, std::size_t cols, bool reduce,
                   std::vector<std::size_t>& pivots, std::size_t* swaps) {
  pivots.clear();
  if (swaps) *swaps = 0;
  std::size_t r = 0;
  i64 prev = 1;
  for (std::size_t c = 0; c < cols && r < rows; ++c) {
    std::size_t p = r;
    while (p < rows && m[p * cols + c] == 0) ++p;
    if (p == rows) continue;
    if (p != r) {
      // Rows from r down are zero left of c.
      for (std::size_t j = c; j < cols; ++j) std::swap(m[p * cols + j], m[r * cols + j]);
      if (swaps) ++*swaps;
    }
    const i64* rr = &m[r * cols];
    const i64 pv = rr[c];
    for (std::size_t i = reduce ? 0 : r + 1; i < rows; ++i) {
      if (i == r) continue;
      i64* ri = &m[i * cols];
      const i64 f = ri[c];
      // Rows above r (reduce only) scale in every column; rows below are zero left of c.
      for (std::size_t j = i < r ? 0 : c + 1; j < cols; ++j) {
        if (j == c) continue;
        const i128 t = static_cast<i128>(pv) * ri[j] - static_cast<i128>(f) * rr[j];  // |t| < 2^127
        i64 t64;
        if (narrow(t, t64)) {  // the common case: a 64-bit division
          ri[j] = prev == 1 ? t64 : t64 / prev;  // exact
        } else if (prev == 1 || !narrow(t / prev, ri[j])) {
          return false;
        }
      }
      ri[c] = 0;
    }
    pivots.push_back(c);
    prev = pv;
    ++r;
  }
  return true;
}

void bareiss_big(std::vector<Integer>& m, std::size_t rows, std::size_t cols, bool reduce,
                 std::vector<std::size_t>& pivots, std::size_t* swaps) {
  pivots.clear();
  if (swaps) *swaps = 0;
  std::size_t r = 0;
  Integer prev = 1, t;
  for (std::size_t c = 0; c < cols && r < rows; ++c) {
    std::size_t p = r;
    while (p < rows && sgn(m[p * cols + c]) == 0) ++p;
    if (p == rows) continue;
    if (p != r) {
      for (std::size_t j = c; j < cols; ++j) mpz_swap(m[p * cols + j].get_mpz_t(), m[r * cols + j].get_mpz_t());
      if (swaps) ++*swaps;
    }
    const Integer* rr = &m[r * cols];
    const Integer& pv = rr[c];
    const bool divide = prev != 1;
    for (std::size_t i = reduce ? 0 : r + 1; i < rows; ++i) {
      if (i == r) continue;
      Integer* ri = &m[i * cols];
      const Integer& f = ri[c];
      for (std::size_t j = i < r ? 0 : c + 1; j < cols; ++j) {
        if (j == c) continue;
        mpz_mul(t.get_mpz_t(), pv.get_mpz_t(), ri[j].get_mpz_t());
        if (sgn(f) != 0) mpz_submul(t.get_mpz_t(), f.get_mpz_t(), rr[j].get_mpz_t());
        if (divide) mpz_divexact(ri[j].get_mpz_t(), t.get_mpz_t(), prev.get_mpz_t());
        else mpz_swap(ri[j].get_mpz_t(), t.get_mpz_t());
      }
      ri[c] = 0;
    }
    pivots.push_back(c);
    prev = pv;
    ++r;
  }
}

SmallStatus small_integer_kernel(std::vector<i64> m, std::size_t rows, std::size_t cols, std::vector<i64>& x) {
  std::vector<std::size_t> pivot_col;
  if (!bareiss_small(m, rows, cols, false, pivot_col)) return SmallStatus::overflow;
  const std::size_t rank = pivot_col.size();
  if (cols - rank != 1) return SmallStatus::not_one_dimensional;
  std::size_t free_col = 0;
  for (std::size_t k = 0; k < rank && pivot_col[k] == free_col; ++k) ++free_col;
  // Back substitution with x_free = 1, kept integral by scaling the partial
  // solution (as linalg.cpp's GMP version does).
  x.assign(cols, 0);
  x[free_col] = 1;
  for (std::size_t k = rank; k-- > 0;) {
    const std::size_t pc = pivot_col[k];
    const i64* row = &m[k * cols];
    i128 s = 0;
    for (std::size_t j = pc + 1; j < cols; ++j)
      if (row[j] != 0 && x[j] != 0 && __builtin_add_overflow(s, static_cast<i128>(row[j]) * x[j], &s))
        return SmallStatus::overflow;
    // row[pc] x_pc + s = 0: scale x by d / g, then x_pc = -s / g.
    const i64 d = row[pc];
    const unsigned __int128 us = s < 0 ? -static_cast<unsigned __int128>(s) : static_cast<unsigned __int128>(s);
    const std::uint64_t ud = static_cast<std::uint64_t>(d < 0 ? -d : d);
    const std::uint64_t g = std::gcd(static_cast<std::uint64_t>(us % ud), ud);
    const i64 q = d / static_cast<i64>(g);
    if (q != 1)
      for (std::size_t j = pc + 1; j < cols; ++j)
        if (x[j] != 0 && (__builtin_mul_overflow(x[j], q, &x[j]) || x[j] == INT64_MIN)) return SmallStatus::overflow;
    i64 v;
    if (!narrow(s / static_cast<i128>(g), v)) return SmallStatus::overflow;
    x[pc] = -v;
  }
  std::uint64_t gg = 0;
  for (i64 v : x) gg = std::gcd(gg, static_cast<std::uint64_t>(v < 0 ? -v : v));
  std::size_t nz = 0;
  while (x[nz] == 0) ++nz;
  const i64 div = x[nz] < 0 ? -static_cast<i64>(gg) : static_cast<i64>(gg);
  if (div != 1)
    for (auto& v : x) v /= div;
  return SmallStatus::ok;
}

}  // namespace wrenchcert::internal
