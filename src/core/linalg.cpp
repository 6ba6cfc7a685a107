#include "wrenchcert/linalg.h"

#include "core/small_int.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace wrenchcert {

RMat RMat::identity(std::size_t n) {
  RMat m(n, n);
  for (std::size_t i = 0; i < n; ++i) m(i, i) = 1;
  return m;
}

RMat RMat::from_columns(const std::vector<RVec>& columns, std::size_t rows) {
  RMat m(rows, columns.size());
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (columns[c].size() != rows) throw std::invalid_argument("RMat::from_columns: column length mismatch");
    for (std::size_t r = 0; r < rows; ++r) m(r, c) = columns[c][r];
  }
  return m;
}

RVec RMat::column(std::size_t c) const {
  RVec v(rows);
  for (std::size_t r = 0; r < rows; ++r) v[r] = (*this)(r, c);
  return v;
}

RVec RMat::row(std::size_t r) const {
  return RVec(data.begin() + static_cast<long>(r * cols), data.begin() + static_cast<long>((r + 1) * cols));
}

RMat RMat::transposed() const {
  RMat t(cols, rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) t(c, r) = (*this)(r, c);
  return t;
}

RMat operator*(const RMat& a, const RMat& b) {
  if (a.cols != b.rows) throw std::invalid_argument("matrix product: shape mismatch");
  RMat p(a.rows, b.cols);
  Rational t;  // products in place: no temporaries, zeros of b skipped too
  for (std::size_t i = 0; i < a.rows; ++i)
    for (std::size_t k = 0; k < a.cols; ++k) {
      if (sgn(a(i, k)) == 0) continue;
      for (std::size_t j = 0; j < b.cols; ++j) {
        if (sgn(b(k, j)) == 0) continue;
        mpq_mul(t.get_mpq_t(), a(i, k).get_mpq_t(), b(k, j).get_mpq_t());
        mpq_add(p(i, j).get_mpq_t(), p(i, j).get_mpq_t(), t.get_mpq_t());
      }
    }
  return p;
}

namespace {

using internal::i128;
using internal::i64;

std::uint64_t gcd_u64(std::uint64_t a, std::uint64_t b) {
  while (b != 0) {
    const std::uint64_t t = a % b;
    a = b;
    b = t;
  }
  return a;
}

std::uint64_t magnitude(i64 x) { return x < 0 ? static_cast<std::uint64_t>(-x) : static_cast<std::uint64_t>(x); }

// num / den (den > 0, already in lowest terms) into out, when both fit in
// int64; false otherwise (the caller then uses GMP).
bool set_small(Rational& out, i128 num, i128 den) {
  i64 n, d;
  if (!internal::narrow(num, n) || !internal::narrow(den, d)) return false;
  mpq_set_si(out.get_mpq_t(), n, static_cast<unsigned long>(d));
  return true;
}

bool parts(const Rational& q, i64& n, i64& d) { return internal::to_small(q.get_num(), n) && internal::to_small(q.get_den(), d); }

// out = a * b for canonical a, b with int64 parts: GMP's own algorithm
// (cross-cancel the gcds, so the result is canonical) on machine words.
bool mul_small(Rational& out, const Rational& a, const Rational& b) {
  i64 an, ad, bn, bd;
  if (!parts(a, an, ad) || !parts(b, bn, bd)) return false;
  if (an == 0 || bn == 0) {
    out = 0;
    return true;
  }
  const i64 g1 = static_cast<i64>(gcd_u64(magnitude(an), static_cast<std::uint64_t>(bd)));
  const i64 g2 = static_cast<i64>(gcd_u64(magnitude(bn), static_cast<std::uint64_t>(ad)));
  return set_small(out, static_cast<i128>(an / g1) * (bn / g2), static_cast<i128>(ad / g2) * (bd / g1));
}

// out = a + sign b (sign = +-1) for canonical a, b with int64 parts:
// with g = gcd(ad, bd), t = an (bd / g) + sign bn (ad / g) and g2 = gcd(t, g),
// a + b = (t / g2) / ((ad / g) (bd / g2)) in lowest terms (GMP's algorithm).
bool add_small(Rational& out, const Rational& a, const Rational& b, int sign) {
  i64 an, ad, bn, bd;
  if (!parts(a, an, ad) || !parts(b, bn, bd)) return false;
  const i64 g = static_cast<i64>(gcd_u64(static_cast<std::uint64_t>(ad), static_cast<std::uint64_t>(bd)));
  const i128 t = static_cast<i128>(an) * (bd / g) + static_cast<i128>(sign) * bn * (ad / g);  // |t| < 2^127
  if (t == 0) {
    out = 0;
    return true;
  }
  i64 t64;
  if (!internal::narrow(t, t64)) return false;
  const i64 g2 = static_cast<i64>(gcd_u64(magnitude(t64), static_cast<std::uint64_t>(g)));
  return set_small(out, t64 / g2, static_cast<i128>(ad / g) * (bd / g2));
}

}  // namespace

