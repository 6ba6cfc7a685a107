// CGAL translation unit: the dD triangulation templates live here only.
#define CGAL_USE_GMPXX 1
#include "wrenchcert/polyhedron.h"

#include "hull/exact_lp.h"
#include "hull/filtered_hull.h"
#include "hull/float_guidance.h"

#include <CGAL/gmpxx.h>
#include <CGAL/Epeck_d.h>
#include <CGAL/Triangulation.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <CGAL/Spatial_sort_traits_adapter_d.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <functional>
#include <unordered_map>
#include <map>
#include <numeric>
#include <stdexcept>

namespace wrenchcert {

// Implementation file: the internal helpers of the lower layers by name.
using namespace internal;
namespace {

// Exact predicates (interval filter first) and exact constructions, any dimension.
using Kernel = CGAL::Epeck_d<CGAL::Dynamic_dimension_tag>;
using TVertex = CGAL::Triangulation_vertex<Kernel>;
using TCell = CGAL::Triangulation_full_cell<Kernel>;
using TDS = CGAL::Triangulation_data_structure<CGAL::Dynamic_dimension_tag, TVertex, TCell>;
using Triangulation = CGAL::Triangulation<Kernel, TDS>;
using KPoint = Kernel::Point_d;
// Exact predicates and constructions in 3-D, for planar tasks' hulls.
using Epeck3 = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh3 = CGAL::Surface_mesh<Epeck3::Point_3>;

KPoint to_point(const RVec& x) {
  std::vector<Kernel::FT> c;
  c.reserve(x.size());
  for (const auto& v : x) c.emplace_back(v);
  return KPoint(static_cast<int>(x.size()), c.begin(), c.end());
}

[[noreturn]] void invariant_failed(const std::string& what) {
  throw std::logic_error("wrenchcert internal invariant violated in build_polyhedron: " + what);
}

// All k-subsets of {0..s-1}, lexicographic, visited by f(subset).
template <class F>
void for_each_subset(std::size_t s, std::size_t k, F&& f) {
  if (k > s) return;
  std::vector<std::size_t> idx(k);
  std::iota(idx.begin(), idx.end(), 0);
  while (true) {
    f(idx);
    std::size_t i = k;
    while (i > 0 && idx[i - 1] == s - k + i - 1) --i;
    if (i == 0) return;
    ++idx[i - 1];
    for (std::size_t j = i; j < k; ++j) idx[j] = idx[j - 1] + 1;
  }
}

RMat select_columns(const RMat& a, const std::vector<std::size_t>& cols) {
  RMat r(a.rows, cols.size());
  for (std::size_t i = 0; i < a.rows; ++i)
    for (std::size_t j = 0; j < cols.size(); ++j) r(i, j) = a(i, cols[j]);
  return r;
}

void push_unique(std::vector<RVec>& list, RVec v) {
  if (std::find(list.begin(), list.end(), v) == list.end()) list.push_back(std::move(v));
}

// Lexicographic order on rational vectors, for canonical output.
bool lex_less(const RVec& a, const RVec& b) {
  return std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end());
}

// Orthogonal projection of v onto the orthogonal complement of span(rows of B), B with independent rows.
struct ComplementProjector {
  RMat b;      // k x N
  RMat gram_inv;  // (B B^T)^-1
  explicit ComplementProjector(const std::vector<RVec>& basis, std::size_t dim) {
    b = RMat(basis.size(), dim);
    for (std::size_t i = 0; i < basis.size(); ++i)
      for (std::size_t j = 0; j < dim; ++j) b(i, j) = basis[i][j];
    if (!basis.empty()) gram_inv = inverse(b * b.transposed());
  }
  RVec operator()(const RVec& v) const {
    if (b.rows == 0) return v;
    RVec coeff = gram_inv * (b * v);
    return v - (b.transposed() * coeff);
  }
};


// Indices of `pts` in Hilbert-curve order (CGAL spatial sort, exact predicates).
std::vector<std::size_t> spatial_order(const std::vector<KPoint>& pts) {
  std::vector<std::size_t> order(pts.size());
  std::iota(order.begin(), order.end(), 0);
  using Map = CGAL::Pointer_property_map<KPoint>::const_type;
  using Traits = CGAL::Spatial_sort_traits_adapter_d<Kernel, Map>;
  CGAL::spatial_sort(order.begin(), order.end(), Traits(CGAL::make_property_map(pts)));
  return order;
}

// Boundary facets of the convex hull of full-dimensional points in R^h
// (h >= 1), by an exact dD triangulation: the finite faces of the infinite
// cells are the boundary simplices; neighbours whose opposite vertex is
// coplanar (exact orientation) belong to the same facet.  Returns, per
// facet, the point indices of one boundary simplex (h affinely independent
// points spanning the facet).
std::vector<std::vector<std::size_t>> facet_simplices_dd(const std::vector<RVec>& pts, int h) {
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
  for (std::size_t i : order) {
    auto vh = hint == Triangulation::Full_cell_handle() ? tri.insert(kp[i]) : tri.insert(kp[i], hint);
    index_of.emplace(static_cast<const void*>(&*vh), i);
    hint = vh->full_cell();
  }
  if (tri.current_dimension() != h) invariant_failed("slice is not full-dimensional");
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
      if (find(ni) == find(ci)) continue;
      auto q = nb->vertex(ch->mirror_index(j));
      if (tri.is_infinite(q)) invariant_failed("neighbouring hull cell opposite vertex is infinite");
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
  }
  return out;
}

