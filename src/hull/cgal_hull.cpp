// CGAL translation unit: the dD triangulation and 3-D hull templates live here only.
#include "hull/cgal_hull.h"
#include "hull/cgal_triangulation.h"
#include "hull/hull_limits.h"

#include "wrenchcert/error.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>

#include <map>
#include <numeric>
#include <unordered_map>

namespace wrenchcert::internal {

namespace {

using namespace cgal_dd;
// Exact predicates and constructions in 3-D, for planar tasks' hulls.
using Epeck3 = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh3 = CGAL::Surface_mesh<Epeck3::Point_3>;

}  // namespace

// The finite faces of the infinite cells are the boundary simplices;
// neighbours whose opposite vertex is coplanar (exact orientation) belong to
// the same facet.
std::vector<std::vector<std::size_t>> facet_simplices_dd(const std::vector<RVec>& pts, int h, std::size_t max_facets) {
  // The exact work per cell grows with h and with the coordinates' length
  // (the fallback runs on near-degenerate inputs, where the interval filter
  // fails and each orientation test is exact): hull_limits.h.
  std::size_t bits = 0;
  for (const auto& p : pts)
    for (const auto& v : p)
      bits = std::max(bits, mpz_sizeinbase(v.get_num_mpz_t(), 2) + mpz_sizeinbase(v.get_den_mpz_t(), 2));
  const std::size_t cell_limit = triangulation_cell_limit(max_facets, h, bits);
  // Too few cells even for a start (in high dimension each costs h^3 exact
  // operations): refuse before the first insertion.
  if (cell_limit < 4 * static_cast<std::size_t>(h + 1)) facet_limit_exceeded(max_facets);
  Triangulation tri(h);
  std::unordered_map<const void*, std::size_t> index_of;  // first point at each vertex
  std::vector<KPoint> kp;
  kp.reserve(pts.size());
  for (const auto& p : pts) kp.push_back(to_point(p));
  // Insert along a Hilbert curve, each time starting the walk from the last
  // vertex: point location stays short (what Triangulation::insert(range)
  // does, but we must keep the point -> generator correspondence).
  std::vector<std::size_t> order = spatial_order(kp);
  Triangulation::Full_cell_handle hint;
  std::size_t left = order.size();
  for (std::size_t i : order) {
    const std::size_t before = tri.number_of_full_cells();
    auto vh = hint == Triangulation::Full_cell_handle() ? tri.insert(kp[i]) : tri.insert(kp[i], hint);
    index_of.emplace(static_cast<const void*>(&*vh), i);
    hint = vh->full_cell();
    --left;
    // One insertion can add thousands of cells in high dimension: stop also
    // when the next one, growing as much as this one did, would pass the limit.
    const std::size_t now = tri.number_of_full_cells();
    const std::size_t grew = now > before ? now - before : 0;
    if (now > cell_limit || (left > 0 && grew > cell_limit - now)) facet_limit_exceeded(max_facets);
  }
  if (tri.current_dimension() != h) internal_error("facet_simplices_dd", "the slice is not full-dimensional");
  std::map<const void*, std::size_t> id;
  std::vector<Triangulation::Full_cell_handle> cells;
  for (auto it = tri.full_cells_begin(); it != tri.full_cells_end(); ++it)
    if (tri.is_infinite(it)) {
      id[static_cast<const void*>(&*it)] = cells.size();
      cells.push_back(it);
    }
  std::vector<std::size_t> parent(cells.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  auto orientation = tri.geom_traits().orientation_d_object();
  for (std::size_t ci = 0; ci < cells.size(); ++ci) {
    auto ch = cells[ci];
    int inf_index = -1;
    std::vector<KPoint> simplex;
    for (int j = 0; j <= h; ++j) {
      if (tri.is_infinite(ch->vertex(j))) inf_index = j;
      else simplex.push_back(ch->vertex(j)->point());
    }
    for (int j = 0; j <= h; ++j) {
      if (j == inf_index) continue;
      auto nb = ch->neighbor(j);
      std::size_t ni = id.at(static_cast<const void*>(&*nb));
      // Each ridge once: the test is symmetric (both cells' points with the
      // other's opposite vertex are the same h + 1 points), and on a
      // simplicial hull no pair merges, so testing both ways doubled the cost.
      if (ni < ci || find(ni) == find(ci)) continue;
      auto q = nb->vertex(ch->mirror_index(j));
      if (tri.is_infinite(q)) internal_error("facet_simplices_dd", "a neighbouring hull cell's opposite vertex is infinite");
      std::vector<KPoint> pts4 = simplex;
      pts4.push_back(q->point());
      if (orientation(pts4.begin(), pts4.end()) == CGAL::ZERO) parent[find(ni)] = find(ci);
    }
  }
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t ci = 0; ci < cells.size(); ++ci) {
    if (find(ci) != ci) continue;
    std::vector<std::size_t> simplex;
    for (int j = 0; j <= h; ++j)
      if (!tri.is_infinite(cells[ci]->vertex(j))) simplex.push_back(index_of.at(static_cast<const void*>(&*cells[ci]->vertex(j))));
    out.push_back(std::move(simplex));
    if (out.size() > max_facets) facet_limit_exceeded(max_facets);
  }
  return out;
}

// Planar tasks: the hull is a triangulated surface; adjacent triangles whose
// fourth point is coplanar (exact orientation) belong to the same facet.
std::vector<std::vector<std::size_t>> facet_simplices_hull3(const std::vector<RVec>& pts) {
  using P3 = Epeck3::Point_3;
  std::vector<P3> points;
  std::map<P3, std::size_t> index_of;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    P3 p{Epeck3::FT(pts[i][0]), Epeck3::FT(pts[i][1]), Epeck3::FT(pts[i][2])};
    if (index_of.emplace(p, i).second) points.push_back(p);
  }
  Mesh3 mesh;
  CGAL::convex_hull_3(points.begin(), points.end(), mesh);
  if (mesh.number_of_faces() < 4) internal_error("facet_simplices_hull3", "the 3-D slice hull is not a polytope");
  std::vector<Mesh3::Face_index> faces(mesh.faces().begin(), mesh.faces().end());
  std::map<Mesh3::Face_index, std::size_t> fid;
  for (std::size_t i = 0; i < faces.size(); ++i) fid[faces[i]] = i;
  std::vector<std::size_t> parent(faces.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (std::size_t i = 0; i < faces.size(); ++i) {
    auto h0 = mesh.halfedge(faces[i]);
    const P3& a = mesh.point(mesh.target(h0));
    const P3& b = mesh.point(mesh.target(mesh.next(h0)));
    const P3& c = mesh.point(mesh.target(mesh.next(mesh.next(h0))));
    for (auto he : CGAL::halfedges_around_face(h0, mesh)) {
      auto opp = mesh.opposite(he);
      auto g = mesh.face(opp);
      std::size_t gi = fid.at(g);
      if (find(gi) == find(i)) continue;
      const P3& d = mesh.point(mesh.target(mesh.next(opp)));  // the vertex of g off the shared edge
      if (CGAL::orientation(a, b, c, d) == CGAL::COPLANAR) parent[find(gi)] = find(i);
    }
  }
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    if (find(i) != i) continue;
    std::vector<std::size_t> tri;
    for (auto v : CGAL::vertices_around_face(mesh.halfedge(faces[i]), mesh)) tri.push_back(index_of.at(mesh.point(v)));
    out.push_back(std::move(tri));
  }
  return out;
}

}  // namespace wrenchcert::internal
