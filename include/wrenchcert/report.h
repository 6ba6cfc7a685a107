// Presenting an analysis: JSON for machines, text for people.  Both are
// deterministic functions of (model, analysis): same input, same bytes.
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/exact_json.h"  // exact_vector, formerly declared here

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace wrenchcert {

struct ReportOptions {
  int digits = 17;  ///< significant digits of decimals (>= 15 recommended)
};

/// Exact values are rational strings ("p/q"); decimals are rounded from them.
nlohmann::json to_json(const Model& model, const Analysis& analysis, const ReportOptions& options = {});
std::string to_text(const Model& model, const Analysis& analysis, const ReportOptions& options = {});

/// The words for what results record as enums: the JSON fields
/// "polyhedron.construction", "z.note" / "z1.note" and
/// "internal_force.methods.hull_method" and the text report use these, and
/// so does every other output that names a route or a basis.
std::string construction_text(const HullConstruction& construction);
const char* measure_note(MeasureBasis basis);
const char* hull_method_text(InternalForceHullMethod method);
/// How a grasp wrench space's epsilon was obtained ("quality.epsilon_l1.note").
const char* epsilon_note(EpsilonBasis basis);

/// An epsilon as a SignedMeasure (sign, squared, value; basis not_computed:
/// epsilon_note words its basis), for the helpers that print measures.
SignedMeasure epsilon_measure(const GwsEpsilon& e);
/// The generator margin's exact text: "p/q", "inf" or "infeasible".
std::string generator_margin_exact(const GeneratorMargin& g);

/// A measure as decimal text: "inf", "unavailable" (no exact square), or
/// sign * sqrt(squared) rounded to `significant` digits from the exact square.
std::string measure_decimal(const SignedMeasure& m, int significant = 17);

/// The weakest direction of z as a unit twist in the inertia metric
/// (model.inertia), `significant` digits per component; empty when the
/// result has no weakest direction.
std::vector<std::string> weakest_direction_decimals(const Model& model, const StabilityResult& s, int significant = 17);

}  // namespace wrenchcert
