// The exact Minkowski sum of polytopes given by points (internal;
// docs/theory.md#gws-linf): S_1 + ... + S_k with S_i = conv(summands[i]),
// summed one at a time.  conv(A) + conv(B) = conv(vert A + vert B), so after
// each step only the partial sum's vertices (exact, from build_polyhedron's
// hull) are carried on; the number of points handed to one hull is bounded.
#pragma once

#include "wrenchcert/polyhedron.h"

#include <optional>
#include <vector>

namespace wrenchcert::internal {

struct MinkowskiSum {
  /// The sum as an exact polytope, or nullopt when a step would exceed the
  /// bound.  Its generators are the distinct sums of the last step, each
  /// with its decomposition as `sources`: one (summand index, point index)
  /// per summand, so that generator = sum of summands[i][point].
  std::optional<Polyhedron> hull;
  std::size_t needed_points = 0;  ///< bound exceeded: the point count that step needed
  std::size_t summed = 0;         ///< bound exceeded: how many summands had been added before it
};

/// Precondition: every point has length n >= 1, every summand at least one
/// point.  No summand gives the single point 0.  A step needs (vertices of
/// the partial sum) x (points of the next summand) points; above
/// `max_points` the sum stops there (MinkowskiSum::hull empty).
MinkowskiSum minkowski_sum_hull(const std::vector<std::vector<RVec>>& summands, int n, std::size_t max_points,
                                const HullOptions& options = {});

}  // namespace wrenchcert::internal
