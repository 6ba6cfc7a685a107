#include "hull/minkowski_sum.h"

#include "wrenchcert/error.h"

#include <set>

namespace wrenchcert::internal {

MinkowskiSum minkowski_sum_hull(const std::vector<std::vector<RVec>>& summands, int n, std::size_t max_points,
                                const HullOptions& options) {
  MinkowskiSum out;
  // The partial sum's vertices, each with its decomposition (summand, point) per summand so far.
  std::vector<Generator> current{{true, RVec(static_cast<std::size_t>(n)), {}}};  // the empty sum: {0}
  std::optional<Polyhedron> last;
  for (std::size_t i = 0; i < summands.size(); ++i) {
    const auto& s = summands[i];
    if (s.empty()) internal_error("minkowski_sum_hull", "an empty summand");
    if (current.size() > max_points / s.size() || current.size() * s.size() > max_points) {
      out.needed_points = current.size() * s.size();
      out.summed = i;
      return out;
    }
    std::set<RVec> seen;
    std::vector<Generator> gens;
    for (const auto& p : current)
      for (std::size_t j = 0; j < s.size(); ++j) {
        RVec w = p.w + s[j];
        if (!seen.insert(w).second) continue;
        Generator g{true, std::move(w), p.sources};
        g.sources.emplace_back(static_cast<int>(i), static_cast<int>(j));
        gens.push_back(std::move(g));
      }
    last = build_polyhedron_from_generators(n, gens, options);
    if (!last->lineality.empty() || !last->bounded) internal_error("minkowski_sum_hull", "a sum of polytopes is unbounded");
    current.clear();
    for (int v : last->vertices) current.push_back(last->generators[static_cast<std::size_t>(v)]);
    if (current.empty() && last->dimension == 0) current.push_back(last->generators.front());  // a single point
    if (current.empty()) internal_error("minkowski_sum_hull", "a partial sum has no vertex");
  }
  if (!last) {
    std::vector<Generator> origin{{true, RVec(static_cast<std::size_t>(n)), {}}};
    last = build_polyhedron_from_generators(n, origin, options);
  }
  out.hull = std::move(last);
  return out;
}

}  // namespace wrenchcert::internal
