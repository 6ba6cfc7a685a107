// Cross-checking the planner's floating-point LPs (the seed's two LPs in
// double precision with GLPK) against the
// exact analysis (analyze.h), case by case (docs/crosscheck.md).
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

struct CrosscheckOptions {
  /// Tolerance of the comparison (default 1e-9): a float z1 agrees when its
  /// absolute or relative error is at most this; a value (exact or float)
  /// within it of 0, or an internal-force margin within it of 0, is
  /// "borderline".
  double tolerance = 1e-9;
  FloatLpOptions lp;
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

  std::vector<std::string> reasons;  ///< why borderline / disagreeing, for people

  bool agree() const { return z1_agree && internal_agree; }
  bool borderline() const { return z1_borderline || internal_borderline; }
  /// The float answer is qualitatively wrong: z1's sign class (a GLPK
  /// failure included: it gave no sign) or the internal-force verdict.
  /// Counted even when the value is within tolerance.
  bool wrong_sign_or_verdict() const { return (has_stability && !sign_agree) || !internal_agree; }
  /// z1's float value (or status) is not within tolerance of the exact z1.
  bool outside_tolerance() const { return has_stability && !z1_agree; }
};

/// Compare.  Preconditions: `analysis` = analyze(model).
CrosscheckResult crosscheck(const Model& model, const Analysis& analysis, const CrosscheckOptions& options = {});

/// One JSON object per case: case, quantity ("z1"), exact, exact_rational,
/// exact_squared, exact_sign, exact_verdict, float, float_status, abs_error,
/// rel_error, sign_agree, agree, borderline, internal_force {...}, reasons.
nlohmann::json to_json(const CrosscheckResult& r);
std::string to_text(const CrosscheckResult& r);

}  // namespace wrenchcert
