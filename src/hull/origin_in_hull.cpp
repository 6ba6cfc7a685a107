// CGAL translation unit for the hull-side internal-force method
// (docs/theory.md#internal-force): is the origin in conv(points)?
#include "hull/origin_in_hull.h"

#include "hull/cgal_triangulation.h"
#include "hull/filtered_hull.h"
#include "hull/hull_limits.h"

#include <algorithm>

namespace wrenchcert::internal {

using namespace cgal_dd;

namespace {

// Is the origin in conv(points[ids])?  The triangulation is built one point
// at a time (along a Hilbert curve, each walk starting at the last vertex)
// so that its size can be watched: a triangulation's cells, unlike the
// facets, are not bounded by anything the user sees (n points on a 4-D
// moment curve give about n^2 cells).  The bound is point_location_cell_budget
// in the triangulation's current dimension (hull_limits.h).
bool origin_in_hull_of(const std::vector<RVec>& points, const std::vector<std::size_t>& ids, int n,
                       std::size_t max_facets) {
  if (ids.empty()) return false;
  Triangulation tri(n);
  std::vector<KPoint> kp;
  kp.reserve(ids.size());
  for (auto i : ids) kp.push_back(to_point(points[i]));
  Triangulation::Full_cell_handle hint;
  std::size_t left = kp.size();
  for (std::size_t i : spatial_order(kp)) {
    const std::size_t before = tri.number_of_full_cells();
    auto vh = hint == Triangulation::Full_cell_handle() ? tri.insert(kp[i]) : tri.insert(kp[i], hint);
    hint = vh->full_cell();
    --left;
    // As in facet_simplices_dd: stop also when the next insertion, growing
    // as much as this one did, would pass the limit.
    const std::size_t cell_limit = point_location_cell_budget(max_facets, std::max(tri.current_dimension(), 1));
    const std::size_t now = tri.number_of_full_cells();
    const std::size_t grew = now > before ? now - before : 0;
    if (now > cell_limit || (left > 0 && grew > cell_limit - now)) internal_force_hull_limit_exceeded(max_facets);
  }
  Triangulation::Locate_type lt;
  Triangulation::Face f(tri.maximal_dimension());
  Triangulation::Facet ft;
  tri.locate(to_point(RVec(static_cast<std::size_t>(n))), lt, f, ft);
  return lt != Triangulation::OUTSIDE_CONVEX_HULL && lt != Triangulation::OUTSIDE_AFFINE_HULL;
}

}  // namespace

bool origin_in_convex_hull(const std::vector<RVec>& points, int n, std::size_t max_facets,
                           const std::vector<std::size_t>& first) {
  if (points.empty()) return false;
  // (A filtered facet route, as in build_polyhedron, was measured slower
  // here: conv(W0) has thousands of facets, the triangulation is cheaper.)
  std::vector<std::size_t> some;
  for (auto i : first)
    if (i < points.size()) some.push_back(i);
  if (!some.empty() && origin_in_hull_of(points, some, n, max_facets)) return true;
  std::vector<std::size_t> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  return origin_in_hull_of(points, all, n, max_facets);
}

bool origin_outside_hull_by_facets(const std::vector<RVec>& points, const RVec& y, int n, std::size_t max_facets) {
  const std::size_t un = static_cast<std::size_t>(n);
  if (n < 3 || points.empty() || y.size() != un) return false;
  std::size_t drop = 0;
  while (drop < un && y[drop] == 0) ++drop;
  if (drop == un) return false;
  std::vector<RVec> gens;
  std::vector<std::vector<double>> slice;
  for (const auto& p : points) {
    Rational yp = dot(y, p);
    if (yp <= 0) return false;
    gens.push_back(primitive_integer(p));
    std::vector<double> x;
    for (std::size_t k = 0; k < un; ++k)
      if (k != drop) x.push_back(to_double(p[k] / yp));
    slice.push_back(std::move(x));
  }
  // Facet normals spanning R^n need a full-dimensional cone.  A flat one (the
  // points' rank modulo p, at most their rank, below n) would only make qhull
  // fail on a singular input, after printing its help text: a tenth of a
  // two-contact grasp's whole analysis.
  if (ModVectors(gens).rank() < n) return false;
  auto proposals = float_hull_candidates(slice, QhullProposal::merged, qhull_limits(max_facets, n - 1));
  if (!proposals) return false;  // qhull failed or passed its limits: no proof this way
  const ConeFacetBuilder builder(gens, {});
  ModVectors normals({});
  for (const auto& on : *proposals) {
    auto f = builder.facet_through(on);
    if (!f) continue;  // not a facet: simply not used
    normals.add(f->a);
    if (normals.v.size() >= un && normals.rank() == n) return true;  // a lower bound: n proves the span
  }
  return false;
}

}  // namespace wrenchcert::internal
