// CGAL translation unit for the hull-side internal-force method
// (docs/theory.md#internal-force): is the origin in conv(points)?
#include "hull/origin_in_hull.h"

#include "hull/cgal_triangulation.h"
#include "hull/filtered_hull.h"

namespace wrenchcert::internal {

using namespace cgal_dd;

bool origin_in_convex_hull(const std::vector<RVec>& points, int n) {
  if (points.empty()) return false;
  // (A filtered facet route, as in build_polyhedron, was measured slower
  // here: conv(W0) has thousands of facets, the triangulation is cheaper.)
  Triangulation tri(n);
  std::vector<KPoint> kp;
  for (const auto& p : points) kp.push_back(to_point(p));
  tri.insert(kp.begin(), kp.end());  // spatially sorted by CGAL
  Triangulation::Locate_type lt;
  Triangulation::Face f(tri.maximal_dimension());
  Triangulation::Facet ft;
  tri.locate(to_point(RVec(static_cast<std::size_t>(n))), lt, f, ft);
  return lt != Triangulation::OUTSIDE_CONVEX_HULL && lt != Triangulation::OUTSIDE_AFFINE_HULL;
}

bool origin_outside_hull_by_facets(const std::vector<RVec>& points, const RVec& y, int n) {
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
  auto proposals = float_hull_candidates(slice);
  if (!proposals) return false;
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
