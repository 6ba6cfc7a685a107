// Cross-checking the planner's floating-point LPs (the seed's two LPs in
// double precision with GLPK) and, when asked, the peers' float grasp and
// balance measures (GraspIt!'s qhull epsilon and volume, hpp's robustness
// LP) against the exact analysis (analyze.h), case by case (docs/crosscheck.md).
//
// The exact side decides; the float side is judged.  Errors are computed
// from the exact value rounded to double, for printing only; whether the
// signs agree is decided from the exact sign and the float status/sign.
#pragma once

#include "wrenchcert/analyze.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

/// Outcome of one floating-point LP (GLPK; docs/crosscheck.md).  Solver
/// settings, the documented contract of this path: glp_simplex, primal
/// simplex, presolve off, no scaling, GLPK's default tolerances.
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

/// How the float GWS_L1 is hulled (docs/crosscheck.md#grasp-and-balance-measures).
enum class GwsQhull {
  /// GraspIt!'s options "qhull Pp n Qx QJ C-0.0001": the input joggled by a
  /// seeded random amount (about 1e-11 of the data's width), premerged.
  graspit,
  /// "qhull Qt": merged and triangulated, not joggled (double rounding alone).
  triangulated,
};
const char* to_string(GwsQhull q);

struct CrosscheckOptions {
  /// Tolerance of the comparison (default 1e-9): a float z1 agrees when its
  /// absolute or relative error is at most this; a value (exact or float)
  /// within it of 0, or an internal-force margin within it of 0, is
  /// "borderline".  The grasp and balance measures are judged with it too.
  double tolerance = 1e-9;
  FloatLpOptions lp;
  /// Also judge the float counterparts of the grasp and balance measures
  /// (the CLI's crosscheck --quality).  Precondition: the analysis was
  /// computed with AnalyzeOptions::quality.
  bool quality = false;
  GwsQhull qhull = GwsQhull::graspit;  ///< the CLI's --qhull
};

/// GWS_L1 = conv{w_ij} hulled by qhull in double, as GraspIt! does
/// (src/gws.cpp, src/quality/qualEpsilon.cpp, qualVolume.cpp).
enum class FloatHullStatus {
  hull,         ///< qhull returned facets
  qhull_error,  ///< qhull failed (too few points, a flat input, a topology error): GraspIt! then has no hyperplanes
  failed,       ///< not run: the wrenches are not representable in double
};
const char* to_string(FloatHullStatus s);

struct FloatGwsResult {
  FloatHullStatus status = FloatHullStatus::failed;
  std::string qhull_command;   ///< the options passed to qhull
  int qhull_exit = 0;          ///< qh_new_qhull's exit code
  std::string note;            ///< qhull's first error line, or why it did not run
  int points = 0, facets = 0;
  double joggle = 0;           ///< QJ's joggle (0 without)
  /// hull: min over the facets of -offset, the signed distance of the origin
  /// from the nearest facet plane (> 0 inside; < 0: minus how far the origin
  /// lies beyond the plane it violates most, a lower bound on its distance
  /// to the set).  This is the float epsilon_l1 judged.
  double epsilon = 0;
  /// GraspIt!'s force closure (GWS::computeHyperplaneMetrics): a hull with no
  /// facet offset > 0.  False after a qhull error.
  bool force_closure = false;
  /// What GraspIt!'s QualEpsilon::evaluate returns: epsilon when
  /// force_closure, else -1 (also after a qhull error).
  double graspit_epsilon = -1;
  /// qhull's totvol (GraspIt!'s hullVolume; 0 after a qhull error, as GraspIt! keeps it).
  double volume = 0;
};

/// One exact measure against its float counterpart.  Sign classes: -1, 0,
/// +1, 2 (+inf), -3 (infeasible); an unknown float class never agrees.
struct MeasureCrosscheck {
  bool available = false;       ///< the exact side has a value (else `unavailable` says why; nothing is judged)
  std::string unavailable;
  std::string exact_text;       ///< "p/q", "sqrt(p/q)", "-sqrt(p/q)", "inf" or "infeasible"
  int exact_class = 0;
  std::optional<double> exact_double;  ///< printing and errors only; absent when a double cannot hold it
  std::string float_status;     ///< "hull", "qhull_error", "optimal", "infeasible", "unbounded", "failed"
  std::optional<double> float_value;
  std::optional<double> abs_error, rel_error;
  bool sign_judged = true;      ///< false for the volume (it has no sign question)
  bool sign_agree = true;       ///< exact class == float class, strictly
  bool agree = true;            ///< within tolerance (rules per measure: docs/crosscheck.md)
  bool borderline = false;
};

