#include "hull/lineality.h"

#include "hull/float_basis.h"

#include "hull/float_guidance.h"
#include "hull/exact_lp.h"
#include "hull/filtered_hull.h"
#include "hull/glpk.h"

#include "wrenchcert/error.h"

#include <algorithm>
#include <cmath>

namespace wrenchcert::internal {
namespace {

// GLPK's proposal: the exact lineality LP of build_polyhedron solved in
// double, maximise sum t_i s.t. sum lambda_i u_i = 0, 0 <= t_i <= lambda_i,
// t_i <= 1, with u_i the rays scaled to unit infinity norm (positive scaling
// changes no support).  t_i = 1 exactly on S at an optimum; t_i > 1/2 reads S.
std::optional<std::vector<bool>> propose_support(const std::vector<RVec>& rays) {
  const std::size_t R = rays.size(), n = rays.front().size();
  GlpkProblem lp = make_glpk_problem();
  glp_set_obj_dir(lp.get(), GLP_MAX);
  const int cols = static_cast<int>(2 * R);
  glp_add_cols(lp.get(), cols);
  for (std::size_t i = 0; i < R; ++i) {
    glp_set_col_bnds(lp.get(), static_cast<int>(i) + 1, GLP_LO, 0.0, 0.0);           // lambda_i >= 0
    glp_set_col_bnds(lp.get(), static_cast<int>(R + i) + 1, GLP_DB, 0.0, 1.0);       // 0 <= t_i <= 1
    glp_set_obj_coef(lp.get(), static_cast<int>(R + i) + 1, 1.0);
  }
  glp_add_rows(lp.get(), static_cast<int>(n + R));
  std::vector<int> ia{0}, ja{0};
  std::vector<double> ar{0.0};
  for (std::size_t i = 0; i < R; ++i) {
    double scale = 0;
    std::vector<double> d(n);
    for (std::size_t k = 0; k < n; ++k) {
      d[k] = to_double(rays[i][k]);
      if (!std::isfinite(d[k])) return std::nullopt;
      scale = std::max(scale, std::fabs(d[k]));
    }
    if (scale == 0 || !std::isfinite(1 / scale)) return std::nullopt;
    for (std::size_t k = 0; k < n; ++k)
      if (d[k] != 0) {
        ia.push_back(static_cast<int>(k) + 1);
        ja.push_back(static_cast<int>(i) + 1);
        ar.push_back(d[k] / scale);
      }
    // t_i - lambda_i <= 0
    ia.push_back(static_cast<int>(n + i) + 1);
    ja.push_back(static_cast<int>(R + i) + 1);
    ar.push_back(1.0);
    ia.push_back(static_cast<int>(n + i) + 1);
    ja.push_back(static_cast<int>(i) + 1);
    ar.push_back(-1.0);
  }
  for (std::size_t k = 0; k < n; ++k) glp_set_row_bnds(lp.get(), static_cast<int>(k) + 1, GLP_FX, 0.0, 0.0);
  for (std::size_t i = 0; i < R; ++i) glp_set_row_bnds(lp.get(), static_cast<int>(n + i) + 1, GLP_UP, 0.0, 0.0);
  glp_load_matrix(lp.get(), static_cast<int>(ar.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_smcp parm = guidance_simplex_parameters(lp);
  if (simplex_if_in_range(lp.get(), parm) != 0 || glp_get_status(lp.get()) != GLP_OPT) return std::nullopt;
  std::vector<bool> S(R);
  for (std::size_t i = 0; i < R; ++i) S[i] = glp_get_col_prim(lp.get(), static_cast<int>(R + i) + 1) > 0.5;
  return S;
}

// lambda >= 1 on S with sum lambda_i r_i = 0: lambda = 1 + mu, mu >= 0 solving
// sum_{S} mu_i r_i = -sum_{S} r_i (GLPK chooses the basis, solved exactly).
std::optional<RVec> positive_dependency(const std::vector<RVec>& rays, const std::vector<bool>& S) {
  const std::size_t n = rays.front().size();
  std::vector<std::size_t> idx;
  RVec minus_sum(n);
  for (std::size_t i = 0; i < rays.size(); ++i)
    if (S[i]) {
      idx.push_back(i);
      minus_sum = minus_sum - rays[i];
    }
  RVec lambda(rays.size());
  if (idx.empty()) return lambda;
  std::vector<RVec> rows(n, RVec(idx.size()));
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t j = 0; j < idx.size(); ++j) rows[k][j] = rays[idx[j]][k];
  std::optional<RVec> mu;
  if (is_zero(minus_sum)) mu = RVec(idx.size());
  else mu = float_guided_nonnegative_solution(rows, minus_sum, idx.size());
  if (!mu) return std::nullopt;
  for (std::size_t j = 0; j < idx.size(); ++j) lambda[idx[j]] = 1 + (*mu)[j];
  return lambda;
}

// y = B z with B a basis of span{r_i : i in S}^perp and z separating the
// projections B^T r_j of the other rays (GLPK proposes z, rounded, verified).
std::optional<RVec> separator_outside(const std::vector<RVec>& rays, const std::vector<bool>& S) {
  const std::size_t n = rays.front().size();
  std::vector<RVec> in_s;
  for (std::size_t i = 0; i < rays.size(); ++i)
    if (S[i]) in_s.push_back(rays[i]);
  std::vector<RVec> basis;  // columns of B
  if (in_s.empty()) {
    for (std::size_t k = 0; k < n; ++k) {
      RVec e(n);
      e[k] = 1;
      basis.push_back(std::move(e));
    }
  } else {
    basis = null_space(RMat::from_columns(in_s, n).transposed());
  }
  if (basis.empty()) return std::nullopt;  // S spans R^n but misses a ray: the proposal is wrong
  std::vector<RVec> projected;
  for (std::size_t i = 0; i < rays.size(); ++i)
    if (!S[i]) {
      RVec p(basis.size());
      for (std::size_t b = 0; b < basis.size(); ++b) p[b] = dot(basis[b], rays[i]);
      projected.push_back(primitive_integer(p));
    }
  auto z = float_guided_separator(projected);
  if (!z) return std::nullopt;
  RVec y(n);
  for (std::size_t b = 0; b < basis.size(); ++b) y = y + (*z)[b] * basis[b];
  return primitive_integer(y);
}

}  // namespace

std::vector<bool> exact_lineality_support(const std::vector<RVec>& rays) {
  const std::size_t R = rays.size(), n = rays.empty() ? 0 : rays.front().size();
  if (R == 0) return {};
  Program lp;
  lp.variables = 2 * R;
  for (std::size_t comp = 0; comp < n; ++comp) {
    RVec row(2 * R);
    for (std::size_t i = 0; i < R; ++i) row[i] = rays[i][comp];
    lp.add_row(std::move(row), Relation::equal, 0);
  }
  for (std::size_t i = 0; i < R; ++i) {
    RVec row(2 * R);
    row[R + i] = 1;
    row[i] = -1;
    lp.add_row(std::move(row), Relation::less_equal, 0);
  }
  lp.objective = RVec(2 * R);
  lp.lower.assign(2 * R, Rational(0));
  lp.upper.assign(2 * R, std::nullopt);
  for (std::size_t i = 0; i < R; ++i) {
    lp.objective[R + i] = -1;
    lp.upper[R + i] = Rational(1);
  }
  ProgramSolution sol = solve_program(lp);
  if (sol.status != ProgramStatus::optimal) internal_error("exact_lineality_support", "the lineality LP is not optimal");
  {  // The witness, re-checked: sum lambda_i r_i = 0 with lambda_i >= 1 on every
     // indicated ray proves that each of them has its negative in the cone.
    RVec sum(n);
    for (std::size_t i = 0; i < R; ++i) {
      if (sol.x[i] < 0 || (sol.x[R + i] == 1 && sol.x[i] < 1))
        internal_error("exact_lineality_support", "the lineality LP witness is out of bounds");
      if (sol.x[i] != 0) sum = sum + sol.x[i] * rays[i];
    }
    if (!is_zero(sum)) internal_error("exact_lineality_support", "the lineality LP witness does not sum to zero");
  }
  std::vector<bool> S(R);
  for (std::size_t i = 0; i < R; ++i)
    if (sol.x[R + i] == 1) S[i] = true;
    else if (sol.x[R + i] != 0) internal_error("exact_lineality_support", "the lineality LP gave a fractional indicator");
  return S;
}

bool lineality_proof_holds(const std::vector<RVec>& rays, const LinealityProof& proof) {
  if (rays.empty() || proof.in_lineality.size() != rays.size() || proof.lambda.size() != rays.size()) return false;
  const std::size_t n = rays.front().size();
  RVec sum(n);
  bool all = true;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (rays[i].size() != n) return false;
    if (proof.in_lineality[i]) {
      if (proof.lambda[i] < 1) return false;
      sum = sum + proof.lambda[i] * rays[i];
    } else {
      all = false;
      if (proof.lambda[i] != 0) return false;
    }
  }
  if (!is_zero(sum)) return false;
  if (all) return true;
  if (proof.y.size() != n) return false;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    Rational d = dot(proof.y, rays[i]);
    if (proof.in_lineality[i] ? d != 0 : d <= 0) return false;
  }
  return true;
}

