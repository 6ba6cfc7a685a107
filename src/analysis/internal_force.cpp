#include "wrenchcert/internal_force.h"

#include "hull/exact_lp.h"
#include "hull/filtered_hull.h"
#include "hull/origin_in_hull.h"
#include "hull/float_guidance.h"
#include "wrenchcert/polyhedron.h"

#include "wrenchcert/error.h"

#include <algorithm>

namespace wrenchcert {

// Implementation file: the internal helpers of the lower layers by name.
using namespace internal;

const char* to_string(InternalForceVerdict v) { return v == InternalForceVerdict::may ? "may" : "never"; }

namespace {

// P's facet normals a (outward: a.r <= 0 on every ray of P) span R^n, and
// every nonzero W0 column is a ray of P: then cone(W0) lies in the pointed
// cone {d : a.d <= 0 for all facets}, so it is pointed.  A rank modulo a
// prime is a lower bound, so reaching n is a proof.
bool pointed_by_polyhedron_facets(const Polyhedron& P, const std::vector<WrenchColumn>& columns, int n) {
  if (P.empty || P.facets.size() < static_cast<std::size_t>(n)) return false;
  for (const auto& c : columns) {
    if (is_zero(c.wrench)) return false;
    bool is_ray = false;
    for (const auto& g : P.generators)
      if (!g.is_point && g.w == c.wrench) { is_ray = true; break; }
    if (!is_ray) return false;
  }
  std::vector<RVec> normals;
  for (const auto& f : P.facets) normals.push_back(f.a);
  return ModVectors(normals).rank() == n;
}

// The nonzero W0 columns, as a set, are exactly P's rays (so cone(W0) is P's
// recession cone).  False for an empty P, whose rays were never computed.
bool rays_are_w0(const Polyhedron& P, const std::vector<WrenchColumn>& columns) {
  if (P.empty) return false;
  std::vector<RVec> rays, cols;
  for (const auto& g : P.generators)
    if (!g.is_point) rays.push_back(g.w);
  for (const auto& c : columns)
    if (!is_zero(c.wrench)) cols.push_back(c.wrench);
  std::sort(rays.begin(), rays.end());
  rays.erase(std::unique(rays.begin(), rays.end()), rays.end());
  std::sort(cols.begin(), cols.end());
  cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
  return rays == cols;
}

}  // namespace

namespace {

InternalForceResult judge(const Model& model, const WrenchData& data, const Polyhedron* polyhedron, bool hull_side,
                          std::size_t max_facets) {
  InternalForceResult r;
  r.columns = data.w0;
  const std::size_t n = static_cast<std::size_t>(data.n), m = r.columns.size();
  for (std::size_t j = 0; j < m; ++j)
    if (is_zero(r.columns[j].wrench)) r.zero_columns.push_back(static_cast<int>(j));

  // Method 1, exact LPs.  Gordan's alternative: exactly one of
  //   (a) W0 k = 0, 1^T k = 1, k >= 0      (internal force may be generated)
  //   (b) W0^T y >= 1, y free              (never)
  // is feasible.  Candidates come first, each verified exactly: a rounded
  // sum for (b), GLPK's basis for (a), GLPK's separator for (b); the exact
  // LPs run only when none verifies.  Whichever holds is re-verified below.
  std::vector<RVec> pts;  // the columns' wrenches, for both methods
  for (const auto& c : r.columns) pts.push_back(c.wrench);
  RVec k;
  bool a_feasible = false;
  RVec y;
  bool b_feasible = false;
  if (m > 0) {
    // Cheap candidate for (b) first: the sum of the columns scaled to unit
    // 1-norm separates them whenever they lie well inside a half-space.  It
    // is accepted only if it verifies exactly, and then (a) is infeasible by
    // the alternative; otherwise the LPs decide.
    // Perceptron corrections (rounded_separator_candidate) rescue most of
    // the sums that miss, with bounded work where nothing separates.
    RVec cand = rounded_separator_candidate(pts, separator_correction_budget(m));
    bool separates = true;
    for (const auto& c : r.columns) separates = separates && dot(cand, c.wrench) > 0;
    if (separates) {
      b_feasible = true;
      y = primitive_integer(cand);
      r.lp_route = InternalForceLpRoute::rounded_separator;
    }
  }
  if (m > 0 && !b_feasible) {
    // Then a candidate for (a) from GLPK's basis, solved and verified exactly
    // (float_guidance.h): a system of n + 1 rows, cheaper than the separator's
    // LP with one row per column, and the answer for force-closure grasps.
    std::vector<RVec> rows(n + 1, RVec(m));
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < m; ++j) rows[i][j] = r.columns[j].wrench[i];
    rows[n] = RVec(m, Rational(1));
    RVec rhs(n + 1);
    rhs[n] = 1;
    if (auto x = float_guided_nonnegative_solution(rows, rhs, m)) {
      a_feasible = true;
      k = std::move(*x);
      r.lp_route = InternalForceLpRoute::float_dependency;
    }
  }
  if (m > 0 && !b_feasible && !a_feasible) {
    if (auto sep = float_guided_separator(pts)) {  // GLPK's y, verified exactly
      b_feasible = true;
      y = std::move(*sep);
      r.lp_route = InternalForceLpRoute::float_separator;
    }
  }
  if (m > 0 && !b_feasible && !a_feasible) {
    Program pa;
    pa.variables = m;
    for (std::size_t i = 0; i < n; ++i) {
      RVec row(m);
      for (std::size_t j = 0; j < m; ++j) row[j] = r.columns[j].wrench[i];
      pa.add_row(std::move(row), Relation::equal, 0);
    }
    pa.add_row(RVec(m, Rational(1)), Relation::equal, 1);
    ProgramSolution sa = solve_program(pa);
    a_feasible = sa.status == ProgramStatus::optimal;
    if (a_feasible) k = sa.x;
  }
  if (!a_feasible && !b_feasible) {
    Program pb;
    pb.variables = n;
    pb.lower.assign(n, std::nullopt);
    pb.upper.assign(n, std::nullopt);
    for (const auto& c : r.columns) pb.add_row(c.wrench, Relation::greater_equal, 1);
    if (m == 0) {
      b_feasible = true;  // vacuous: no column to separate
      y = RVec(n);
      r.lp_route = InternalForceLpRoute::no_columns;
    } else {
      ProgramSolution sb = solve_program(pb);
      b_feasible = sb.status == ProgramStatus::optimal;
      if (b_feasible) y = sb.x;
    }
  }
  if (!a_feasible && !b_feasible)
    internal_error("judge_internal_force", "Gordan alternative violated (neither LP feasible)");
  r.lp_may = a_feasible;