namespace internal {
bool mul_small_rational(Rational& out, const Rational& a, const Rational& b) { return mul_small(out, a, b); }
bool add_small_rational(Rational& out, const Rational& a, const Rational& b, int sign) {
  return add_small(out, a, b, sign);
}
}  // namespace internal

RVec operator+(const RVec& a, const RVec& b) {
  if (a.size() != b.size()) throw std::invalid_argument("vector sum: length mismatch");
  RVec s(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!add_small(s[i], a[i], b[i], 1)) s[i] = a[i] + b[i];
  return s;
}

RVec operator-(const RVec& a, const RVec& b) {
  if (a.size() != b.size()) throw std::invalid_argument("vector difference: length mismatch");
  RVec s(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!add_small(s[i], a[i], b[i], -1)) s[i] = a[i] - b[i];
  return s;
}

RVec operator*(const Rational& s, const RVec& a) {
  RVec r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!mul_small(r[i], s, a[i])) r[i] = s * a[i];
  return r;
}

namespace {

// The machine-integer path of dot: the sum N / D of the products, with D
// the lcm of the products' denominators kept in int64 and N in __int128.
// False when a value leaves that range (the GMP path then decides).
bool rational_dot_small(const Rational* a, const Rational* b, std::size_t len, Rational& out) {
  using internal::i128;
  using internal::i64;
  i128 N = 0;
  i64 D = 1;
  for (std::size_t i = 0; i < len; ++i) {
    if (sgn(a[i]) == 0 || sgn(b[i]) == 0) continue;
    i64 an, ad, bn, bd, q;
    if (!internal::to_small(a[i].get_num(), an) || !internal::to_small(a[i].get_den(), ad) ||
        !internal::to_small(b[i].get_num(), bn) || !internal::to_small(b[i].get_den(), bd))
      return false;
    if (__builtin_mul_overflow(ad, bd, &q) || q == INT64_MIN) return false;
    const i128 p = static_cast<i128>(an) * bn;  // |p| < 2^126
    if (q == D) {
      if (__builtin_add_overflow(N, p, &N)) return false;
      continue;
    }
    // N / D + p / q = (N (q / g) + p (D / g)) / (D (q / g)), g = gcd(D, q).
    const i64 g = static_cast<i64>(gcd_u64(static_cast<std::uint64_t>(D), static_cast<std::uint64_t>(q)));
    const i64 qg = q / g, Dg = D / g;
    i128 t1, t2;
    i64 D2;
    if (__builtin_mul_overflow(N, static_cast<i128>(qg), &t1) || __builtin_mul_overflow(p, static_cast<i128>(Dg), &t2) ||
        __builtin_add_overflow(t1, t2, &N) || __builtin_mul_overflow(D, qg, &D2) || D2 == INT64_MIN)
      return false;
    D = D2;
  }
  out.get_num() = internal::to_integer(N);
  mpz_set_si(out.get_den_mpz_t(), D);
  out.canonicalize();
  return true;
}

// s = a . b over len entries: machine words when they suffice, else GMP
// with one reused product temporary, zeros skipped.
void dot_into(const Rational* a, const Rational* b, std::size_t len, Rational& s) {
  if (rational_dot_small(a, b, len, s)) return;
  s = 0;
  thread_local Rational prod;
  for (std::size_t i = 0; i < len; ++i)
    if (sgn(a[i]) != 0 && sgn(b[i]) != 0) {
      mpq_mul(prod.get_mpq_t(), a[i].get_mpq_t(), b[i].get_mpq_t());
      mpq_add(s.get_mpq_t(), s.get_mpq_t(), prod.get_mpq_t());
    }
}

}  // namespace

