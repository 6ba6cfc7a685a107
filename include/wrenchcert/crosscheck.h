// Cross-checking the planner's floating-point LPs (float_lp.h) against the
// exact analysis (analyze.h), case by case (docs/crosscheck.md).
//
// The exact side decides; the float side is judged.  Errors are computed
// from the exact value rounded to double, for printing only; whether the
// signs agree is decided from the exact sign and the float status/sign.
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/float_lp.h"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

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
};

/// Compare.  Preconditions: `analysis` = analyze(model).
CrosscheckResult crosscheck(const Model& model, const Analysis& analysis, const CrosscheckOptions& options = {});

/// One JSON object per case: case, quantity ("z1"), exact, exact_rational,
/// exact_squared, exact_sign, exact_verdict, float, float_status, abs_error,
/// rel_error, sign_agree, agree, borderline, internal_force {...}, reasons.
nlohmann::json to_json(const CrosscheckResult& r);
std::string to_text(const CrosscheckResult& r);

}  // namespace wrenchcert
