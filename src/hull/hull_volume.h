// The exact volume of a convex polytope (internal; docs/theory.md#gws-volume),
// two ways: from an exact CGAL triangulation of its points
// (CGAL::Triangulation, Epeck_d), the sum of |det| / n! over the full cells;
// and from its exact facets, by pulling every facet to one vertex.  Every
// determinant is an exact integer (fraction-free elimination after scaling
// the points by their common denominator).  CGAL stays in the .cpp.
#pragma once

#include "wrenchcert/polyhedron.h"

#include <vector>

namespace wrenchcert::internal {

/// vol_n(conv(points)) for points of length n >= 1.  0 when the points do
/// not affinely span R^n (a lower-dimensional hull has no n-volume) or when
/// there are none.
Rational convex_hull_volume(const std::vector<RVec>& points, int n);

/// vol_n(P) of a bounded polytope from its exact facets a.x <= b (P as
/// build_polyhedron_from_generators returns it): with a vertex v0,
///   vol(P) = sum over facets F of vol(conv(v0 u F))
///          = (1/n) sum_F (b_F - a_F . v0) / |a_F,k| * vol_{n-1}(F projected along e_k),
/// k a coordinate with a_F,k != 0 (dropping it maps aff F onto R^(n-1)
/// affinely).  A facet with n tight points is a simplex, a determinant;
/// the others are triangulated (convex_hull_volume in dimension n - 1).
/// 0 for a lower-dimensional P.  Throws InternalError for an unbounded P.
Rational polytope_volume(const Polyhedron& P);

}  // namespace wrenchcert::internal
