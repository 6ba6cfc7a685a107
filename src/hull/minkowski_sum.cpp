#include "hull/minkowski_sum.h"

#include "wrenchcert/error.h"

#include <set>

namespace wrenchcert::internal {

MinkowskiSum minkowski_sum_hull(const std::vector<std::vector<RVec>>& summands, int n, std::size_t max_points,
                                const HullOptions& options) {
  MinkowskiSum out;
  std::vector<RVec> current{RVec(static_cast<std::size_t>(n))};  // the empty sum: {0}
  std::optional<Polyhedron> last;
  for (std::size_t i = 0; i < summands.size(); ++i) {
    const auto& s = summands[i];
    if (s.empty()) internal_error("minkowski_sum_hull", "an empty summand");
    if (current.size() > max_points / s.size() || current.size() * s.size() > max_points) {
      out.needed_points = current.size() * s.size();
      out.summed = i;
      return out;
    }
    std::set<RVec> sums;
    for (const auto& p : current)
      for (const auto& q : s) sums.insert(p + q);
    std::vector<Generator> gens;
    gens.reserve(sums.size());
    for (const auto& w : sums) gens.push_back({true, w, {}});
    last = build_polyhedron_from_generators(n, gens, options);
    if (!last->lineality.empty() || !last->bounded) internal_error("minkowski_sum_hull", "a sum of polytopes is unbounded");
    current.clear();
    for (int v : last->vertices) current.push_back(last->generators[static_cast<std::size_t>(v)].w);
    if (current.empty() && last->dimension == 0) current.push_back(last->generators.front().w);  // a single point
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
