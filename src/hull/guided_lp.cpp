// See guided_lp.h.  The GLPK set-up and the verification are copies of
// src/hull/float_guidance.cpp (kept in step by tests/guided_lp_test.cpp,
// which compares the two on random programs and on the throughput grasps).
#include "hull/guided_lp.h"

#include "hull/glpk.h"

#include <cmath>

namespace wrenchcert::internal {

std::optional<RVec> sparse_solve(const RMat& a, const RVec& b) {
  const std::size_t R = a.rows, C = a.cols;
  if (b.size() != R) return solve(a, b);
  // Nonzeros by row and by column (indices), and the live right-hand sides.
  std::vector<std::vector<std::size_t>> row_nz(R), col_nz(C);
  for (std::size_t i = 0; i < R; ++i)
    for (std::size_t j = 0; j < C; ++j)
      if (sgn(a(i, j)) != 0) {
        row_nz[i].push_back(j);
        col_nz[j].push_back(i);
      }
  std::vector<char> row_live(R, 1), col_live(C, 1), known(C, 0);
  RVec x(C), rhs = b;
  std::vector<std::pair<std::size_t, std::size_t>> deferred;  // singleton columns: (row, column), solved last
  auto live_in_row = [&](std::size_t i, std::size_t& only) {
    std::size_t count = 0;
    for (std::size_t j : row_nz[i])
      if (col_live[j]) ++count, only = j;
    return count;
  };
  auto live_in_col = [&](std::size_t j, std::size_t& only) {
    std::size_t count = 0;
    for (std::size_t i : col_nz[j])
      if (row_live[i]) ++count, only = i;
    return count;
  };
  Rational t;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < R; ++i) {  // singleton rows: x_j = rhs_i / a_ij
      if (!row_live[i]) continue;
      std::size_t j = 0;
      if (live_in_row(i, j) != 1) continue;
      x[j] = rhs[i] / a(i, j);
      known[j] = 1;
      col_live[j] = 0;
      row_live[i] = 0;
      for (std::size_t r : col_nz[j])
        if (row_live[r]) {
          mpq_mul(t.get_mpq_t(), a(r, j).get_mpq_t(), x[j].get_mpq_t());
          rhs[r] -= t;
        }
      changed = true;
    }
    for (std::size_t j = 0; j < C; ++j) {  // singleton columns: row i is x_j's alone
      if (!col_live[j]) continue;
      std::size_t i = 0;
      if (live_in_col(j, i) != 1) continue;
      deferred.emplace_back(i, j);
      col_live[j] = 0;
      row_live[i] = 0;
      changed = true;
    }
  }
  // The core: the live rows and columns, solved densely.
  std::vector<std::size_t> cr, cc;
  for (std::size_t i = 0; i < R; ++i)
    if (row_live[i]) cr.push_back(i);
  for (std::size_t j = 0; j < C; ++j)
    if (col_live[j]) cc.push_back(j);
  if (!cc.empty() || !cr.empty()) {
    RMat aug(cr.size(), cc.size() + 1);
    for (std::size_t r = 0; r < cr.size(); ++r) {
      for (std::size_t k = 0; k < cc.size(); ++k) aug(r, k) = a(cr[r], cc[k]);
      aug(r, cc.size()) = rhs[cr[r]];
    }
    const std::vector<std::size_t> pivots = rref(aug);
    // Not of full column rank, or inconsistent: solve() decides.
    if (pivots.size() != cc.size() || (!pivots.empty() && pivots.back() == cc.size())) return solve(a, b);
    for (std::size_t r = 0; r < pivots.size(); ++r) x[cc[r]] = aug(r, cc.size());
  }
  // Singleton columns, last eliminated first: every other variable of their
  // row is known by then.
  for (auto it = deferred.rbegin(); it != deferred.rend(); ++it) {
    const auto [i, j] = *it;
    Rational s = b[i];
    for (std::size_t k : row_nz[i])
      if (k != j) {
        mpq_mul(t.get_mpq_t(), a(i, k).get_mpq_t(), x[k].get_mpq_t());
        s -= t;
      }
    x[j] = s / a(i, j);
  }
  return x;
}

std::optional<RVec> guided_nonnegative_solution(const std::vector<RVec>& rows, const RVec& b, std::size_t variables) {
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
  if (glp_simplex(lp.get(), &parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return std::nullopt;
  std::vector<std::size_t> basic;
  for (int j = 0; j < nv; ++j)
    if (glp_get_col_stat(lp.get(), j + 1) == GLP_BS) basic.push_back(static_cast<std::size_t>(j));
  RMat ab(rows.size(), basic.size());
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (std::size_t k = 0; k < basic.size(); ++k) ab(i, k) = rows[i][basic[k]];
  RVec x(variables);
  if (!basic.empty()) {
    auto xb = sparse_solve(ab, b);
    if (!xb) return std::nullopt;
    for (std::size_t k = 0; k < basic.size(); ++k) {
      if ((*xb)[k] < 0) return std::nullopt;
      x[basic[k]] = (*xb)[k];
    }
  }
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (dot(rows[i], x) != b[i]) return std::nullopt;
  return x;
}

std::optional<VerifiedOptimum> guided_minimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                              const std::vector<bool>& nonneg) {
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
  glp_smcp parm = guidance_simplex_parameters(lp);
  if (glp_simplex(lp.get(), &parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return std::nullopt;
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

std::optional<VerifiedOptimum> guided_optimum(const std::vector<RVec>& rows, const RVec& b, const RVec& c,
                                              const std::vector<bool>& free) {
  if (free.size() != c.size()) return std::nullopt;
  RVec minus_c(c.size());
  std::vector<bool> nonneg(free.size());
  for (std::size_t j = 0; j < c.size(); ++j) {
    minus_c[j] = -c[j];
    nonneg[j] = !free[j];
  }
  auto out = guided_minimum(rows, b, minus_c, nonneg);
  if (!out) return std::nullopt;
  for (auto& y : out->y) y = -y;
  out->value = -out->value;
  return out;
}

}  // namespace wrenchcert::internal
