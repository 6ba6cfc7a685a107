// One call from a validated model to all computed data (Pinocchio style:
// the model is never modified; everything computed lives in Analysis).
#pragma once

#include "wrenchcert/input_limits.h"
#include "wrenchcert/internal_force.h"
#include "wrenchcert/measures.h"
#include "wrenchcert/polyhedron.h"
#include "wrenchcert/quality.h"
#include "wrenchcert/stability.h"
#include "wrenchcert/version.h"  // version(), which callers have long reached through this header

#include <functional>
#include <optional>
#include <string>

namespace wrenchcert {

struct AnalyzeOptions {
  HullOptions hull;
  /// Bound on P's generators (points and rays) before the hull is built
  /// (the CLI's --max-generators; default InputLimits' 1024).  The points of
  /// P are the Minkowski sum of the force-controlled contacts' shares, whose
  /// count is the product of their vertex counts: a few force-controlled
  /// contacts with many-edged pyramids would otherwise run for hours.
  std::size_t max_generators = InputLimits{}.max_generators;
  /// Also compute the grasp and balance measures (quality.h; the CLI's
  /// analyze --quality): off by default, since GWS_L1's hull and the LPs cost
  /// more than the rest.  They use `hull` and `max_generators` too.
  bool quality = false;
  /// Called with a short description as each stage starts (e.g. to show
  /// progress on a terminal); empty = silent.  Never affects results.
  std::function<void(const std::string& stage)> progress;
  /// What to compute (default: everything).  A selection that needs neither
  /// P nor z takes the verdict-first route (measures.h): no hull, and the
  /// internal-force verdict from its LP side alone.
  Measures measures;
};

struct Analysis {
  WrenchData data;
  std::optional<Polyhedron> polyhedron;      ///< absent in matrix mode without W
  std::optional<StabilityResult> stability;  ///< absent in matrix mode without W
  InternalForceResult internal_force;         ///< default-constructed when not selected
  /// What was computed (AnalyzeOptions::measures): the report prints only
  /// these, and make_certificate needs all of them.
  Measures measures;
  std::optional<QualityResult> quality;      ///< present when AnalyzeOptions::quality was set
};

/// The options whose bounds come from the input limits (--max-generators,
/// --max-facets), everything else at its default.
AnalyzeOptions analyze_options(const InputLimits& limits);

/// Build P, decide stability and internal force (and, when asked, the
/// grasp and balance measures), exactly.
/// Checks the model first (validate.h): throws InputError for an
/// inconsistent model, InternalError (a std::logic_error) only on an
/// internal invariant failure.
Analysis analyze(const Model& model, const AnalyzeOptions& options = {});

}  // namespace wrenchcert