Rational dot(const RVec& a, const RVec& b) {
  if (a.size() != b.size()) throw std::invalid_argument("dot: length mismatch");
  Rational s;
  dot_into(a.data(), b.data(), a.size(), s);
  return s;
}

// Row by row through dot's machine-word path (the z1 certificate maps every
// generator through K^-1; inertia factors are small and often diagonal).
RVec operator*(const RMat& a, const RVec& x) {
  if (a.cols != x.size()) throw std::invalid_argument("matrix-vector product: shape mismatch");
  RVec y(a.rows);
  for (std::size_t i = 0; i < a.rows; ++i) dot_into(a.data.data() + i * a.cols, x.data(), a.cols, y[i]);
  return y;
}

RVec transpose_times(const RMat& a, const RVec& x) {
  if (a.rows != x.size()) throw std::invalid_argument("transposed matrix-vector product: shape mismatch");
  RVec out(a.cols);
  Rational t;  // one product buffer: no temporary per term
  for (std::size_t r = 0; r < a.rows; ++r) {
    if (sgn(x[r]) == 0) continue;
    for (std::size_t c = 0; c < a.cols; ++c) {
      if (sgn(a(r, c)) == 0) continue;
      mpq_mul(t.get_mpq_t(), a(r, c).get_mpq_t(), x[r].get_mpq_t());
      out[c] += t;
    }
  }
  return out;
}

bool is_zero(const RVec& a) {
  for (const auto& x : a)
    if (x != 0) return false;
  return true;
}

namespace {

using internal::i64;

// The rows of a scaled to integers (each by the lcm of its denominators, a
// positive factor that changes neither the row space nor the RREF), as int64
// when every scaled entry fits (`small`), else as GMP integers (`big`).
// `scale` (if given) receives each row's factor.
struct IntegerRows {
  std::vector<i64> small;
  std::vector<Integer> big;
  bool is_small = true;
};

// lcm of the row's denominators and the scaled entries, all in int64; false
// when anything leaves the range.
bool scale_row_small(const Rational* row, std::size_t cols, i64* out, i64& l) {
  l = 1;
  for (std::size_t j = 0; j < cols; ++j) {
    i64 d;
    if (!internal::to_small(row[j].get_den(), d)) return false;
    if (d == 1) continue;
    const i64 g = std::gcd(l, d);
    if (__builtin_mul_overflow(l / g, d, &l) || l == INT64_MIN) return false;
  }
  for (std::size_t j = 0; j < cols; ++j) {
    i64 nu, d;
    if (!internal::to_small(row[j].get_num(), nu)) return false;
    d = l == 1 ? 1 : mpz_get_si(row[j].get_den().get_mpz_t());
    if (__builtin_mul_overflow(nu, l / d, &out[j]) || out[j] == INT64_MIN) return false;
  }
  return true;
}

IntegerRows integer_rows(const RMat& a, std::vector<Integer>* scale = nullptr) {
  IntegerRows r;
  const std::size_t R = a.rows, C = a.cols;
  r.small.resize(R * C);
  std::vector<i64> ls(R, 1);
  for (std::size_t i = 0; i < R && r.is_small; ++i) r.is_small = scale_row_small(&a.data[i * C], C, &r.small[i * C], ls[i]);
  if (r.is_small) {
    if (scale)
      for (std::size_t i = 0; i < R; ++i) scale->emplace_back(static_cast<long>(ls[i]));
    return r;
  }
  r.small.clear();
  r.big.resize(R * C);
  Integer l, f;
  for (std::size_t i = 0; i < R; ++i) {
    l = 1;
    for (std::size_t j = 0; j < C; ++j) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), a(i, j).get_den().get_mpz_t());
    for (std::size_t j = 0; j < C; ++j) {
      mpz_divexact(f.get_mpz_t(), l.get_mpz_t(), a(i, j).get_den().get_mpz_t());
      mpz_mul(r.big[i * C + j].get_mpz_t(), a(i, j).get_num().get_mpz_t(), f.get_mpz_t());
    }
    if (scale) scale->push_back(l);
  }
  return r;
}

