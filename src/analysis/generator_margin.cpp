#include "analysis/generator_margin.h"

#include "hull/exact_lp.h"
#include "hull/float_guidance.h"
#include "hull/lineality.h"
#include "wrenchcert/error.h"

#include <set>

namespace wrenchcert::internal {

std::optional<RVec> strictly_positive_dependency(const std::vector<RVec>& columns, std::size_t n) {
  std::vector<RVec> nonzero;
  std::vector<std::size_t> where;
  for (std::size_t j = 0; j < columns.size(); ++j)
    if (!is_zero(columns[j])) {
      nonzero.push_back(columns[j]);
      where.push_back(j);
    }
  RVec d(columns.size(), Rational(1));
  if (nonzero.empty()) return d;
  if (auto proof = float_guided_full_lineality(nonzero)) {
    for (std::size_t i = 0; i < where.size(); ++i) d[where[i]] = proof->lambda[i];
  } else {
    // d = 1 + d', d' >= 0, sum d'_j c_j = -sum c_j.
    Program lp;
    lp.variables = nonzero.size();
    for (std::size_t r = 0; r < n; ++r) {
      RVec row(nonzero.size());
      Rational rhs = 0;
      for (std::size_t i = 0; i < nonzero.size(); ++i) {
        row[i] = nonzero[i][r];
        rhs -= nonzero[i][r];
      }
      lp.add_row(std::move(row), Relation::equal, rhs);
    }
    ProgramSolution s = solve_program(lp);
    if (s.status != ProgramStatus::optimal) return std::nullopt;
    for (std::size_t i = 0; i < where.size(); ++i) d[where[i]] = 1 + s.x[i];
  }
  RVec sum(n);
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (d[j] < 1) internal_error("strictly_positive_dependency", "a weight is below 1");
    sum = sum + d[j] * columns[j];
  }
  if (!is_zero(sum)) internal_error("strictly_positive_dependency", "the dependency does not sum to 0");
  return d;
}

namespace {


// Every claim of the result, in exact arithmetic (a failure is a bug).
void check_margin(const GeneratorMargin& g, const std::vector<RVec>& cols, std::size_t n) {
  const auto fail = [](const char* what) { internal_error("generator_margin", what); };
  RVec wk(n), wd(n), sum(n);
  for (std::size_t j = 0; j < cols.size(); ++j) sum = sum + cols[j];
  switch (g.status) {
    case MarginStatus::finite: {
      for (std::size_t j = 0; j < cols.size(); ++j) {
        if (g.k[j] < g.t) fail("a multiplier is below the margin");
        wk = wk + g.k[j] * cols[j];
        if (dot(cols[j], g.y) < 0) fail("the dual violates a constraint");
      }
      if (wk != Rational(-1) * g.q) fail("the multipliers do not balance q");
      if (dot(sum, g.y) != 1) fail("the dual is not normalised");
      if (Rational(-dot(g.q, g.y)) != g.t) fail("the dual value differs from the margin");
      return;
    }
    case MarginStatus::unbounded: {
      for (std::size_t j = 0; j < cols.size(); ++j) {
        if (g.direction[j] < 1) fail("a direction weight is below 1");
        wk = wk + g.k[j] * cols[j];
        wd = wd + g.direction[j] * cols[j];
      }
      if (wk != Rational(-1) * g.q || !is_zero(wd)) fail("the unbounded witness does not hold");
      return;
    }
    case MarginStatus::infeasible: {
      for (const auto& c : cols)
        if (dot(c, g.y) != 0) fail("the infeasibility witness is not orthogonal to the columns");
      if (dot(g.q, g.y) == 0) fail("the infeasibility witness is orthogonal to q");
      return;
    }
  }
}

}  // namespace

