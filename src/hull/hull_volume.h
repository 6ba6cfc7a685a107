// The exact volume of a convex polytope given by points (internal;
// docs/theory.md#gws-volume): an exact CGAL triangulation of the points
// (CGAL::Triangulation, Epeck_d) and the sum of |det| / n! over its full
// cells, each determinant an exact integer (fraction-free elimination after
// scaling every point by the common denominator).  CGAL stays in the .cpp.
#pragma once

#include "wrenchcert/rational.h"

#include <vector>

namespace wrenchcert::internal {

/// vol_n(conv(points)) for points of length n >= 1.  0 when the points do
/// not affinely span R^n (a lower-dimensional hull has no n-volume) or when
/// there are none.
Rational convex_hull_volume(const std::vector<RVec>& points, int n);

}  // namespace wrenchcert::internal