// Fraction-free elimination of the scaled rows: int64 first, GMP when a
// value leaves the int64 range (core/small_int.h).
void eliminate(IntegerRows& m, std::size_t rows, std::size_t cols, bool reduce, std::vector<std::size_t>& pivots,
               std::size_t* swaps) {
  if (m.is_small) {
    std::vector<i64> copy = m.small;
    if (internal::bareiss_small(copy, rows, cols, reduce, pivots, swaps)) {
      m.small = std::move(copy);
      return;
    }
    m.is_small = false;
    m.big.resize(rows * cols);
    for (std::size_t k = 0; k < rows * cols; ++k) m.big[k] = static_cast<long>(m.small[k]);
    m.small.clear();
  }
  internal::bareiss_big(m.big, rows, cols, reduce, pivots, swaps);
}

}  // namespace

std::vector<std::size_t> rref(RMat& a) {
  // Fraction-free Gauss-Jordan on the integer-scaled rows: every pivot row
  // ends with the same pivot d, so the (unique) reduced row echelon form is
  // the result divided by d, one canonicalisation per entry.
  const std::size_t R = a.rows, C = a.cols;
  std::vector<std::size_t> pivots;
  if (R == 0 || C == 0) return pivots;
  IntegerRows m = integer_rows(a);
  eliminate(m, R, C, true, pivots, nullptr);
  const std::size_t rk = pivots.size();
  std::vector<bool> is_pivot(C, false);
  for (auto p : pivots) is_pivot[p] = true;
  for (std::size_t i = 0; i < rk; ++i)
    for (std::size_t j = 0; j < C; ++j) {
      Rational& x = a(i, j);
      if (is_pivot[j]) {
        x = j == pivots[i] ? 1 : 0;
        continue;
      }
      if (m.is_small) {
        i64 nu = m.small[i * C + j], d = m.small[i * C + pivots[i]];
        if (nu == 0) { x = 0; continue; }
        if (d < 0) { nu = -nu; d = -d; }
        mpq_set_si(x.get_mpq_t(), nu, static_cast<unsigned long>(d));
      } else {
        const Integer& nu = m.big[i * C + j];
        if (sgn(nu) == 0) { x = 0; continue; }
        x.get_num() = nu;
        x.get_den() = m.big[i * C + pivots[i]];
      }
      x.canonicalize();
    }
  for (std::size_t i = rk; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j) a(i, j) = 0;
  return pivots;
}

std::size_t rank(RMat a) {
  if (a.rows == 0 || a.cols == 0) return 0;
  IntegerRows m = integer_rows(a);
  std::vector<std::size_t> pivots;
  eliminate(m, a.rows, a.cols, false, pivots, nullptr);
  return pivots.size();
}

std::vector<RVec> null_space(RMat a) {
  auto pivots = rref(a);
  std::vector<bool> is_pivot(a.cols, false);
  for (auto p : pivots) is_pivot[p] = true;
  std::vector<RVec> basis;
  for (std::size_t f = 0; f < a.cols; ++f) {
    if (is_pivot[f]) continue;
    RVec v(a.cols);
    v[f] = 1;
    for (std::size_t i = 0; i < pivots.size(); ++i) v[pivots[i]] = -a(i, f);
    basis.push_back(std::move(v));
  }
  return basis;
}