std::optional<LinealityProof> float_guided_full_lineality(const std::vector<RVec>& rays) {
  if (rays.empty()) return std::nullopt;
  LinealityProof proof;
  proof.in_lineality.assign(rays.size(), true);
  auto lambda = positive_dependency(rays, proof.in_lineality);
  if (!lambda) return std::nullopt;
  proof.lambda = std::move(*lambda);
  if (!lineality_proof_holds(rays, proof)) return std::nullopt;
  return proof;
}

bool spanning_dependency_holds(const std::vector<RVec>& rays, const SpanningDependency& proof) {
  if (rays.empty() || proof.support.size() != proof.lambda.size()) return false;
  const std::size_t n = rays.front().size();
  if (n == 0 || proof.support.size() < n + 1) return false;
  RVec sum(n);
  std::vector<RVec> used;
  for (std::size_t k = 0; k < proof.support.size(); ++k) {
    const std::size_t i = proof.support[k];
    if (i >= rays.size() || (k > 0 && i <= proof.support[k - 1]) || rays[i].size() != n) return false;
    if (proof.lambda[k] <= 0) return false;
    sum = sum + proof.lambda[k] * rays[i];
    used.push_back(rays[i]);
  }
  // Full rank modulo a prime proves full rank (a nonzero minor mod p is a
  // nonzero minor) without the rational elimination long digits make slow.
  return is_zero(sum) && (ModVectors(used).rank() == static_cast<int>(n) || rank(RMat::from_columns(used, n)) == n);
}