// The same for h = 3 with CGAL's 3-D convex hull (planar tasks): the hull is
// a triangulated surface; adjacent triangles whose fourth point is coplanar
// (exact orientation) belong to the same facet.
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
  if (mesh.number_of_faces() < 4) invariant_failed("3-D slice hull is not a polytope");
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

}  // namespace

std::optional<KPolyhedron> nonnegative_solutions(const RMat& A, const RVec& tau) {
  const std::size_t s = A.cols;
  KPolyhedron out;
  if (!solve(A, tau)) return std::nullopt;
  const std::size_t r = rank(A);
  // Vertices: basic solutions k_B = A_B^-1 tau on column sets of full rank r.
  if (r == 0) {
    out.vertices.push_back(RVec(s));
  } else {
    for_each_subset(s, r, [&](const std::vector<std::size_t>& cols) {
      RMat ab = select_columns(A, cols);
      if (rank(ab) != r) return;
      auto kb = solve(ab, tau);
      if (!kb) return;
      for (const auto& x : *kb)
        if (x < 0) return;
      RVec k(s);
      for (std::size_t j = 0; j < cols.size(); ++j) k[cols[j]] = (*kb)[j];
      push_unique(out.vertices, std::move(k));
    });
  }
  if (out.vertices.empty()) return std::nullopt;
  // Extreme rays of {A k = 0, k >= 0}: minimal supports S with rank(A_S) = |S|-1
  // whose null vector has one sign on all of S.
  for (std::size_t size = 1; size <= r + 1 && size <= s; ++size) {
    for_each_subset(s, size, [&](const std::vector<std::size_t>& cols) {
      RMat as = select_columns(A, cols);
      if (rank(as) != size - 1) return;
      auto ns = null_space(as);
      if (ns.size() != 1) return;
      const RVec& v = ns[0];
      int sg = 0;
      for (const auto& x : v) {
        int t = sgn(x);
        if (t == 0) return;
        if (sg == 0) sg = t;
        if (t != sg) return;
      }
      RVec k(s);
      for (std::size_t j = 0; j < cols.size(); ++j) k[cols[j]] = sg * v[j];
      push_unique(out.rays, primitive_integer(k));
    });
  }
  return out;
}