Measured<GeneratorMargin> generator_margin(const Model& model, const WrenchData& data) {
  const std::size_t n = static_cast<std::size_t>(data.n);
  GeneratorMargin g;
  g.q = data.q_known;
  // The force-controlled contacts' wrenches join q when each is one fixed wrench.
  for (const auto& part : data.force_controlled) {
    const std::string name = "\"" + model.contacts[static_cast<std::size_t>(part.contact)].name + "\"";
    auto kp = nonnegative_solutions(part.A, part.tau);
    if (!kp)
      return Measured<GeneratorMargin>::because("contact " + name +
                                          " cannot realise its commanded torques inside its pyramid (P is empty), "
                                          "so there is no known wrench to balance");
    std::set<RVec> images;
    for (const auto& v : kp->vertices) images.insert(part.GC * v);
    bool free_ray = false;
    for (const auto& r : kp->rays) free_ray = free_ray || !is_zero(part.GC * r);
    if (images.size() != 1 || free_ray)
      return Measured<GeneratorMargin>::because(
          "contact " + name +
          " is force-controlled through a jacobian whose torques leave a range of contact wrenches; the margin needs "
          "each force-controlled wrench fixed (a commanded \"force\", or a jacobian of rank " +
          std::to_string(model.dimension) + ")");
    g.q = g.q + *images.begin();
  }
  std::vector<RVec> cols;
  for (const auto& c : data.free) cols.push_back(c.wrench);
  const std::size_t m = cols.size();
  Measured<GeneratorMargin> out;
  const RVec minus_q = Rational(-1) * g.q;

  // Feasible iff -q is in the span of the columns (t is free, so k may be negative).
  std::optional<RVec> k0;
  if (m == 0) {
    if (is_zero(g.q)) k0 = RVec();
  } else {
    k0 = solve(RMat::from_columns(cols, n), minus_q);
  }
  if (!k0) {
    g.status = MarginStatus::infeasible;
    if (m == 0) {
      g.y = g.q;
    } else {
      for (const auto& y : null_space(RMat::from_columns(cols, n).transposed()))
        if (dot(y, g.q) != 0) {
          g.y = primitive_integer(y);
          break;
        }
    }
    check_margin(g, cols, n);
    out.value = std::move(g);
    return out;
  }
  if (m == 0) {  // nothing bounds t
    g.status = MarginStatus::unbounded;
    out.value = std::move(g);
    return out;
  }
  auto unbounded = [&](RVec d) {
    g.status = MarginStatus::unbounded;
    g.k = *k0;
    g.direction = std::move(d);
    check_margin(g, cols, n);
    out.value = std::move(g);
    return out;
  };

  // The LP in standard form: x = (k', t), k = k' + t 1, k' >= 0, t free;
  // W k' + (W 1) t = -q; minimise -t.
  RVec sum(n);
  for (const auto& c : cols) sum = sum + c;
  std::vector<RVec> rows(n, RVec(m + 1));
  for (std::size_t r = 0; r < n; ++r) {
    for (std::size_t j = 0; j < m; ++j) rows[r][j] = cols[j][r];
    rows[r][m] = sum[r];
  }
  RVec c(m + 1);
  c[m] = -1;
  std::vector<bool> nonneg(m + 1, true);
  nonneg[m] = false;
  std::optional<VerifiedOptimum> opt = float_guided_minimum(rows, minus_q, c, nonneg);
  if (!opt) {
    // Not proved optimal by GLPK's basis.  Given feasibility, the LP is
    // unbounded iff the columns have a strictly positive dependency; else the
    // exact LPs (primal, then dual) decide.
    if (auto d = strictly_positive_dependency(cols, n)) return unbounded(std::move(*d));
    Program lp;
    lp.variables = m + 1;
    for (std::size_t r = 0; r < n; ++r) lp.add_row(rows[r], Relation::equal, minus_q[r]);
    lp.objective = c;
    lp.lower.assign(m + 1, Rational(0));
    lp.upper.assign(m + 1, std::nullopt);
    lp.set_free(m);
    ProgramSolution s = solve_program(lp);
    if (s.status != ProgramStatus::optimal)
      internal_error("generator_margin", "the exact LP has no optimum, but it is feasible and bounded");
    // The dual, exactly: minimise -q.y s.t. w_j . y >= 0, (sum w_j) . y = 1, y free.
    Program dual;
    dual.variables = n;
    for (const auto& col : cols) dual.add_row(col, Relation::greater_equal, 0);
    dual.add_row(sum, Relation::equal, 1);
    dual.objective = minus_q;
    dual.lower.assign(n, std::nullopt);
    dual.upper.assign(n, std::nullopt);
    ProgramSolution ds = solve_program(dual);
    if (ds.status != ProgramStatus::optimal) internal_error("generator_margin", "the dual LP has no optimum");
    opt = VerifiedOptimum{s.x, Rational(-1) * ds.x, s.value};
  }
  g.status = MarginStatus::finite;
  g.t = opt->x[m];
  g.k.resize(m);
  for (std::size_t j = 0; j < m; ++j) g.k[j] = opt->x[j] + g.t;
  g.y = Rational(-1) * opt->y;  // the float route's y is the dual of "minimise -t": w_j . y <= 0
  check_margin(g, cols, n);
  out.value = std::move(g);
  return out;
}

}  // namespace wrenchcert::internal