std::optional<RVec> solve(const RMat& a, const RVec& b) {
  if (b.size() != a.rows) throw std::invalid_argument("solve: shape mismatch");
  RMat aug(a.rows, a.cols + 1);
  for (std::size_t i = 0; i < a.rows; ++i) {
    for (std::size_t j = 0; j < a.cols; ++j) aug(i, j) = a(i, j);
    aug(i, a.cols) = b[i];
  }
  auto pivots = rref(aug);
  if (!pivots.empty() && pivots.back() == a.cols) return std::nullopt;
  RVec x(a.cols);
  for (std::size_t i = 0; i < pivots.size(); ++i) x[pivots[i]] = aug(i, a.cols);
  return x;
}

bool is_diagonal(const RMat& a) {
  for (std::size_t i = 0; i < a.rows; ++i)
    for (std::size_t j = 0; j < a.cols; ++j)
      if (i != j && sgn(a(i, j)) != 0) return false;
  return true;
}

RMat inverse(const RMat& a) {
  if (a.rows != a.cols) throw std::domain_error("inverse of a non-square matrix");
  std::size_t n = a.rows;
  // A diagonal matrix (a diagonal inertia's factor, the common case) inverts entrywise.
  if (is_diagonal(a)) {
    RMat inv(n, n);
    for (std::size_t i = 0; i < n; ++i) {
      if (sgn(a(i, i)) == 0) throw std::domain_error("inverse of a singular matrix");
      mpq_inv(inv(i, i).get_mpq_t(), a(i, i).get_mpq_t());
    }
    return inv;
  }
  RMat aug(n, 2 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) aug(i, j) = a(i, j);
    aug(i, n + i) = 1;
  }
  auto pivots = rref(aug);
  if (pivots.size() < n || pivots[n - 1] != n - 1) throw std::domain_error("inverse of a singular matrix");
  RMat inv(n, n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) inv(i, j) = aug(i, n + j);
  return inv;
}

Rational determinant(RMat a) {
  if (a.rows != a.cols) throw std::domain_error("determinant of a non-square matrix");
  const std::size_t n = a.rows;
  if (n == 0) return 1;
  // Bareiss on the integer-scaled rows: the last pivot is the determinant of
  // the row-permuted scaled matrix.
  std::vector<Integer> scale;
  IntegerRows m = integer_rows(a, &scale);
  std::vector<std::size_t> pivots;
  std::size_t swaps = 0;
  eliminate(m, n, n, false, pivots, &swaps);
  if (pivots.size() < n) return 0;
  Rational det = m.is_small ? Rational(static_cast<long>(m.small[n * n - 1])) : Rational(m.big[n * n - 1]);
  if (swaps % 2) det = -det;
  Integer l = 1;
  for (const auto& s : scale) l *= s;
  det /= l;
  return det;
}

bool is_symmetric(const RMat& a) {
  if (a.rows != a.cols) return false;
  for (std::size_t i = 0; i < a.rows; ++i)
    for (std::size_t j = i + 1; j < a.cols; ++j)
      if (a(i, j) != a(j, i)) return false;
  return true;
}

bool is_positive_definite(const RMat& a) {
  if (!is_symmetric(a)) return false;
  for (std::size_t k = 1; k <= a.rows; ++k) {
    RMat minor(k, k);
    for (std::size_t i = 0; i < k; ++i)
      for (std::size_t j = 0; j < k; ++j) minor(i, j) = a(i, j);
    if (determinant(minor) <= 0) return false;
  }
  return true;
}

