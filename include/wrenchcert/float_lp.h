// The planner's fast path: the seed's two LPs in double precision with GLPK
// (docs/crosscheck.md).  Nothing here decides a reported verdict; these
// results exist to be compared with the exact ones (crosscheck.h).
//
// Solver settings (documented contract of this path): glp_simplex, primal
// simplex, presolve off, no scaling, GLPK's default tolerances
// (tol_bnd = 1e-7, tol_dj = 1e-7, tol_piv = 1e-10), terminal output off.
#pragma once

#include "wrenchcert/model.h"

#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

/// WrenchData with every number rounded to the nearest double (the exact
/// wrenches are computed first, then converted: this isolates the LP's own
/// floating-point behaviour from the modelling arithmetic).
struct FloatWrenchData {
  struct Part {
    int contact = -1;
    std::size_t joints = 0, edges = 0;
    std::vector<double> A;    ///< joints x edges, row-major (= J^T C)
    std::vector<double> tau;  ///< joints
    std::vector<double> GC;   ///< n x edges, row-major
  };
  int n = 0;
  std::vector<double> q_known;                 ///< n
  std::vector<std::vector<double>> free;       ///< columns of W for free contacts (each n)
  std::vector<Part> force_controlled;
  std::vector<std::vector<double>> w0;         ///< columns of W0 (each n)
  bool has_stability = true;
  /// K (n x n, row-major) with K^T K = M, l_i = K e_i: the model's rational
  /// factor (stability.h rational_inertia_factor) converted when it exists,
  /// else the double Cholesky factor of M (upper triangular; diag(sqrt M_ii)
  /// for diagonal M) -- the same K the exact side uses, rounded.
  std::vector<double> K;
  /// False when some number overflows double (|x| > 1.8e308): no LP is run.
  bool finite = true;
};

/// Convert (model gives M and its factor).  Precondition: data = wrench_data(model).
FloatWrenchData to_float(const Model& model, const WrenchData& data);

enum class FloatStatus { optimal, infeasible, unbounded, failed };
const char* to_string(FloatStatus s);

struct FloatLpOptions {
  bool presolve = false;  ///< glp_smcp::presolve (GLP_OFF by default)
  bool scale = false;     ///< call glp_scale_prob(GLP_SF_AUTO) first (not by default)
};

struct FloatLpResult {
  FloatStatus status = FloatStatus::failed;
  double value = 0;            ///< objective (status optimal only)
  int glpk_return = 0;         ///< glp_simplex's return code (0 = solved)
  int glpk_status = 0;         ///< glp_get_status (GLP_OPT, GLP_NOFEAS, GLP_UNBND, ...)
  int rows = 0, columns = 0;   ///< LP size
  std::string note;            ///< why failed, etc.
};

/// The z1 LP exactly as the slides write it: maximise z' over z' (free) and
/// k'_1..k'_2n >= 0 subject to, for i = 1..n,
///   z' l_i = Q_known + W k'_i,   -z' l_i = Q_known + W k'_{n+i},
/// and tau_j = A_j k'_{b,j} for every block b and force-controlled part j
/// (each block k'_b covers the free columns and every part's columns).
/// Infeasible <=> the origin is outside P (or P is empty); unbounded <=>
/// P = R^n.  Precondition: data.has_stability.
FloatLpResult float_z1(const FloatWrenchData& data, const FloatLpOptions& options = {});

/// The internal-force LP: maximise 1^T k s.t. W0 k = 0, k >= 0.
/// Optimal (value 0) reads "never"; unbounded reads "may".
FloatLpResult float_internal_force(const FloatWrenchData& data, const FloatLpOptions& options = {});

/// Fragility indicators for the internal-force verdict, in double (not part
/// of the slides; used only to flag borderline cases).  Columns are scaled to
/// unit infinity norm (zero columns dropped).
///  * gordan: max t s.t. y . w_j >= t for all j, -1 <= y <= 1.  > 0 proves
///    "never" in floating point; its size is the margin.  0 for "may".
///  * depth: max r s.t. +-r b_i in conv{w_j} for an orthonormal basis b_i
///    of span{w_j} (so a "may" whose columns span only a subspace -- a
///    spatial two-finger pinch cannot load torsion about its axis -- is not
///    called fragile for that reason alone).  Infeasible when 0 is outside
///    the hull ("never"), 0 when the origin is on the relative boundary of
///    the hull (e.g. mu exactly at a force-closure threshold), > 0 for a
///    "may" that survives small changes of the columns within their span.
struct FloatInternalMargins {
  FloatLpResult gordan, depth;
  int span_dimension = 0;  ///< numerical rank of the unit columns (threshold 1e-9)
};
FloatInternalMargins float_internal_margins(const FloatWrenchData& data, const FloatLpOptions& options = {});

/// Float-guided exact feasibility: a point of { x >= 0 : A x = b } (rows of
/// A each of length `variables`).  GLPK solves the system in double only to
/// choose a basis; the basic columns are then solved exactly (rational
/// elimination) and the point is returned only if it satisfies A x = b and
/// x >= 0 exactly.  nullopt means "not found this way" (GLPK failed, or its
/// basis does not verify), never "infeasible": callers then ask the exact
/// LP solver.
std::optional<RVec> float_guided_nonnegative_solution(const std::vector<RVec>& rows, const RVec& b,
                                                      std::size_t variables);

/// Float-guided exact separator: an integer y with y.v > 0 for every given
/// vector v (all of one length n), i.e. a proof that cone(v) is pointed and
/// misses 0 (Gordan).  GLPK solves max t s.t. y.v >= t, -1 <= y <= 1 in
/// double; its y is rounded to small integers and returned only if y.v > 0
/// holds exactly for every v.  nullopt means "not found this way", never
/// "no separator exists".
std::optional<RVec> float_guided_separator(const std::vector<RVec>& vectors);

}  // namespace wrenchcert
