#include "wrenchcert/analyze.h"

namespace wrenchcert {

const char* version() { return "0.1.0"; }

Analysis analyze(const Model& model, const AnalyzeOptions& options) {
  Analysis a;
  a.data = wrench_data(model);
  if (a.data.has_stability) {
    a.polyhedron = build_polyhedron(a.data, options.hull);
    a.stability = analyze_stability(model, a.data, *a.polyhedron, options.stability);
  }
  a.internal_force = judge_internal_force(model, a.data);
  return a;
}

}  // namespace wrenchcert