RVec primitive_integer(const RVec& v) {
  if (is_zero(v)) return v;
  // In integers: v_i l = num_i (l / den_i), then divided by their gcd g
  // (exact divisions, no rational canonicalisation).
  Integer l = 1, g = 0, f;
  for (const auto& x : v)
    if (x.get_den() != 1) mpz_lcm(l.get_mpz_t(), l.get_mpz_t(), x.get_den().get_mpz_t());
  RVec r(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    Integer& nu = r[i].get_num();
    mpz_divexact(f.get_mpz_t(), l.get_mpz_t(), v[i].get_den().get_mpz_t());
    mpz_mul(nu.get_mpz_t(), v[i].get_num().get_mpz_t(), f.get_mpz_t());
    mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), nu.get_mpz_t());
  }
  for (auto& x : r) mpz_divexact(x.get_num_mpz_t(), x.get_num_mpz_t(), g.get_mpz_t());  // den stays 1
  return r;
}

std::optional<RVec> integer_kernel_vector(const std::vector<RVec>& rows, std::size_t cols) {
  std::vector<std::vector<Integer>> m;
  m.reserve(rows.size());
  for (const auto& r : rows) {
    if (r.size() != cols) throw std::invalid_argument("integer_kernel_vector: row length differs from cols");
    std::vector<Integer> row;
    row.reserve(cols);
    for (const auto& x : r) {
      if (x.get_den() != 1) throw std::invalid_argument("integer_kernel_vector: non-integer entry");
      row.push_back(x.get_num());
    }
    m.push_back(std::move(row));
  }
  auto x = integer_kernel(std::move(m), cols);
  if (!x) return std::nullopt;
  RVec out(cols);
  for (std::size_t j = 0; j < cols; ++j) out[j] = Rational((*x)[j]);
  return out;
}

std::optional<std::vector<Integer>> integer_kernel(std::vector<std::vector<Integer>> m, std::size_t cols) {
  for (const auto& r : m)
    if (r.size() != cols) throw std::invalid_argument("integer_kernel: row length differs from cols");
  {
    // int64 first (core/small_int.h); GMP below only when a value overflows.
    std::vector<i64> sm(m.size() * cols);
    bool small = true;
    for (std::size_t i = 0; i < m.size() && small; ++i)
      for (std::size_t j = 0; j < cols && small; ++j) small = internal::to_small(m[i][j], sm[i * cols + j]);
    std::vector<i64> x;
    if (small) switch (internal::small_integer_kernel(std::move(sm), m.size(), cols, x)) {
        case internal::SmallStatus::ok: {
          std::vector<Integer> out(cols);
          for (std::size_t j = 0; j < cols; ++j) out[j] = static_cast<long>(x[j]);
          return out;
        }
        case internal::SmallStatus::not_one_dimensional: return std::nullopt;
        case internal::SmallStatus::overflow: break;
      }
  }
  // Bareiss: after step k every entry below the pivots is a (k+1)-minor, so
  // the division by the previous pivot is exact.
  Integer prev = 1, t;
  std::size_t rank = 0;
  std::vector<std::size_t> pivot_col;
  for (std::size_t col = 0; col < cols && rank < m.size(); ++col) {
    std::size_t p = rank;
    while (p < m.size() && sgn(m[p][col]) == 0) ++p;
    if (p == m.size()) continue;
    std::swap(m[p], m[rank]);
    const auto& pr = m[rank];
    for (std::size_t i = rank + 1; i < m.size(); ++i) {
      auto& ri = m[i];
      for (std::size_t j = col + 1; j < cols; ++j) {
        mpz_mul(t.get_mpz_t(), pr[col].get_mpz_t(), ri[j].get_mpz_t());
        mpz_submul(t.get_mpz_t(), ri[col].get_mpz_t(), pr[j].get_mpz_t());
        mpz_divexact(ri[j].get_mpz_t(), t.get_mpz_t(), prev.get_mpz_t());
      }
      ri[col] = 0;
    }
    prev = pr[col];
    pivot_col.push_back(col);
    ++rank;
  }
  if (cols - rank != 1) return std::nullopt;
  std::size_t free_col = 0;
  for (std::size_t k = 0; k < rank && pivot_col[k] == free_col; ++k) ++free_col;
  // Back substitution with x_free = 1, kept integral by scaling the partial
  // solution: one gcd per row instead of a canonicalisation per operation.
  std::vector<Integer> xi(cols);
  xi[free_col] = 1;
  Integer g, q;
  for (std::size_t k = rank; k-- > 0;) {
    const std::size_t pc = pivot_col[k];
    Integer s = 0;
    for (std::size_t j = pc + 1; j < cols; ++j)
      if (sgn(m[k][j]) != 0 && sgn(xi[j]) != 0) mpz_addmul(s.get_mpz_t(), m[k][j].get_mpz_t(), xi[j].get_mpz_t());
    // m[k][pc] x_pc + s = 0: scale x by d / g, then x_pc = -s / g.
    mpz_gcd(g.get_mpz_t(), s.get_mpz_t(), m[k][pc].get_mpz_t());
    mpz_divexact(q.get_mpz_t(), m[k][pc].get_mpz_t(), g.get_mpz_t());
    if (q != 1)
      for (std::size_t j = pc + 1; j < cols; ++j)
        if (sgn(xi[j]) != 0) xi[j] *= q;
    mpz_divexact(xi[pc].get_mpz_t(), s.get_mpz_t(), g.get_mpz_t());
    xi[pc] = -xi[pc];
  }
  // Primitive (the minimal scaling above already gives coprime entries; the
  // gcd is a cheap safety net), first nonzero entry positive.
  Integer gg = 0;
  for (const auto& v : xi) mpz_gcd(gg.get_mpz_t(), gg.get_mpz_t(), v.get_mpz_t());
  std::size_t nz = 0;
  while (sgn(xi[nz]) == 0) ++nz;
  if (sgn(xi[nz]) < 0) gg = -gg;
  if (gg != 1)
    for (auto& v : xi) mpz_divexact(v.get_mpz_t(), v.get_mpz_t(), gg.get_mpz_t());
  return xi;
}

