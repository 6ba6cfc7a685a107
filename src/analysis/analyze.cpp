#include "wrenchcert/analyze.h"

#include "wrenchcert/validate.h"

namespace wrenchcert {

Analysis analyze(const Model& model, const AnalyzeOptions& options) {
  auto stage = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  // A model built in code gets the checks a case file gets from parse_case;
  // wrench_data and the hull index its vectors without bounds checks.
  validate(model);
  Analysis a;
  a.data = wrench_data(model);
  if (a.data.has_stability) {
    stage("building the exact polyhedron P (" + std::to_string(a.data.free.size()) + " free columns, " +
          std::to_string(a.data.force_controlled.size()) + " force-controlled contacts)");
    a.polyhedron = build_polyhedron(a.data, options.hull);
    stage("stability measure over " + std::to_string(a.polyhedron->facets.size()) + " facets");
    a.stability = analyze_stability(model, a.data, *a.polyhedron);
  }
  stage("internal force (" + std::to_string(a.data.w0.size()) + " columns of W0)");
  a.internal_force = judge_internal_force(model, a.data, a.polyhedron ? &*a.polyhedron : nullptr);
  stage("done");
  return a;
}

}  // namespace wrenchcert