std::optional<SpanningDependency> float_guided_spanning_dependency(const std::vector<RVec>& rays) {
  if (rays.empty()) return std::nullopt;
  const std::size_t R = rays.size(), n = rays.front().size();
  if (n == 0 || R <= n) return std::nullopt;
  // B: n rays independent in double (Gram-Schmidt on unit-scaled copies, the
  // largest residual first); their exact rank is checked with the proof.
  std::vector<std::vector<double>> residual(R, std::vector<double>(n));  // unit-scaled copies, then their residuals
  for (std::size_t i = 0; i < R; ++i) {
    double scale = 0;
    for (std::size_t k = 0; k < n; ++k) {
      residual[i][k] = to_double(rays[i][k]);
      if (!std::isfinite(residual[i][k])) return std::nullopt;
      scale = std::max(scale, std::fabs(residual[i][k]));
    }
    if (scale == 0 || !std::isfinite(1 / scale)) return std::nullopt;
    for (double& x : residual[i]) x /= scale;
  }
  std::vector<std::size_t> basis;
  for (std::size_t step = 0; step < n; ++step) {
    auto best = gram_schmidt_pivot(residual, 1e-9, nullptr);
    if (!best) return std::nullopt;  // not full rank in double: not this way
    basis.push_back(*best);
  }
  RVec minus_sum(n);
  for (std::size_t i : basis) minus_sum = minus_sum - rays[i];
  std::vector<RVec> rows(n, RVec(R));
  for (std::size_t k = 0; k < n; ++k)
    for (std::size_t i = 0; i < R; ++i) rows[k][i] = rays[i][k];
  auto mu = float_guided_nonnegative_solution(rows, minus_sum, R);
  if (!mu) return std::nullopt;
  SpanningDependency proof;
  std::vector<bool> in_basis(R, false);
  for (std::size_t i : basis) in_basis[i] = true;
  for (std::size_t i = 0; i < R; ++i) {
    Rational l = (*mu)[i];
    if (in_basis[i]) l += 1;
    if (l > 0) {
      proof.support.push_back(i);
      proof.lambda.push_back(std::move(l));
    }
  }
  if (!spanning_dependency_holds(rays, proof)) return std::nullopt;
  return proof;
}

std::optional<LinealityProof> float_guided_lineality(const std::vector<RVec>& rays) {
  if (rays.empty()) return std::nullopt;
  auto S = propose_support(rays);
  if (!S) return std::nullopt;
  LinealityProof proof;
  proof.in_lineality = *S;
  auto lambda = positive_dependency(rays, *S);
  if (!lambda) return std::nullopt;
  proof.lambda = std::move(*lambda);
  bool all = true;
  for (bool b : *S) all = all && b;
  if (!all) {
    auto y = separator_outside(rays, *S);
    if (!y) return std::nullopt;
    proof.y = std::move(*y);
  }
  if (!lineality_proof_holds(rays, proof)) return std::nullopt;
  return proof;
}

}  // namespace wrenchcert::internal