namespace {

// floor(scale * v_k / |v|_1 + 1/2) for every k, from doubles when that is
// provably the exact answer: every nonzero entry converts to a normal double
// (relative error <= 2^-52 each, so t = scale v_k / |v|_1 is off by less
// than (n + 3) * 2^-52 * scale < 1e-10 for n <= 1000 and scale < 1e6), and
// t + 1/2 is not within 1e-9 of an integer.  The result is then the exact
// one, bit for bit; a candidate only, but callers report it as a witness.
// False: some entry needs the exact computation.
bool rounded_unit_entries_from_doubles(const RVec& v, long scale, std::vector<long>& out) {
  if (v.size() > 1000) return false;
  std::vector<double> d(v.size());
  double l1 = 0;
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] == 0) continue;
    d[k] = to_double(v[k]);
    const double a = std::fabs(d[k]);
    if (!std::isfinite(a) || a < 1e-290 || a > 1e290) return false;
    l1 += a;
  }
  if (!(l1 > 0) || !std::isfinite(l1)) return false;
  out.assign(v.size(), 0);
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (v[k] == 0) continue;
    const double t = static_cast<double>(scale) * d[k] / l1 + 0.5;
    const double f = std::floor(t);
    if (t - f < 1e-9 || f + 1 - t < 1e-9) return false;
    out[k] = static_cast<long>(f);
  }
  return true;
}

}  // namespace

RVec rounded_unit_sum(const std::vector<RVec>& vectors, long scale) {
  RVec sum(vectors.empty() ? 0 : vectors.front().size());
  Integer f;
  std::vector<long> fast;
  for (const auto& v : vectors) {
    if (is_zero(v)) continue;
    if (std::fabs(static_cast<double>(scale)) < 1e6 && rounded_unit_entries_from_doubles(v, scale, fast)) {
      for (std::size_t k = 0; k < v.size() && k < sum.size(); ++k)
        if (fast[k] != 0) sum[k] += fast[k];
      continue;
    }
    Rational l1 = 0;
    for (const auto& x : v) l1 += abs(x);
    for (std::size_t k = 0; k < v.size() && k < sum.size(); ++k) {
      Rational t = Rational(scale) * v[k] / l1 + Rational(1, 2);
      mpz_fdiv_q(f.get_mpz_t(), t.get_num().get_mpz_t(), t.get_den().get_mpz_t());
      sum[k] += Rational(f);
    }
  }
  return sum;
}

