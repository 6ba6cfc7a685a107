#include "hull/small_lp.h"

#include "hull/glpk.h"

#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace wrenchcert::internal {

namespace {

// q * l as int64 (l a multiple of q's denominator).
bool scaled(const Rational& q, i64 l, i64& out) {
  i64 nu, d;
  if (!to_small(q.get_num(), nu) || !to_small(q.get_den(), d)) return false;
  return !__builtin_mul_overflow(nu, l / d, &out) && out != INT64_MIN;
}

bool add_product(i128& acc, i64 a, i64 b) { return !__builtin_add_overflow(acc, static_cast<i128>(a) * b, &acc); }

// Reused buffers: no allocation once they have grown.
struct Scratch {
  std::vector<int> ia, ja;
  std::vector<double> ar;
  std::vector<std::size_t> basic_cols, tight_rows, pivots;
  std::vector<i64> m, xn, yn;
  std::vector<Integer> big, xb, yb;  // the GMP path
  std::vector<i64> col_l, col_g, c_num, c_den;  // the column scaling
  std::vector<char> start;                      // the start basis's columns
  Integer dx, dy, acc, t;
};
Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

// GLPK's optimal basis (max c.x, or any feasible basis without the
// objective): the basic columns and the rows whose auxiliary variable is
// nonbasic (fixed at b_i).  Their counts agree for a valid basis.
bool propose(const SmallLp& lp, bool with_objective, Scratch& s) {
  const int m = static_cast<int>(lp.rows), nv = static_cast<int>(lp.cols);
  if (m == 0 || nv == 0) return false;
  GlpkProblem g = make_glpk_problem();
  glp_prob* p = g.get();
  glp_set_obj_dir(p, GLP_MAX);
  glp_add_rows(p, m);
  glp_add_cols(p, nv);
  s.ia.assign(1, 0);
  s.ja.assign(1, 0);
  s.ar.assign(1, 0.0);
  for (int i = 0; i < m; ++i) {
    const double rhs = static_cast<double>(lp.b[static_cast<std::size_t>(i)]);
    glp_set_row_bnds(p, i + 1, GLP_FX, rhs, rhs);
    for (int j = 0; j < nv; ++j) {
      const i64 v = lp.a[static_cast<std::size_t>(i) * lp.cols + static_cast<std::size_t>(j)];
      if (v == 0) continue;
      s.ia.push_back(i + 1);
      s.ja.push_back(j + 1);
      s.ar.push_back(static_cast<double>(v));
    }
  }
  for (int j = 0; j < nv; ++j) {
    glp_set_col_bnds(p, j + 1, GLP_LO, 0.0, 0.0);
    if (with_objective) glp_set_obj_coef(p, j + 1, static_cast<double>(lp.c[static_cast<std::size_t>(j)]));
  }
  if (s.ar.size() > 1) glp_load_matrix(p, static_cast<int>(s.ar.size()) - 1, s.ia.data(), s.ja.data(), s.ar.data());
  glp_smcp parm = guidance_simplex_parameters(g);
  // The hint is used only if it names `rows` distinct columns.
  bool started = lp.start_basis.size() == lp.rows;
  if (started) s.start.assign(lp.cols, 0);
  for (std::size_t j : lp.start_basis) started = started && j < lp.cols && !std::exchange(s.start[j], 1);
  if (started) {
    for (int i = 0; i < m; ++i) glp_set_row_stat(p, i + 1, GLP_NS);
    for (int j = 0; j < nv; ++j) glp_set_col_stat(p, j + 1, s.start[static_cast<std::size_t>(j)] ? GLP_BS : GLP_NL);
  }
  int ret = simplex_if_in_range(p, parm);
  if (started && (ret != 0 || glp_get_status(p) != GLP_OPT) && ret != GLP_EDATA) {  // the hint failed: GLPK's own start
    glp_std_basis(p);
    ret = simplex_if_in_range(p, parm);
  }
  if (ret != 0 || glp_get_status(p) != GLP_OPT) return false;
  s.basic_cols.clear();
  s.tight_rows.clear();
  for (int j = 0; j < nv; ++j)
    if (glp_get_col_stat(p, j + 1) == GLP_BS) s.basic_cols.push_back(static_cast<std::size_t>(j));
  for (int i = 0; i < m; ++i)
    if (glp_get_row_stat(p, i + 1) != GLP_BS) s.tight_rows.push_back(static_cast<std::size_t>(i));
  return s.basic_cols.size() == s.tight_rows.size();
}

// How an exact check ended: `overflow` means "redo in GMP integers".
enum class Check { holds, fails, overflow };

// The k x k basis system, B(a, e) = A(tight[a], basic[e]) with right-hand
// side b(tight[a]), or (transpose) B^T with c(basic[a]), as the augmented
// k x (k + 1) matrix in `m` (int64 or GMP integers).
template <class T>
void basis_system(const SmallLp& lp, const Scratch& s, bool transpose, std::vector<T>& m) {
  const std::size_t k = s.basic_cols.size(), w = k + 1;
  m.resize(k * w);
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t e = 0; e < k; ++e)
      m[a * w + e] = static_cast<long>(transpose ? lp.a[s.tight_rows[e] * lp.cols + s.basic_cols[a]]
                                                 : lp.a[s.tight_rows[a] * lp.cols + s.basic_cols[e]]);
    m[a * w + k] = static_cast<long>(transpose ? lp.c[s.basic_cols[a]] : lp.b[s.tight_rows[a]]);
  }
}

