#include "hull/float_guidance.h"

#include "hull/glpk.h"
#include "hull/guided_lp.h"

#include <algorithm>
#include <cmath>

namespace wrenchcert::internal {

std::optional<RVec> float_guided_nonnegative_solution(const std::vector<RVec>& rows, const RVec& b,
                                                      std::size_t variables) {
  if (rows.empty() || variables == 0 || rows.size() != b.size()) return std::nullopt;
  GlpkProblem lp = make_glpk_problem();
  const int m = static_cast<int>(rows.size()), nv = static_cast<int>(variables);
  glp_add_rows(lp.get(), m);
  glp_add_cols(lp.get(), nv);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int i = 0; i < m; ++i) {
    const RVec& row = rows[static_cast<std::size_t>(i)];
    if (row.size() != variables) return std::nullopt;
    double rhs = to_double(b[static_cast<std::size_t>(i)]);
    if (!std::isfinite(rhs)) return std::nullopt;
    glp_set_row_bnds(lp.get(), i + 1, GLP_FX, rhs, rhs);
    for (int j = 0; j < nv; ++j) {
      const Rational& a = row[static_cast<std::size_t>(j)];
      if (a == 0) continue;
      double v = to_double(a);
      if (!std::isfinite(v)) return std::nullopt;
      ia.push_back(i + 1);
      ja.push_back(j + 1);
      ar.push_back(v);
    }
  }
  for (int j = 0; j < nv; ++j) glp_set_col_bnds(lp.get(), j + 1, GLP_LO, 0.0, 0.0);
  if (ar.size() > 1) glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm = guidance_simplex_parameters(lp);
  if (simplex_if_in_range(lp.get(), parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return std::nullopt;
  std::vector<std::size_t> basic;
  for (int j = 0; j < nv; ++j)
    if (glp_get_col_stat(lp.get(), j + 1) == GLP_BS) basic.push_back(static_cast<std::size_t>(j));
  // Exact: A_B x_B = b (any solution of the consistent system), then x >= 0.
  // Each basic column is scaled to integers by the lcm s_k of its own
  // denominators (A_B S y = b, x_B = S y, s_k > 0): the elimination would
  // otherwise scale each row by the lcm over every basic column, and columns
  // from unrelated long-digit contacts multiply their denominators up.
  RMat ab(rows.size(), basic.size());
  std::vector<Integer> column_scale(basic.size(), Integer(1));
  for (std::size_t k = 0; k < basic.size(); ++k) {
    for (std::size_t i = 0; i < rows.size(); ++i)
      mpz_lcm(column_scale[k].get_mpz_t(), column_scale[k].get_mpz_t(), rows[i][basic[k]].get_den().get_mpz_t());
    for (std::size_t i = 0; i < rows.size(); ++i) ab(i, k) = rows[i][basic[k]] * column_scale[k];
  }
  RVec x(variables);
  if (!basic.empty()) {
    auto yb = sparse_solve(ab, b);
    if (!yb) return std::nullopt;
    for (std::size_t k = 0; k < basic.size(); ++k) {
      if ((*yb)[k] < 0) return std::nullopt;
      x[basic[k]] = (*yb)[k] * column_scale[k];
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (dot(rows[i], x) != b[i]) return std::nullopt;
  return x;
}

std::optional<RVec> float_guided_separator(const std::vector<RVec>& vectors) {
  if (vectors.empty()) return std::nullopt;
  const std::size_t n = vectors.front().size();
  if (n == 0) return std::nullopt;
  GlpkProblem lp = make_glpk_problem();
  const int cols = static_cast<int>(n) + 1, m = static_cast<int>(vectors.size());
  glp_set_obj_dir(lp.get(), GLP_MAX);
  glp_add_cols(lp.get(), cols);
  for (int j = 1; j < cols; ++j) glp_set_col_bnds(lp.get(), j, GLP_DB, -1.0, 1.0);
  glp_set_col_bnds(lp.get(), cols, GLP_UP, 0.0, 1.0);  // t <= 1 keeps the LP bounded
  glp_set_obj_coef(lp.get(), cols, 1.0);
  glp_add_rows(lp.get(), m);
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (int i = 0; i < m; ++i) {
    const RVec& v = vectors[static_cast<std::size_t>(i)];
    if (v.size() != n) return std::nullopt;
    // Each row scaled to unit infinity norm: the margin t is then comparable across rows.
    double scale = 0;
    std::vector<double> d(n);
    for (std::size_t j = 0; j < n; ++j) {
      d[j] = to_double(v[j]);
      if (!std::isfinite(d[j])) return std::nullopt;
      scale = std::max(scale, std::fabs(d[j]));
    }
    if (scale == 0) return std::nullopt;  // a zero vector: no separator exists
    glp_set_row_bnds(lp.get(), i + 1, GLP_LO, 0.0, 0.0);
    for (std::size_t j = 0; j < n; ++j)
      if (d[j] != 0) {
        ia.push_back(i + 1);
        ja.push_back(static_cast<int>(j) + 1);
        ar.push_back(d[j] / scale);
      }
    ia.push_back(i + 1);
    ja.push_back(cols);
    ar.push_back(-1.0);
  }
  glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm = guidance_simplex_parameters(lp);
  if (simplex_if_in_range(lp.get(), parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return std::nullopt;
  if (!(glp_get_obj_val(lp.get()) > 0)) return std::nullopt;
  // Round 2^20 y to integers: short numbers for the exact test and later use.
  RVec y(n);
  for (std::size_t j = 0; j < n; ++j) {
    double yj = std::ldexp(glp_get_col_prim(lp.get(), static_cast<int>(j) + 1), 20);
    y[j] = Rational(static_cast<long>(std::llround(yj)));
  }
  for (const auto& v : vectors)
    if (dot(y, v) <= 0) return std::nullopt;
  return primitive_integer(y);
}

namespace {

// The exact proof of a GLPK basis (float_guided_minimum): x from the basic
// columns, y from the basis' dual equations, then primal and dual
// feasibility and equal values, all exactly.
std::optional<VerifiedOptimum> verify_basis(const GlpkProblem& lp, const std::vector<RVec>& rows, const RVec& b,
                                            const RVec& c, const std::vector<bool>& nonneg) {
  const std::size_t nv = c.size(), m = rows.size();
  // Exact: x_B from A_B x_B = b; y from the dual equations of the basic
  // columns and of the free columns GLPK left nonbasic (at 0).
  std::vector<std::size_t> basic, tight;
  for (std::size_t j = 0; j < nv; ++j) {
    const int st = glp_get_col_stat(lp.get(), static_cast<int>(j) + 1);
    if (st == GLP_BS) basic.push_back(j);
    if (st == GLP_BS || !nonneg[j]) tight.push_back(j);
  }
  VerifiedOptimum out;
  out.x.assign(nv, Rational(0));
  if (!basic.empty()) {
    RMat ab(m, basic.size());
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t k = 0; k < basic.size(); ++k) ab(i, k) = rows[i][basic[k]];
    auto xb = sparse_solve(ab, b);
    if (!xb) return std::nullopt;
    for (std::size_t k = 0; k < basic.size(); ++k) out.x[basic[k]] = (*xb)[k];
  }
  // A row whose auxiliary variable GLPK keeps basic (degenerate bases of
  // equality rows do that) has a zero multiplier: y_i = 0 completes the
  // dual system, which would otherwise be underdetermined.
  std::vector<std::size_t> basic_rows;
  for (std::size_t i = 0; i < m; ++i)
    if (glp_get_row_stat(lp.get(), static_cast<int>(i) + 1) == GLP_BS) basic_rows.push_back(i);
  RMat at(tight.size() + basic_rows.size(), m);
  RVec ct(tight.size() + basic_rows.size());
  for (std::size_t k = 0; k < tight.size(); ++k) {
    for (std::size_t i = 0; i < m; ++i) at(k, i) = rows[i][tight[k]];
    ct[k] = c[tight[k]];
  }
  for (std::size_t k = 0; k < basic_rows.size(); ++k) at(tight.size() + k, basic_rows[k]) = 1;
  if (tight.empty() && basic_rows.empty()) {
    out.y.assign(m, Rational(0));
  } else {
    auto y = sparse_solve(at, ct);
    if (!y) return std::nullopt;
    out.y = std::move(*y);
  }
  // The proof: primal feasible, dual feasible, equal objective values.
  // (The rows are sparse: only products of two nonzeros are summed.)
  Rational acc, prod;
  for (std::size_t i = 0; i < m; ++i) {
    acc = 0;
    for (std::size_t j = 0; j < nv; ++j)
      if (sgn(rows[i][j]) != 0 && sgn(out.x[j]) != 0) {
        mpq_mul(prod.get_mpq_t(), rows[i][j].get_mpq_t(), out.x[j].get_mpq_t());
        acc += prod;
      }
    if (acc != b[i]) return std::nullopt;
  }
  for (std::size_t j = 0; j < nv; ++j) {
    if (nonneg[j] && out.x[j] < 0) return std::nullopt;
    acc = 0;
    for (std::size_t i = 0; i < m; ++i)
      if (sgn(rows[i][j]) != 0 && sgn(out.y[i]) != 0) {
        mpq_mul(prod.get_mpq_t(), rows[i][j].get_mpq_t(), out.y[i].get_mpq_t());
        acc += prod;
      }
    if (nonneg[j] ? acc > c[j] : acc != c[j]) return std::nullopt;
  }
  out.value = dot(c, out.x);
  if (out.value != dot(b, out.y)) return std::nullopt;
  return out;
}

}  // namespace

std::optional<VerifiedOptimum> float_guided_minimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                                    const std::vector<bool>& nonneg, const GuidedLpOptions& options) {
  const std::size_t nv = c.size(), m = rows.size();
  if (nv == 0 || m == 0 || b.size() != m || nonneg.size() != nv) return std::nullopt;
  GlpkProblem lp = make_glpk_problem();
  glp_set_obj_dir(lp.get(), GLP_MIN);
  glp_add_rows(lp.get(), static_cast<int>(m));
  glp_add_cols(lp.get(), static_cast<int>(nv));
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (std::size_t i = 0; i < m; ++i) {
    if (rows[i].size() != nv) return std::nullopt;
    const double rhs = to_double(b[i]);
    if (!std::isfinite(rhs)) return std::nullopt;
    glp_set_row_bnds(lp.get(), static_cast<int>(i) + 1, GLP_FX, rhs, rhs);
    for (std::size_t j = 0; j < nv; ++j) {
      if (rows[i][j] == 0) continue;
      const double v = to_double(rows[i][j]);
      if (!std::isfinite(v)) return std::nullopt;
      ia.push_back(static_cast<int>(i) + 1);
      ja.push_back(static_cast<int>(j) + 1);
      ar.push_back(v);
    }
  }
  for (std::size_t j = 0; j < nv; ++j) {
    const double cj = to_double(c[j]);
    if (!std::isfinite(cj)) return std::nullopt;
    glp_set_obj_coef(lp.get(), static_cast<int>(j) + 1, cj);
    glp_set_col_bnds(lp.get(), static_cast<int>(j) + 1, nonneg[j] ? GLP_LO : GLP_FR, 0.0, 0.0);
  }
  if (ar.size() > 1) glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  if (options.scale && ar.size() > 1) scale_if_safe(lp);
  glp_smcp parm = guidance_simplex_parameters(lp);
  const int simplex = simplex_if_in_range(lp.get(), parm);
  if (simplex == GLP_EDATA) return std::nullopt;  // glp_exact must not be given it either
  if (simplex == 0 && glp_get_status(lp.get()) == GLP_OPT)
    if (auto out = verify_basis(lp, rows, b, c, nonneg)) return out;
  if (!options.refine) return std::nullopt;
  // First the float simplex again, warm-started, with GLPK's reduced-cost
  // tolerance (1e-7 by default) tightened: a basis optimal only within the
  // default tolerance usually needs a pivot or two more.
  if (simplex == 0) {
    glp_smcp tight = parm;
    tight.tol_dj = 1e-11;
    if (simplex_if_in_range(lp.get(), tight) == 0 && glp_get_status(lp.get()) == GLP_OPT)
      if (auto out = verify_basis(lp, rows, b, c, nonneg)) return out;
  }
  // Then GLPK's exact simplex (GMP rationals, warm-started from the float
  // basis), which reads the problem's doubles as the dyadic rationals they
  // are: it solves this very program only when every number converted
  // without rounding.
  auto exact_double = [](const Rational& v) {
    const double d = to_double(v);
    return std::isfinite(d) && Rational(d) == v;
  };
  for (std::size_t i = 0; i < m; ++i) {
    if (!exact_double(b[i])) return std::nullopt;
    for (const auto& x : rows[i])
      if (!exact_double(x)) return std::nullopt;
  }
  for (const auto& x : c)
    if (!exact_double(x)) return std::nullopt;
  if (simplex != 0) glp_std_basis(lp.get());  // the float run may have left no valid basis
  if (glp_exact(lp.get(), &parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return std::nullopt;
  return verify_basis(lp, rows, b, c, nonneg);
}

}  // namespace wrenchcert::internal

namespace wrenchcert::internal {

// max c.x = -min (-c).x, and the minimum's dual y (A^T y <= -c) negated is
// the maximum's (A^T y >= c): one GLPK basis, one exact verification.
std::optional<VerifiedOptimum> float_guided_optimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                                    const std::vector<bool>& free) {
  if (free.size() != c.size()) return std::nullopt;
  RVec minus_c(c.size());
  std::vector<bool> nonneg(free.size());
  for (std::size_t j = 0; j < c.size(); ++j) {
    minus_c[j] = -c[j];
    nonneg[j] = !free[j];
  }
  auto out = float_guided_minimum(rows, b, minus_c, nonneg);
  if (!out) return std::nullopt;
  for (auto& y : out->y) y = -y;
  out->value = -out->value;
  return out;
}

std::optional<UniqueL1Minimum> float_guided_unique_l1_minimum(const std::vector<RVec>& le, const RVec& b_le,
                                                             const std::vector<RVec>& eq, const RVec& b_eq,
                                                             std::size_t n) {
  if (n == 0 || le.size() != b_le.size() || eq.size() != b_eq.size()) return std::nullopt;
  const std::size_t m = le.size() + eq.size();
  auto row_of = [&](std::size_t r) -> const RVec& { return r < le.size() ? le[r] : eq[r - le.size()]; };
  auto rhs_of = [&](std::size_t r) -> const Rational& { return r < le.size() ? b_le[r] : b_eq[r - le.size()]; };
  GlpkProblem lp = make_glpk_problem();
  glp_set_obj_dir(lp.get(), GLP_MIN);
  if (m > 0) glp_add_rows(lp.get(), static_cast<int>(m));
  glp_add_cols(lp.get(), static_cast<int>(2 * n));  // u+ (1..n), u- (n+1..2n)
  for (std::size_t j = 0; j < 2 * n; ++j) {
    glp_set_col_bnds(lp.get(), static_cast<int>(j) + 1, GLP_LO, 0.0, 0.0);
    glp_set_obj_coef(lp.get(), static_cast<int>(j) + 1, 1.0);
  }
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (std::size_t r = 0; r < m; ++r) {
    const RVec& row = row_of(r);
    if (row.size() != n) return std::nullopt;
    const double rhs = to_double(rhs_of(r));
    if (!std::isfinite(rhs)) return std::nullopt;
    glp_set_row_bnds(lp.get(), static_cast<int>(r) + 1, r < le.size() ? GLP_UP : GLP_FX, rhs, rhs);
    for (std::size_t j = 0; j < n; ++j) {
      if (row[j] == 0) continue;
      const double v = to_double(row[j]);
      if (!std::isfinite(v)) return std::nullopt;
      for (int side : {0, 1}) {
        ia.push_back(static_cast<int>(r) + 1);
        ja.push_back(static_cast<int>(j + side * n) + 1);
        ar.push_back(side ? -v : v);
      }
    }
  }
  if (ar.size() > 1) glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  // Rows a^T K u <= l b mix entries of very different sizes: without
  // scaling GLPK reports some feasible programs infeasible.
  scale_if_safe(lp);
  glp_smcp parm = guidance_simplex_parameters(lp);
  if (simplex_if_in_range(lp.get(), parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return std::nullopt;

  // The proposal: tight rows (inequalities nonbasic at their bound, and the
  // equations), the support and its signs (a basic u+ or u-).
  std::vector<std::size_t> rows_T;
  for (std::size_t r = 0; r < m; ++r)
    if (r >= le.size() || glp_get_row_stat(lp.get(), static_cast<int>(r) + 1) == GLP_NU) rows_T.push_back(r);
  std::vector<std::size_t> support;
  std::vector<int> sign(n, 0);
  for (std::size_t j = 0; j < n; ++j) {
    const bool plus = glp_get_col_stat(lp.get(), static_cast<int>(j) + 1) == GLP_BS;
    const bool minus = glp_get_col_stat(lp.get(), static_cast<int>(j + n) + 1) == GLP_BS;
    if (plus && minus) return std::nullopt;
    if (plus || minus) {
      sign[j] = plus ? 1 : -1;
      support.push_back(j);
    }
  }
  const std::size_t k = support.size();
  if (k != rows_T.size() || k == 0) return std::nullopt;  // degenerate: no uniqueness proof this way

  // Exact primal: C_S u_S = beta, nonsingular.
  RMat CS(k, k);
  RVec beta(k);
  for (std::size_t a = 0; a < k; ++a) {
    for (std::size_t b = 0; b < k; ++b) CS(a, b) = row_of(rows_T[a])[support[b]];
    beta[a] = rhs_of(rows_T[a]);
  }
  if (rank(CS) != k) return std::nullopt;
  auto uS = solve(CS, beta);
  if (!uS) return std::nullopt;
  RVec u(n);
  Rational value = 0;
  for (std::size_t b = 0; b < k; ++b) {
    const Rational& x = (*uS)[b];
    if (sgn(x) != sign[support[b]]) return std::nullopt;
    u[support[b]] = x;
    value += sign[support[b]] > 0 ? x : Rational(-x);
  }
  for (std::size_t r = 0; r < m; ++r) {
    const Rational lhs = dot(row_of(r), u);
    if (r < le.size() ? lhs > rhs_of(r) : lhs != rhs_of(r)) return std::nullopt;
  }
  // Exact dual: C_S^T w = -sign(u_S); w > 0 on the inequalities of T, and
  // |(C^T w)_i| < 1 off the support (strict: uniqueness).
  RMat CSt = CS.transposed();
  RVec minus_sign(k);
  for (std::size_t b = 0; b < k; ++b) minus_sign[b] = -sign[support[b]];
  auto w = solve(CSt, minus_sign);
  if (!w) return std::nullopt;
  for (std::size_t a = 0; a < k; ++a)
    if (rows_T[a] < le.size() && sgn((*w)[a]) <= 0) return std::nullopt;
  RVec s(n);  // s = -C^T w: sign(u) on the support, |s_j| < 1 off it
  for (std::size_t j = 0; j < n; ++j) {
    if (sign[j] != 0) {
      s[j] = sign[j];
      continue;
    }
    Rational g = 0;
    for (std::size_t a = 0; a < k; ++a) g += (*w)[a] * row_of(rows_T[a])[j];
    if (abs(g) >= 1) return std::nullopt;
    s[j] = -g;
  }
  return UniqueL1Minimum{std::move(u), std::move(value), std::move(s)};
}

}  // namespace wrenchcert::internal
