#include "wrenchcert/analyze.h"

#include "analysis/verdict_route.h"
#include "wrenchcert/validate.h"

#include <algorithm>
#include <set>
#include <string>

namespace wrenchcert {

namespace {

// P's generator count, bounded before any of them is built: the product of
// the force-controlled shares' distinct vertex images (each found exactly,
// by basic solutions of a pyramid-sized system) plus the rays.  Stops early, naming
// the option that bounds it.
void check_generator_count(const Model& model, const WrenchData& data, std::size_t max_generators) {
  std::size_t points = 1, rays = data.free.size();
  for (const auto& part : data.force_controlled) {
    auto k = nonnegative_solutions(part.A, part.tau);
    if (!k) return;  // P is empty: nothing to build
    rays += k->rays.size();
    // Distinct images GC v, as build_polyhedron keeps them (a commanded
    // force has one image however many vertices its k-polytope has).
    std::set<RVec> images;
    for (const auto& x : k->vertices) images.insert(part.GC * x);
    const std::size_t v = std::max<std::size_t>(images.size(), 1);
    if (points > max_generators / v) {
      const std::string where =
          part.contact >= 0 ? model.contacts[static_cast<std::size_t>(part.contact)].json_path : std::string();
      throw InputError(model.source, where,
                       "P would have more than " + std::to_string(max_generators) +
                           " generators: the force-controlled contacts' shares multiply (this one has " +
                           std::to_string(v) + " vertices); use fewer pyramid edges or raise --max-generators");
    }
    points *= v;
  }
  if (points + rays > max_generators)
    throw InputError(model.source, "/contacts",
                     "P would have " + std::to_string(points + rays) + " generators, more than " +
                         std::to_string(max_generators) + " (--max-generators)");
}

}  // namespace

AnalyzeOptions analyze_options(const InputLimits& limits) {
  AnalyzeOptions options;
  options.max_generators = limits.max_generators;
  options.hull.max_facets = limits.max_facets;
  return options;
}

Analysis analyze(const Model& model, const AnalyzeOptions& options) {
  auto stage = [&](const std::string& s) {
    if (options.progress) options.progress(s);
  };
  // A model built in code gets the checks a case file gets from parse_case;
  // wrench_data and the hull index its vectors without bounds checks.
  validate(model);
  Analysis a;
  const Measures& m = options.measures;
  a.measures = m;
  a.data = wrench_data(model);
  if (a.data.has_stability && m.needs_hull()) {
    stage("building the exact polyhedron P (" + std::to_string(a.data.free.size()) + " free columns, " +
          std::to_string(a.data.force_controlled.size()) + " force-controlled contacts)");
    check_generator_count(model, a.data, options.max_generators);
    try {
      a.polyhedron = build_polyhedron(a.data, options.hull);
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;
      // The hull's work bound (--max-facets), named with the case.
      throw InputError(model.source, model.matrix_mode ? "/matrix/W" : "/contacts", e.expected());
    }
    if (m.stability()) {
      stage("stability measure over " + std::to_string(a.polyhedron->facets.size()) + " facets");
      a.stability = analyze_stability(model, a.data, *a.polyhedron);
    }
  } else if (a.data.has_stability && m.stability()) {
    stage("verdict and z1 by exact LPs (verdict-first route, no hull)");
    a.stability = internal::stability_by_lps(model, a.data, m.z1);
  }
  if (m.internal_force) {
    stage("internal force (" + std::to_string(a.data.w0.size()) + " columns of W0)");
    try {
      a.internal_force = m.needs_hull()
                             ? judge_internal_force(model, a.data, a.polyhedron ? &*a.polyhedron : nullptr, options.hull)
                             : judge_internal_force_lp(model, a.data);
    } catch (const InputError& e) {
      if (!e.file().empty()) throw;
      // The hull side's work bound (--max-facets), named with the case's W0.
      throw InputError(model.source, model.matrix_mode ? "/matrix/W0" : "/contacts", e.expected());
    }
  }
  if (options.quality) {
    stage("grasp and balance measures (GWS hulls, generator margin, support region)");
    QualityOptions qo;
    qo.hull = options.hull;
    qo.max_generators = options.max_generators;
    a.quality = analyze_quality(model, a.data, qo, a.polyhedron ? &*a.polyhedron : nullptr);
  }
  stage("done");
  return a;
}

}  // namespace wrenchcert
