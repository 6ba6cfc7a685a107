// The hull side of the internal-force test (internal): exact answers to
// "is the origin in conv(points)?" from hull computations, independent of the
// LP side (docs/theory.md#internal-force).
#pragma once

#include "wrenchcert/linalg.h"

#include <cstddef>
#include <vector>

namespace wrenchcert::internal {

/// Exact sign-only predicate: is the origin in the convex hull of `points`
/// (each of length n)?  CGAL triangulation of the points in their affine hull
/// and an exact point location (the internal-force hull method).
/// `first` (indices into points) only orders the work: the triangulation of
/// those points alone is tried first, and when it already contains the
/// origin the answer is yes (conv of a subset lies in conv of all); otherwise,
/// or when `first` is empty, all points are triangulated.  The triangulation
/// may hold at most point_location_cell_budget(max_facets, d) cells in its
/// current dimension d (hull_limits.h); past that it throws
/// internal_force_hull_limit_exceeded.
bool origin_in_convex_hull(const std::vector<RVec>& points, int n,
                           std::size_t max_facets = static_cast<std::size_t>(-1),
                           const std::vector<std::size_t>& first = {});

/// Hull-side proof that the origin is *not* in conv(points): facets of
/// cone(points), proposed by qhull on the slice y.x = 1 and each verified
/// exactly (a.p >= 0 for every point), whose normals span R^n, so that the
/// cone is pointed.  y only places the slice: it must have y.p > 0 for every
/// point (checked).  Returns false when no such proof is found (then ask
/// origin_in_convex_hull), also when qhull passes qhull_limits(max_facets);
/// true is a proof.
bool origin_outside_hull_by_facets(const std::vector<RVec>& points, const RVec& y, int n,
                                   std::size_t max_facets = static_cast<std::size_t>(-1));

}  // namespace wrenchcert::internal