Polyhedron build_polyhedron(const WrenchData& data, const HullOptions& options) {
  Polyhedron P;
  P.n = data.n;
  const std::size_t n = static_cast<std::size_t>(data.n), N = n + 1;

  // --- V-representation -------------------------------------------------------
  std::vector<Generator> points{{true, data.q_known, {}}};
  std::vector<Generator> rays;
  for (const auto& col : data.free)
    if (!is_zero(col.wrench)) rays.push_back({false, col.wrench, {{col.contact, col.edge}}});
  for (const auto& part : data.force_controlled) {
    auto kp = nonnegative_solutions(part.A, part.tau);
    if (!kp) {
      P.empty = true;
      P.empty_contact = part.contact;
      P.dimension = -1;
      P.construction = "empty: a force-controlled contact cannot realise its torque";
      return P;
    }
    std::vector<RVec> images;
    for (const auto& v : kp->vertices) push_unique(images, part.GC * v);
    std::vector<Generator> next;
    for (const auto& p : points)
      for (std::size_t j = 0; j < images.size(); ++j) {
        RVec w = p.w + images[j];
        bool seen = false;
        for (const auto& q : next) seen = seen || q.w == w;
        if (seen) continue;
        Generator g{true, std::move(w), p.sources};
        g.sources.emplace_back(part.contact, static_cast<int>(j));
        next.push_back(std::move(g));
      }
    points = std::move(next);
    for (std::size_t j = 0; j < kp->rays.size(); ++j) {
      RVec w = part.GC * kp->rays[j];
      if (!is_zero(w)) rays.push_back({false, std::move(w), {{part.contact, -1 - static_cast<int>(j)}}});
    }
  }
  P.generators = points;
  P.generators.insert(P.generators.end(), rays.begin(), rays.end());
  P.bounded = rays.empty();
  const std::size_t G = P.generators.size();

  // Homogenised generators (w, 1) / (r, 0) of the cone C with P = {x : (x,1) in C}.
  // Each is scaled to its primitive integer multiple: the cone, and every
  // sign and tight set below, are invariant under positive scaling, and short
  // integer coordinates keep the exact arithmetic (and CGAL's filters) fast.
  std::vector<RVec> hom(G);
  for (std::size_t i = 0; i < G; ++i) {
    hom[i] = P.generators[i].w;
    hom[i].push_back(P.generators[i].is_point ? Rational(1) : Rational(0));
    hom[i] = primitive_integer(hom[i]);
  }

  // --- lineality space: rays r_i with -r_i in the cone ------------------------
  // One exact LP: maximise sum t_i, sum lambda_i r_i = 0, 0 <= t_i <= min(lambda_i, 1).
  // Because the feasible lambdas form a cone, the optimum has t_i = 1 exactly on
  // the rays that lie in the lineality space and 0 elsewhere.
  std::vector<bool> in_lineality(G, false);
  std::vector<RVec> lin_basis;  // in R^N (t = 0)
  const std::size_t R = rays.size(), first_ray = points.size();
  // Fast path: if c = sum of the rays scaled to unit 1-norm has c.r > 0 for
  // every ray (checked exactly), the recession cone is pointed, there is no
  // lineality, and (c, 1 - min_p c.p) is a slicing functional: both LPs are
  // skipped.  Otherwise the LPs decide.
  // The candidate is rounded to small integers (1024 r / |r|_1 per ray) so
  // that the slice coordinates g / (c.g) stay short.
  std::optional<RVec> c_hat;
  if (R > 0) {
    std::vector<RVec> ray_w;
    for (const auto& r : rays) ray_w.push_back(r.w);
    RVec cx = rounded_unit_sum(ray_w);
    bool pointed = true;
    for (const auto& r : rays) pointed = pointed && dot(cx, r.w) > 0;
    if (!pointed) {
      // A skewed cone can defeat the 1-norm sum: ask GLPK for a separator
      // (rounded to integers, verified exactly inside) before the exact LPs.
      if (auto y = float_guided_separator(ray_w)) {
        cx = std::move(*y);
        pointed = true;
      }
    }
    if (pointed) {
      // c_t: the smallest integer with c_x . w + c_t >= 1 at every point.
      Rational need = 1 - dot(cx, points.front().w);
      for (const auto& p : points) need = std::max(need, Rational(1 - dot(cx, p.w)));
      Integer ct;
      mpz_cdiv_q(ct.get_mpz_t(), need.get_num().get_mpz_t(), need.get_den().get_mpz_t());
      cx.push_back(Rational(ct));
      c_hat = std::move(cx);
    }
  }
  if (R > 0 && !c_hat) {
    Program lp;
    lp.variables = 2 * R;
    for (std::size_t comp = 0; comp < n; ++comp) {
      RVec row(2 * R);
      for (std::size_t i = 0; i < R; ++i) row[i] = rays[i].w[comp];
      lp.add_row(std::move(row), Relation::equal, 0);
    }
    for (std::size_t i = 0; i < R; ++i) {
      RVec row(2 * R);
      row[R + i] = 1;
      row[i] = -1;
      lp.add_row(std::move(row), Relation::less_equal, 0);
    }
    lp.objective = RVec(2 * R);
    lp.lower.assign(2 * R, Rational(0));
    lp.upper.assign(2 * R, std::nullopt);
    for (std::size_t i = 0; i < R; ++i) {
      lp.objective[R + i] = -1;
      lp.upper[R + i] = Rational(1);
    }
    ProgramSolution sol = solve_program(lp);
    if (sol.status != ProgramStatus::optimal) invariant_failed("lineality LP not optimal");
    {  // The witness, re-checked: sum lambda_i r_i = 0 with lambda_i >= 1 on every
       // indicated ray proves that each of them has its negative in the cone.
      RVec sum(n);
      for (std::size_t i = 0; i < R; ++i) {
        if (sol.x[i] < 0 || (sol.x[R + i] == 1 && sol.x[i] < 1)) invariant_failed("lineality LP witness out of bounds");
        if (sol.x[i] != 0) sum = sum + sol.x[i] * rays[i].w;
      }
      if (!is_zero(sum)) invariant_failed("lineality LP witness does not sum to zero");
    }
    RMat lin_rows;
    std::vector<RVec> lin_rays;
    for (std::size_t i = 0; i < R; ++i)
      if (sol.x[R + i] == 1) {
        in_lineality[first_ray + i] = true;
        lin_rays.push_back(hom[first_ray + i]);
      } else if (sol.x[R + i] != 0) {
        invariant_failed("lineality LP gave a fractional indicator");
      }
    if (!lin_rays.empty()) {
      RMat m = RMat::from_columns(lin_rays, N).transposed();
      auto piv = rref(m);
      for (std::size_t i = 0; i < piv.size(); ++i) lin_basis.push_back(primitive_integer(m.row(i)));
    }
  }
  for (const auto& l : lin_basis) P.lineality.push_back(RVec(l.begin(), l.end() - 1));

  // --- span of the cone and the affine hull of P --------------------------------
  RMat gen_rows = RMat::from_columns(hom, N).transposed();  // G x N
  std::vector<RVec> s_perp = null_space(gen_rows);          // basis of span(C)^perp
  const std::size_t dim_span = N - s_perp.size();
  P.dimension = static_cast<int>(dim_span) - 1;
  for (const auto& e : s_perp) {
    RVec ex(e.begin(), e.end() - 1);
    if (is_zero(ex)) invariant_failed("affine-hull equation without a wrench part");
    RVec full = primitive_integer(e);
    P.equations.push_back({RVec(full.begin(), full.end() - 1), -full.back()});
  }
  {  // canonical equations: reduced row echelon form of [a | b], primitive rows
    if (!P.equations.empty()) {
      RMat m(P.equations.size(), n + 1);
      for (std::size_t i = 0; i < P.equations.size(); ++i) {
        for (std::size_t j = 0; j < n; ++j) m(i, j) = P.equations[i].a[j];
        m(i, n) = P.equations[i].b;
      }
      rref(m);
      for (std::size_t i = 0; i < P.equations.size(); ++i) {
        RVec row = primitive_integer(m.row(i));
        P.equations[i] = {RVec(row.begin(), row.end() - 1), row.back()};
      }
    }
  }

  // --- quotient by the lineality space, chart of the pointed cone ---------------
  ComplementProjector project(lin_basis, N);
  std::vector<RVec> proj(G);
  std::vector<RVec> nonzero_rows;
  for (std::size_t i = 0; i < G; ++i) {
    if (in_lineality[i]) continue;
    proj[i] = project(hom[i]);
    if (!is_zero(proj[i])) nonzero_rows.push_back(proj[i]);
  }
  RMat chart_m = RMat::from_columns(nonzero_rows, N).transposed();
  std::vector<std::size_t> chart = rref(chart_m);  // pivot coordinates: injective on the quotient span
  const std::size_t dq = chart.size();
  if (dq != dim_span - lin_basis.size()) invariant_failed("quotient dimension mismatch");
  auto chart_of = [&](const RVec& v) {
    RVec c(dq);
    for (std::size_t k = 0; k < dq; ++k) c[k] = v[chart[k]];
    return c;
  };

  std::vector<std::size_t> active;  // generators of the pointed cone
  std::vector<RVec> coords(G);
  for (std::size_t i = 0; i < G; ++i)
    if (!in_lineality[i] && !is_zero(proj[i])) {
      active.push_back(i);
      coords[i] = chart_of(proj[i]);
    }

  P.construction = "exact hull of the homogenised cone, quotient by a " +
                   std::to_string(lin_basis.size()) + "-dimensional lineality space, sliced in dimension " +
                   std::to_string(dq == 0 ? 0 : dq - 1);
  if (dq <= 1) {
    // The quotient cone is one ray (through a point of P): P is an affine
    // subspace (point + lineality), with no facets.
    return P;
  }

  // c with c.g >= 1 for every active generator: the slicing hyperplane.
  RVec c(dq);
  {
    bool t_only = true;  // all active generators are points and t is a chart coordinate
    std::size_t t_pos = dq;
    for (std::size_t k = 0; k < dq; ++k)
      if (chart[k] == N - 1) t_pos = k;
    for (auto i : active) t_only = t_only && P.generators[i].is_point;
    if (t_only && t_pos < dq) {
      c[t_pos] = 1;  // points keep t = 1 through the projection
    } else if (c_hat) {
      // No lineality: g = sum_k g[chart[k]] row_k(rref) for g in the span, so
      // c_hat . g = sum_k g[chart[k]] (c_hat . row_k).
      for (std::size_t k = 0; k < dq; ++k) c[k] = dot(*c_hat, chart_m.row(k));
    } else {
      Program lp;
      lp.variables = dq;
      for (auto i : active) lp.add_row(coords[i], Relation::greater_equal, 1);
      lp.lower.assign(dq, std::nullopt);
      lp.upper.assign(dq, std::nullopt);
      ProgramSolution sol = solve_program(lp);
      if (sol.status != ProgramStatus::optimal) invariant_failed("quotient cone is not pointed");
      c = primitive_integer(sol.x);  // a positive multiple: still c.g > 0, shorter numbers
    }
  }
  std::size_t drop = 0;
  while (c[drop] == 0) ++drop;

  const int h = static_cast<int>(dq) - 1;  // dimension of the slice
  std::vector<RVec> slice;
  slice.reserve(active.size());
  for (auto i : active) {
    Rational scale = 1 / dot(c, coords[i]);
    RVec x;
    x.reserve(static_cast<std::size_t>(h));
    for (std::size_t k = 0; k < dq; ++k)
      if (k != drop) x.push_back(coords[i][k] * scale);
    slice.push_back(std::move(x));
  }
  // Route 1 (fast): qhull proposes the slice's facets in floating point; each
  // is accepted exactly, and completeness is proved (filtered_hull.h).
  // Route 2 (fallback, or on request): an exact CGAL hull.
  std::vector<RVec> orthogonal = lin_basis;
  for (const auto& e : s_perp) orthogonal.push_back(primitive_integer(e));
  const ConeFacetBuilder builder(hom, orthogonal);
  std::vector<ConeFacet> cone_facets;
  bool have_facets = false;
  if (options.method == HullMethod::automatic) {
    std::vector<RVec> active_coords;
    for (auto i : active) active_coords.push_back(coords[i]);
    if (auto f = filtered_cone_facets(builder, active, slice, active_coords, static_cast<int>(dq))) {
      cone_facets = std::move(*f);
      have_facets = true;
      P.construction += " (qhull candidates, each facet verified exactly, completeness proved by ridge closure)";
    }
  }
  if (!have_facets) {
    const bool use_hull3 = h == 3 && options.method != HullMethod::triangulation_dd;
    std::vector<std::vector<std::size_t>> facet_simplices =
        use_hull3 ? facet_simplices_hull3(slice) : facet_simplices_dd(slice, h);
    P.construction += use_hull3 ? " (CGAL convex_hull_3, Epeck)" : " (CGAL dD Triangulation, Epeck_d)";
    for (const auto& simplex : facet_simplices) {
      std::vector<std::size_t> on;
      for (auto v : simplex) on.push_back(active[v]);
      auto f = builder.facet_through(on);
      if (!f) invariant_failed("a CGAL hull facet is not a facet (not unique, or a generator violates it)");
      cone_facets.push_back(std::move(*f));
    }
  }

  for (auto& cf : cone_facets) {
    RVec& a = cf.a;
    std::vector<int>& tight = cf.tight;
    bool has_point = false;
    for (int t : tight) has_point = has_point || P.generators[static_cast<std::size_t>(t)].is_point;
    if (!has_point) continue;  // the face at infinity (t >= 0), not a facet of P
    RVec ax(a.begin(), a.end() - 1);
    RVec out_a = Rational(-1) * ax;  // outward: out_a . w <= a_t
    Rational out_b = a.back();
    if (!P.equations.empty()) {
      // Canonical normal: project onto the direction space of aff(P).
      std::vector<RVec> ex;
      for (const auto& e : P.equations) ex.push_back(e.a);
      // Orthogonal projection onto the complement of span(ex); ex rows are independent (rref).
      ComplementProjector pr(ex, n);
      out_a = pr(out_a);
      const Generator* on = nullptr;
      for (int t : tight)
        if (P.generators[static_cast<std::size_t>(t)].is_point) { on = &P.generators[static_cast<std::size_t>(t)]; break; }
      out_b = dot(out_a, on->w);
    }
    // Primitive integer normal; b scaled by the same positive factor.
    RVec prim = primitive_integer(out_a);
    std::size_t nz = 0;
    while (out_a[nz] == 0) ++nz;
    Rational factor = prim[nz] / out_a[nz];
    P.facets.push_back({prim, out_b * factor, std::move(tight)});
  }
  std::sort(P.facets.begin(), P.facets.end(), [](const Facet& x, const Facet& y) {
    if (x.a != y.a) return lex_less(x.a, y.a);
    return x.b < y.b;
  });
  for (std::size_t i = 1; i < P.facets.size(); ++i)
    if (P.facets[i].a == P.facets[i - 1].a) invariant_failed("two facets share a normal");

  // Vertices (pointed P): points whose tight facet normals span the quotient.
  if (lin_basis.empty()) {
    // A rank modulo a prime is a lower bound of the true rank: reaching n
    // proves a vertex; only the other points need the rational rank.
    std::vector<RVec> all_normals;
    for (const auto& f : P.facets) all_normals.push_back(f.a);
    for (const auto& e : P.equations) all_normals.push_back(e.a);
    const ModVectors normals_mod(all_normals);
    std::vector<std::vector<int>> tight_facets(points.size());
    for (std::size_t k = 0; k < P.facets.size(); ++k)
      for (int t : P.facets[k].tight)
        if (static_cast<std::size_t>(t) < points.size()) tight_facets[static_cast<std::size_t>(t)].push_back(static_cast<int>(k));
    std::vector<RVec> seen;
    for (std::size_t i = 0; i < points.size(); ++i) {
      std::vector<int> ids = tight_facets[i];
      for (std::size_t e = 0; e < P.equations.size(); ++e) ids.push_back(static_cast<int>(P.facets.size() + e));
      if (ids.empty()) {
        if (P.dimension == 0) P.vertices.push_back(static_cast<int>(i));
        continue;
      }
      bool spans = normals_mod.rank(ids) == static_cast<int>(n);
      if (!spans) {
        std::vector<RVec> normals;
        for (int k : ids) normals.push_back(all_normals[static_cast<std::size_t>(k)]);
        spans = rank(RMat::from_columns(normals, n)) == n;
      }
      if (spans && std::find(seen.begin(), seen.end(), points[i].w) == seen.end()) {
        seen.push_back(points[i].w);
        P.vertices.push_back(static_cast<int>(i));
      }
    }
  }
  return P;
}

}  // namespace wrenchcert