  // Method 2, exact hull: is the origin in the convex hull of the columns?
  // "never": facets of cone(W0) whose normals span R^n (pointed cone) are a
  // hull-side proof; without one, or for "may", the hull point location decides.
  if (!hull_side) {
    r.hull_may = r.lp_may;  // not a second opinion: hull_method says so
    r.hull_method = InternalForceHullMethod::not_run;
  } else if (!r.lp_may && polyhedron && pointed_by_polyhedron_facets(*polyhedron, r.columns, data.n)) {
    r.hull_may = false;
    r.hull_method = InternalForceHullMethod::polyhedron_facets;
  } else if (!r.lp_may && origin_outside_hull_by_facets(pts, y, data.n, max_facets)) {
    r.hull_may = false;
    r.hull_method = InternalForceHullMethod::cone_facets;
  } else if (polyhedron && rays_are_w0(*polyhedron, r.columns)) {
    // cone(nonzero W0 columns) is P's recession cone, whose lineality space
    // the hull computed exactly: 0 is in conv(W0) iff a column is zero or
    // some columns have a positive combination equal to 0, i.e. iff that
    // lineality space is nonzero.
    r.hull_may = !r.zero_columns.empty() || !polyhedron->lineality.empty();
    r.hull_method = InternalForceHullMethod::polyhedron_lineality;
  } else {
    // For "may", the triangulation of the LP's support alone (at most n + 1
    // columns) is tried first: its exact point location is a proof of its
    // own, and it spares the triangulation of every column.
    std::vector<std::size_t> support;
    for (std::size_t j = 0; j < k.size(); ++j)
      if (sgn(k[j]) > 0) support.push_back(j);
    r.hull_may = origin_in_convex_hull(pts, data.n, max_facets, support);
    r.hull_method = InternalForceHullMethod::point_location;
  }
  if (r.hull_may != r.lp_may)
    internal_error("judge_internal_force", std::string("the internal-force methods disagree (LP: ") +
                                               (r.lp_may ? "may" : "never") + ", hull: " + (r.hull_may ? "may" : "never") + ")");

  // Re-check the certificate with plain arithmetic before reporting it.
  if (r.lp_may) {
    r.verdict = InternalForceVerdict::may;
    r.k = k;
    RVec sum(n);
    Rational total = 0;
    for (std::size_t j = 0; j < m; ++j) {
      if (k[j] < 0) internal_error("judge_internal_force", "negative internal-force multiplier");
      sum = sum + k[j] * r.columns[j].wrench;
      total += k[j];
    }
    if (!is_zero(sum) || total != 1) internal_error("judge_internal_force", "the internal-force certificate fails");
    if (!model.matrix_mode) {
      for (std::size_t c = 0; c < model.contacts.size(); ++c) {
        const Contact& ct = model.contacts[c];
        ContactForce cf;
        cf.contact = static_cast<int>(c);
        cf.force = RVec(static_cast<std::size_t>(model.dimension));
        bool any = false;
        for (std::size_t j = 0; j < m; ++j)
          if (r.columns[j].contact == static_cast<int>(c)) {
            cf.k.push_back(k[j]);
            cf.force = cf.force + k[j] * ct.edge_vectors[static_cast<std::size_t>(r.columns[j].edge)];
            any = any || k[j] != 0;
          }
        if (any) r.forces.push_back(std::move(cf));
      }
    }
  } else {
    r.verdict = InternalForceVerdict::never;
    r.y = y;
    for (const auto& c : r.columns)
      if (dot(y, c.wrench) <= 0) internal_error("judge_internal_force", "the Gordan certificate fails");
  }
  return r;
}

}  // namespace

InternalForceResult judge_internal_force(const Model& model, const WrenchData& data, const Polyhedron* polyhedron,
                                         const HullOptions& hull) {
  return judge(model, data, polyhedron, true, hull.max_facets);
}

InternalForceResult judge_internal_force_lp(const Model& model, const WrenchData& data) {
  return judge(model, data, nullptr, false, static_cast<std::size_t>(-1));
}

}  // namespace wrenchcert
