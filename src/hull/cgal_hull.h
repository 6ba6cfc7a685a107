// Exact CGAL hulls of the slice of the pointed cone in build_polyhedron
// (docs/theory.md#hull): the fallback route when the qhull candidates do not
// verify, and the route HullMethod::cgal / triangulation_dd ask for.  Both
// answer which input points span each facet; build_polyhedron then gets each
// facet's exact hyperplane from those points.  CGAL stays inside cgal_hull.cpp.
#pragma once

#include "wrenchcert/rational.h"

#include <cstddef>
#include <vector>

namespace wrenchcert::internal {

/// Boundary facets of the convex hull of full-dimensional points in R^h
/// (h >= 1), by an exact dD triangulation (CGAL::Triangulation, Epeck_d):
/// per facet, the point indices of one boundary simplex (h affinely
/// independent points spanning the facet).  Throws InternalError if the
/// points are not full-dimensional; stops (facet_limit_exceeded,
/// hull_limits.h) once the triangulation holds more than
/// triangulation_cell_budget(max_facets, h) cells or the hull more than
/// max_facets facets.
std::vector<std::vector<std::size_t>> facet_simplices_dd(const std::vector<RVec>& pts, int h,
                                                         std::size_t max_facets = static_cast<std::size_t>(-1));

/// The same for h = 3 by CGAL::convex_hull_3 (Epeck): per facet, the point
/// indices of one triangle spanning it.
std::vector<std::vector<std::size_t>> facet_simplices_hull3(const std::vector<RVec>& pts);

}  // namespace wrenchcert::internal
