// The excessive-internal-force judgement (docs/theory.md §7), decided by two
// independent exact methods that must agree.
#pragma once

#include "wrenchcert/model.h"
#include "wrenchcert/polyhedron.h"

#include <vector>

namespace wrenchcert {

enum class InternalForceVerdict { never, may };
const char* to_string(InternalForceVerdict v);

/// Self-equilibrating force of one contact in the internal-force mode.
struct ContactForce {
  int contact = -1;   ///< index into Model::contacts (-1 in matrix mode)
  RVec k;             ///< the contact's share of the certificate k
  RVec force;         ///< f = C k (geometry mode)
};

/// How method 2 (the exact hull) decided (the report words it:
/// hull_method_text in report.h).
enum class InternalForceHullMethod {
  polyhedron_facets,  ///< never: P's exact facet normals span wrench space and W0's columns are rays of P
  cone_facets,        ///< never: exactly verified facets of cone(W0) (qhull proposals) spanning wrench space
  polyhedron_lineality, ///< W0's nonzero columns are exactly P's rays: P's exact lineality space decides
  point_location,     ///< exact point location of the origin in conv(W0 columns)
  not_run             ///< the verdict-first route (judge_internal_force_lp): method 2 did not run, hull_may means nothing
};

/// How method 1 (the LP side) decided; every route ends in an exact check.
enum class InternalForceLpRoute {
  no_columns,          ///< W0 has no column: vacuously never
  rounded_separator,   ///< never: the rounded unit-sum y, perceptron-corrected, separates the columns (checked exactly)
  float_dependency,    ///< may: GLPK's basis, solved exactly, gives k >= 0 with W0 k = 0, 1.k = 1
  float_separator,     ///< never: GLPK's y, rounded and checked exactly
  exact_lp             ///< CGAL's exact LP solver decided
};

struct InternalForceResult {
  InternalForceVerdict verdict = InternalForceVerdict::never;
  std::vector<WrenchColumn> columns;  ///< W0
  /// may: k >= 0, sum k = 1, W0 k = 0.  never: empty.
  RVec k;
  /// never: y with y . w > 0 for every column w (Gordan).  may: empty.
  RVec y;
  std::vector<ContactForce> forces;   ///< may: per contact, contacts with nonzero share
  bool lp_may = false;                ///< method 1: exact LP feasibility
  bool hull_may = false;              ///< method 2: origin in conv(W0 columns), exact hull
  InternalForceHullMethod hull_method = InternalForceHullMethod::point_location;  ///< how method 2 decided
  InternalForceLpRoute lp_route = InternalForceLpRoute::exact_lp;                ///< how method 1 decided
  std::vector<int> zero_columns;      ///< columns of W0 that are zero (degenerate input)
};

/// Decide and certify.  Throws InternalError (a std::logic_error) if the two methods disagree
/// (an internal error: never hidden).  If P (built from the same data) is
/// given and its rays include every nonzero W0 column, P's exactly verified
/// facet normals are valid inequalities of cone(W0); when they span R^n they
/// prove "never" on the hull side at no extra cost.  The hull side's own
/// hulls and triangulations are bounded by hull.max_facets (qhull_limits,
/// triangulation_cell_limit in docs/robustness.md#input-limits): past that it
/// throws InputError (no file, no pointer; analyze() names the case and W0).
InternalForceResult judge_internal_force(const Model& model, const WrenchData& data,
                                         const Polyhedron* polyhedron = nullptr, const HullOptions& hull = {});

/// Method 1 alone, for the verdict-first route (measures.h): the same exact
/// LP side and the same re-verified certificate (k or y), without the hull
/// side's second opinion (hull_method = not_run).  The verdict is exact
/// either way; the second method only guards against a bug in the first.
InternalForceResult judge_internal_force_lp(const Model& model, const WrenchData& data);

}  // namespace wrenchcert
