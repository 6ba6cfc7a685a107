// Parameter sweeps over a case template, with exactly refined verdict
// boundaries (docs/sweep.md).
//
// A sweep spec is {"template": <case object>, "parameters": [...],
// "refine_width": "<rational>"}.  In the template every string that is not
// a name (name, description, kind, pyramid, frame, comment) is an exact
// rational expression of the parameters ("0.5 + s/2", "(1 - t*t)/(1 + t*t)");
// contacts and the object may carry a "rotation": {"tan_half": "<expr>"}
// applied exactly with rational cos/sin (docs/sweep.md#rotations).
//
// Every grid point is analysed independently (no global state), possibly on
// several threads; results are stored in grid order, so the output does not
// depend on the thread count.
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

/// Exact value of an arithmetic expression: rational literals ("3", "0.25",
/// "1e-9"), parameter names, + - * /, unary minus, parentheses and integer
/// powers "x^2" (exponent: an integer literal, optionally negative).
/// Throws std::invalid_argument with a message on a syntax error, an
/// unknown name or a division by zero.
Rational evaluate_expression(const std::string& expression, const std::map<std::string, Rational>& variables);

struct SweepParameter {
  std::string name;
  Rational from, to;   ///< from != to
  int steps = 2;       ///< grid points, >= 2 (from and to included)
  Rational value(int i) const {
    Rational f(i, steps - 1);
    f.canonicalize();  // gmpxx does not reduce a fraction built from two integers
    return from + (to - from) * f;
  }
};

struct SweepSpec {
  std::string source;                     ///< file name, for messages
  nlohmann::json template_case;           ///< exact DOM (parse_json_exact)
  std::vector<SweepParameter> parameters; ///< 1 or 2
  /// Boundary intervals are refined until hi - lo <= refine_width * |to - from|
  /// of the bisected parameter (relative width; default 1e-9).
  Rational refine_width = Rational(1, 1000000000);
};

/// Parse and validate a sweep spec.  Throws InputError.
SweepSpec parse_sweep_spec(const std::string& text, const std::string& source);
SweepSpec load_sweep_spec(const std::string& path);

/// The case JSON at one parameter point: expressions evaluated, rotations
/// applied, template-only fields removed.  Throws InputError (e.g. a division
/// by zero at this point), naming the JSON path and the parameter values.
nlohmann::json instantiate_case(const SweepSpec& spec, const std::vector<Rational>& values);
/// instantiate_case + parse_case.
Model instantiate_model(const SweepSpec& spec, const std::vector<Rational>& values, const InputLimits& limits = {});

/// What a sweep records at one parameter point.
struct SweepSample {
  std::vector<Rational> values;     ///< one per parameter
  bool has_stability = false;       ///< false in matrix mode without W
  Verdict stability = Verdict::infeasible;
  SignedMeasure z;
  InternalForceVerdict internal_force = InternalForceVerdict::never;
};

/// Analyse one point (instantiate + analyze).
SweepSample sample_at(const SweepSpec& spec, const std::vector<Rational>& values, const InputLimits& limits = {});

enum class BoundaryKind { stability, internal_force };
const char* to_string(BoundaryKind k);

/// A certified boundary: along parameter `axis`, with the other parameter
/// fixed, the verdict of `kind` at lo differs from the verdict at hi; both
/// were computed exactly at exactly these values (verdict_label names them).
struct Boundary {
  BoundaryKind kind = BoundaryKind::stability;
  int axis = 0;                       ///< the bisected parameter
  std::vector<int> cell;              ///< grid index of the lower neighbour
  std::vector<Rational> fixed;        ///< parameter values; entry `axis` unused (= lo)
  Rational lo, hi;
  SweepSample lo_sample, hi_sample;   ///< the analyses at lo and hi
};

struct SweepOptions {
  int jobs = 0;                       ///< worker threads; 0: std::thread::hardware_concurrency()
  InputLimits limits;
  /// Called (from one thread at a time) after each finished analysis with
  /// (done, total-so-far); total grows when the refinement phase starts.
  std::function<void(std::size_t, std::size_t)> progress;
};

struct SweepResult {
  std::vector<SweepParameter> parameters;
  Rational refine_width;
  /// Grid samples in grid order: index = i0 * steps1 + i1 (the last
  /// parameter varies fastest).
  std::vector<SweepSample> grid;
  std::vector<Boundary> boundaries;   ///< sorted by (cell, axis, kind)
  std::size_t analyses = 0;           ///< total analyze() calls
  const SweepSample& at(int i0, int i1 = 0) const;
};

/// Run the sweep: analyse the grid, then bisect every neighbouring pair with
/// different verdicts.  Throws InputError if some point is invalid.
SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options = {});

/// The verdict strings used in outputs and for boundary detection.
std::string stability_label(const SweepSample& s);
std::string internal_force_label(const SweepSample& s);
/// The label of the verdict of `kind` (stability_label or internal_force_label).
std::string verdict_label(const SweepSample& s, BoundaryKind kind);

/// Deterministic outputs (same spec, same bytes, whatever the thread count).
nlohmann::json sweep_to_json(const SweepResult& r, int digits = 17);
std::string sweep_to_csv(const SweepResult& r, int digits = 17);

}  // namespace wrenchcert