RVec rounded_separator_candidate(const std::vector<RVec>& vectors, int max_corrections, long scale) {
  const std::size_t n = vectors.empty() ? 0 : vectors.front().size();
  if (max_corrections <= 0 || n == 0 || std::fabs(static_cast<double>(scale)) >= 1e6)
    return rounded_unit_sum(vectors, scale);
  // The rounded vectors in machine integers: |entries| <= scale, so y stays
  // below (count + max_corrections) scale and every y.r_j fits in __int128.
  thread_local std::vector<std::vector<long>> r;
  std::size_t count = 0;
  for (const auto& v : vectors) {
    if (is_zero(v)) continue;
    if (r.size() <= count) r.emplace_back();
    if (v.size() != n || !rounded_unit_entries_from_doubles(v, scale, r[count])) return rounded_unit_sum(vectors, scale);
    ++count;
  }
  r.resize(count);
  std::vector<long> y(n, 0);
  for (const auto& rj : r)
    for (std::size_t k = 0; k < n; ++k) y[k] += rj[k];
  auto dot_long = [&](const std::vector<long>& a) {
    __int128 s = 0;
    for (std::size_t k = 0; k < n; ++k) s += static_cast<__int128>(y[k]) * a[k];
    return s;
  };
  for (int step = 0; step < max_corrections; ++step) {
    const std::vector<long>* miss = nullptr;
    for (const auto& rj : r)
      if (dot_long(rj) <= 0) {
        miss = &rj;
        break;
      }
    if (!miss) break;
    for (std::size_t k = 0; k < n; ++k) y[k] += (*miss)[k];
  }
  RVec out(n);
  for (std::size_t k = 0; k < n; ++k) out[k] = y[k];
  return out;
}

int separator_correction_budget(std::size_t count) {
  return count == 0 ? 0 : static_cast<int>(std::min<std::size_t>(16 * count, 20000 / count));
}

std::vector<std::string> unit_decimals(const RVec& d, const RMat& metric, int significant) {
  std::vector<std::string> out;
  if (d.empty()) return out;
  const Rational norm2 = dot(d, metric * d);
  if (norm2 <= 0) throw std::domain_error("unit_decimals: d^T M d is not positive");
  for (const auto& x : d) out.push_back(sqrt_to_decimal(x * x / norm2, sgn(x), significant));
  return out;
}

Ldlt ldlt_positive_pivots(const RMat& M) {
  const std::size_t n = M.rows;
  Ldlt f{RMat::identity(n), RVec(n), 0};
  for (std::size_t j = 0; j < n; ++j) {
    // Zero entries of L are skipped (a diagonal M, the common case, has
    // nothing to eliminate).
    Rational s = M(j, j);
    for (std::size_t k = 0; k < j; ++k)
      if (sgn(f.L(j, k)) != 0) s -= f.L(j, k) * f.L(j, k) * f.D[k];
    if (s <= 0) return f;
    f.D[j] = s;
    f.positive_pivots = j + 1;
    for (std::size_t i = j + 1; i < n; ++i) {
      Rational t = M(i, j);
      for (std::size_t k = 0; k < j; ++k)
        if (sgn(f.L(i, k)) != 0 && sgn(f.L(j, k)) != 0) t -= f.L(i, k) * f.L(j, k) * f.D[k];
      if (sgn(t) != 0) f.L(i, j) = t / f.D[j];
    }
  }
  return f;
}

}  // namespace wrenchcert