/// The grasp and balance measures (quality.h) against GraspIt!'s float
/// epsilon_l1, force closure and volume and hpp's float generator margin.
struct QualityCrosscheck {
  GwsQhull qhull = GwsQhull::graspit;
  FloatGwsResult gws;                ///< qhull's GWS_L1 (status failed and not run when no measure needs it)
  MeasureCrosscheck epsilon_l1, volume_l1, generator_margin;
  bool has_force_closure = false;    ///< the exact side decided force closure
  bool exact_force_closure = false;
  bool force_closure_agree = true;   ///< GraspIt!'s force closure == the exact one
  FloatLpResult float_margin;        ///< GLPK on hpp's robustness LP (status failed when the margin is unavailable)

  bool agree() const { return epsilon_l1.agree && volume_l1.agree && generator_margin.agree && force_closure_agree; }
  bool borderline() const {
    return epsilon_l1.borderline || volume_l1.borderline || generator_margin.borderline || !force_closure_agree;
  }
  /// A wrong sign of epsilon_l1 or of the margin, or a wrong force-closure verdict.
  bool wrong_sign_or_verdict() const {
    return !epsilon_l1.sign_agree || !generator_margin.sign_agree || !force_closure_agree;
  }
  bool outside_tolerance() const { return !epsilon_l1.agree || !volume_l1.agree || !generator_margin.agree; }
};

struct CrosscheckResult {
  std::string case_path;

  // --- stability measure z1 (absent in matrix mode without W)
  bool has_stability = false;
  Verdict exact_verdict = Verdict::infeasible;
  int exact_sign = 0;                    ///< sign of z1 (P empty: -1, treated as "no equilibrium")
  bool exact_infinite = false;
  std::optional<Rational> exact_squared; ///< z1^2
  std::optional<Rational> exact_value;   ///< z1 when rational
  std::optional<double> exact_double;    ///< z1 rounded (printing / errors only)
  FloatLpResult float_z1;
  std::optional<double> abs_error, rel_error;
  bool sign_agree = true;   ///< exact sign class == float status/sign class, strictly
  bool z1_agree = true;     ///< within tolerance (see CrosscheckOptions)
  bool z1_borderline = false;

  // --- internal force
  InternalForceVerdict exact_internal = InternalForceVerdict::never;
  FloatLpResult float_internal;
  std::optional<InternalForceVerdict> float_internal_verdict;  ///< absent if GLPK failed
  FloatInternalMargins margins;
  double internal_margin = 0;  ///< signed: > 0 robust never, < 0 robust may, ~0 fragile
  bool internal_agree = true;
  bool internal_borderline = false;

  std::vector<std::string> reasons;  ///< why borderline / disagreeing, for people (the quality measures' too)

  /// The grasp and balance measures' comparison (CrosscheckOptions::quality).
  std::optional<QualityCrosscheck> quality;

  bool agree() const { return z1_agree && internal_agree && (!quality || quality->agree()); }
  bool borderline() const { return z1_borderline || internal_borderline || (quality && quality->borderline()); }
  /// The float answer is qualitatively wrong: z1's sign class (a GLPK
  /// failure included: it gave no sign), the internal-force verdict, or
  /// (with quality) a sign or force-closure verdict of QualityCrosscheck.
  /// Counted even when the value is within tolerance.
  bool wrong_sign_or_verdict() const {
    return (has_stability && !sign_agree) || !internal_agree || (quality && quality->wrong_sign_or_verdict());
  }
  /// z1's float value (or status) is not within tolerance of the exact z1.
  bool z1_outside_tolerance() const { return has_stability && !z1_agree; }
  /// Some float value is not within tolerance: z1, or (with quality) a grasp and balance measure.
  bool outside_tolerance() const { return z1_outside_tolerance() || (quality && quality->outside_tolerance()); }
};

/// Compare.  Preconditions: `analysis` = analyze(model).
CrosscheckResult crosscheck(const Model& model, const Analysis& analysis, const CrosscheckOptions& options = {});

/// One JSON object per case: case, quantity ("z1"), exact, exact_rational,
/// exact_squared, exact_sign, exact_verdict, float, float_status, abs_error,
/// rel_error, sign_agree, agree, borderline, internal_force {...}, reasons,
/// and with quality a "quality" object (docs/crosscheck.md).
nlohmann::json to_json(const CrosscheckResult& r);
std::string to_text(const CrosscheckResult& r);

}  // namespace wrenchcert