// After Gauss-Jordan elimination of a nonsingular system, row e is
// d e_e | t_e: the solution is z_e = t_e / d (returned with d > 0).
bool nonsingular(const Scratch& s, std::size_t k) { return s.pivots.size() == k && (k == 0 || s.pivots[k - 1] == k - 1); }

Check solve_small(const SmallLp& lp, Scratch& s, bool transpose, std::vector<i64>& num, i64& den) {
  const std::size_t k = s.basic_cols.size(), w = k + 1;
  num.assign(k, 0);
  den = 1;
  if (k == 0) return Check::holds;
  basis_system(lp, s, transpose, s.m);
  if (!bareiss_small(s.m, k, w, true, s.pivots)) return Check::overflow;
  if (!nonsingular(s, k)) return Check::fails;
  den = s.m[(k - 1) * w + (k - 1)];
  const bool flip = den < 0;  // |den| <= 2^63 - 1: negation cannot overflow
  if (flip) den = -den;
  for (std::size_t e = 0; e < k; ++e) num[e] = flip ? -s.m[e * w + k] : s.m[e * w + k];
  return Check::holds;
}

bool solve_big(const SmallLp& lp, Scratch& s, bool transpose, std::vector<Integer>& num, Integer& den) {
  const std::size_t k = s.basic_cols.size(), w = k + 1;
  num.resize(k);
  den = 1;
  if (k == 0) return true;
  basis_system(lp, s, transpose, s.big);
  bareiss_big(s.big, k, w, true, s.pivots);
  if (!nonsingular(s, k)) return false;
  den = s.big[(k - 1) * w + (k - 1)];
  const bool flip = sgn(den) < 0;
  if (flip) mpz_neg(den.get_mpz_t(), den.get_mpz_t());
  for (std::size_t e = 0; e < k; ++e) {
    num[e] = s.big[e * w + k];
    if (flip) mpz_neg(num[e].get_mpz_t(), num[e].get_mpz_t());
  }
  return true;
}

// acc += x a (a an int64 entry of the program).
void addmul(Integer& acc, const Integer& x, i64 a) {
  if (a >= 0) mpz_addmul_ui(acc.get_mpz_t(), x.get_mpz_t(), static_cast<unsigned long>(a));
  else mpz_submul_ui(acc.get_mpz_t(), x.get_mpz_t(), static_cast<unsigned long>(-a));
}

// Primal: A x = b with x = xn / dx on the basic columns (0 elsewhere), x >= 0.
Check primal_small(const SmallLp& lp, const Scratch& s, const std::vector<i64>& xn, i64 dx) {
  for (i64 v : xn)
    if (v < 0) return Check::fails;
  for (std::size_t i = 0; i < lp.rows; ++i) {
    i128 acc = 0;
    for (std::size_t e = 0; e < xn.size(); ++e)
      if (!add_product(acc, lp.a[i * lp.cols + s.basic_cols[e]], xn[e])) return Check::overflow;
    if (acc != static_cast<i128>(lp.b[i]) * dx) return Check::fails;
  }
  return Check::holds;
}

bool primal_big(const SmallLp& lp, Scratch& s, const std::vector<Integer>& xn, const Integer& dx) {
  for (const auto& v : xn)
    if (sgn(v) < 0) return false;
  for (std::size_t i = 0; i < lp.rows; ++i) {
    s.acc = 0;
    for (std::size_t e = 0; e < xn.size(); ++e) addmul(s.acc, xn[e], lp.a[i * lp.cols + s.basic_cols[e]]);
    mpz_mul_si(s.t.get_mpz_t(), dx.get_mpz_t(), lp.b[i]);
    if (s.acc != s.t) return false;
  }
  return true;
}

// Dual: y = yn / dy on the tight rows (0 on rows whose auxiliary variable is
// basic), A^T y >= c in every column.
Check dual_small(const SmallLp& lp, const Scratch& s, const std::vector<i64>& yn, i64 dy) {
  for (std::size_t j = 0; j < lp.cols; ++j) {
    i128 acc = 0;
    for (std::size_t a = 0; a < yn.size(); ++a)
      if (!add_product(acc, lp.a[s.tight_rows[a] * lp.cols + j], yn[a])) return Check::overflow;
    if (acc < static_cast<i128>(lp.c[j]) * dy) return Check::fails;
  }
  return Check::holds;
}

bool dual_big(const SmallLp& lp, Scratch& s, const std::vector<Integer>& yn, const Integer& dy) {
  for (std::size_t j = 0; j < lp.cols; ++j) {
    s.acc = 0;
    for (std::size_t a = 0; a < yn.size(); ++a) addmul(s.acc, yn[a], lp.a[s.tight_rows[a] * lp.cols + j]);
    mpz_mul_si(s.t.get_mpz_t(), dy.get_mpz_t(), lp.c[j]);
    if (s.acc < s.t) return false;
  }
  return true;
}

// c.x = b.y, and the value c.x / c_scale.
std::optional<Rational> value_big(const SmallLp& lp, Scratch& s, const std::vector<Integer>& xn, const Integer& dx,
                                  const std::vector<Integer>& yn, const Integer& dy) {
  Integer cx = 0, by = 0;
  for (std::size_t e = 0; e < xn.size(); ++e) addmul(cx, xn[e], lp.c[s.basic_cols[e]]);
  for (std::size_t a = 0; a < yn.size(); ++a) addmul(by, yn[a], lp.b[s.tight_rows[a]]);
  if (cx * dy != by * dx) return std::nullopt;
  Rational value;
  value.get_num() = cx;
  mpz_mul_si(value.get_den_mpz_t(), dx.get_mpz_t(), lp.c_scale);
  value.canonicalize();
  return value;
}

}  // namespace

bool small_lp_from_rationals(const std::vector<RVec>& rows, const RVec& b, const RVec& c, std::size_t cols,
                             SmallLp& out) {
  if (rows.size() != b.size() || (!c.empty() && c.size() != cols)) return false;
  const std::size_t m = rows.size();
  out.rows = m;
  out.cols = cols;
  out.a.assign(m * cols, 0);
  out.b.assign(m, 0);
  out.c.assign(cols, 0);
  out.c_scale = 1;
  for (const auto& row : rows)
    if (row.size() != cols) return false;
  // Columns first: column j times s_j = L_j / G_j > 0 (L_j the lcm of its
  // denominators, G_j the gcd of the numerators that gives) is a primitive
  // integer column.  x_j = s_j x'_j maps {x >= 0} onto {x' >= 0}, and the
  // objective c'_j = c_j s_j keeps every value c.x = c'.x' (the dual y is
  // the same): the same program, with the short entries of each column
  // (a contact's own denominators) instead of a row's lcm over all contacts.
  std::vector<i64>& L = scratch().col_l;
  std::vector<i64>& G = scratch().col_g;
  L.assign(cols, 1);
  G.assign(cols, 0);
  for (std::size_t j = 0; j < cols; ++j) {
    for (std::size_t i = 0; i < m; ++i) {
      const Rational& q = rows[i][j];
      if (sgn(q) == 0) continue;
      i64 d;
      if (!to_small(q.get_den(), d)) return false;
      const i64 g = std::gcd(L[j], d);
      if (__builtin_mul_overflow(L[j] / g, d, &L[j]) || L[j] == INT64_MIN) return false;
    }
    std::uint64_t g = 0;
    for (std::size_t i = 0; i < m; ++i) {
      i64& e = out.a[i * cols + j];
      if (sgn(rows[i][j]) != 0 && !scaled(rows[i][j], L[j], e)) return false;
      g = std::gcd(g, static_cast<std::uint64_t>(e < 0 ? -e : e));
    }
    G[j] = g == 0 ? 1 : static_cast<i64>(g);
    if (G[j] > 1)
      for (std::size_t i = 0; i < m; ++i) out.a[i * cols + j] /= G[j];
  }
  // Then each row with its right-hand side: times den(b_i), divided by the
  // gcd of the result (positive factors: the same constraint).
  for (std::size_t i = 0; i < m; ++i) {
    i64 bn, bd;
    if (!to_small(b[i].get_num(), bn) || !to_small(b[i].get_den(), bd)) return false;
    if (bd != 1)
      for (std::size_t j = 0; j < cols; ++j) {
        i64& e = out.a[i * cols + j];
        if (__builtin_mul_overflow(e, bd, &e) || e == INT64_MIN) return false;
      }
    out.b[i] = bn;
    std::uint64_t g = static_cast<std::uint64_t>(bn < 0 ? -bn : bn);
    for (std::size_t j = 0; j < cols && g != 1; ++j) {
      const i64 v = out.a[i * cols + j];
      g = std::gcd(g, static_cast<std::uint64_t>(v < 0 ? -v : v));
    }
    if (g > 1) {
      for (std::size_t j = 0; j < cols; ++j) out.a[i * cols + j] /= static_cast<i64>(g);
      out.b[i] /= static_cast<i64>(g);
    }
  }
  if (!c.empty()) {
    // c'_j = c_j L_j / G_j = cn / cd (int64, common factors cancelled
    // crosswise), then all times the lcm of the cd (c_scale).
    std::vector<i64>& cn = scratch().c_num;
    std::vector<i64>& cd = scratch().c_den;
    cn.assign(cols, 0);
    cd.assign(cols, 1);
    for (std::size_t j = 0; j < cols; ++j) {
      if (sgn(c[j]) == 0) continue;
      i64 n, d;
      if (!to_small(c[j].get_num(), n) || !to_small(c[j].get_den(), d)) return false;
      const i64 g1 = std::gcd(L[j], d), g2 = std::gcd(n, G[j]);
      if (__builtin_mul_overflow(n / g2, L[j] / g1, &cn[j]) || cn[j] == INT64_MIN ||
          __builtin_mul_overflow(d / g1, G[j] / g2, &cd[j]) || cd[j] == INT64_MIN)
        return false;
      const i64 g = std::gcd(out.c_scale, cd[j]);
      if (__builtin_mul_overflow(out.c_scale / g, cd[j], &out.c_scale) || out.c_scale == INT64_MIN) return false;
    }
    for (std::size_t j = 0; j < cols; ++j)
      if (cn[j] != 0 && (__builtin_mul_overflow(cn[j], out.c_scale / cd[j], &out.c[j]) || out.c[j] == INT64_MIN))
        return false;
  }
  return true;
}

std::optional<Rational> small_lp_maximum(const SmallLp& lp) {
  Scratch& s = scratch();
  if (!propose(lp, true, s)) return std::nullopt;
  i64 dx, dy;
  Check c = solve_small(lp, s, false, s.xn, dx);
  if (c == Check::holds) c = primal_small(lp, s, s.xn, dx);
  if (c == Check::holds) c = solve_small(lp, s, true, s.yn, dy);
  if (c == Check::holds) c = dual_small(lp, s, s.yn, dy);
  if (c == Check::fails) return std::nullopt;
  if (c == Check::holds) {
    i128 cx = 0, by = 0, l, r;
    bool fits = true;
    for (std::size_t e = 0; e < s.xn.size(); ++e) fits = fits && add_product(cx, lp.c[s.basic_cols[e]], s.xn[e]);
    for (std::size_t a = 0; a < s.yn.size(); ++a) fits = fits && add_product(by, lp.b[s.tight_rows[a]], s.yn[a]);
    fits = fits && !__builtin_mul_overflow(cx, static_cast<i128>(dy), &l) &&
           !__builtin_mul_overflow(by, static_cast<i128>(dx), &r);
    if (fits) {
      if (l != r) return std::nullopt;
      Rational value;
      value.get_num() = to_integer(cx);
      value.get_den() = to_integer(static_cast<i128>(dx) * lp.c_scale);  // both > 0, each < 2^63
      value.canonicalize();
      return value;
    }
  }
  // A value left the machine range: the same basis, in GMP integers.
  if (!solve_big(lp, s, false, s.xb, s.dx) || !primal_big(lp, s, s.xb, s.dx) || !solve_big(lp, s, true, s.yb, s.dy) ||
      !dual_big(lp, s, s.yb, s.dy))
    return std::nullopt;
  return value_big(lp, s, s.xb, s.dx, s.yb, s.dy);
}

bool small_lp_feasible(const SmallLp& lp) {
  Scratch& s = scratch();
  if (!propose(lp, false, s)) return false;
  i64 dx;
  Check c = solve_small(lp, s, false, s.xn, dx);
  if (c == Check::holds) c = primal_small(lp, s, s.xn, dx);
  if (c != Check::overflow) return c == Check::holds;
  return solve_big(lp, s, false, s.xb, s.dx) && primal_big(lp, s, s.xb, s.dx);
}

}  // namespace wrenchcert::internal
