#include "wrenchcert/polyhedron.h"

#include "hull/cgal_hull.h"
#include "hull/exact_lp.h"
#include "hull/filtered_hull.h"
#include "hull/hull_limits.h"
#include "hull/float_guidance.h"
#include "hull/lineality.h"
#include "wrenchcert/error.h"

#include <algorithm>
#include <map>
#include <optional>
#include <numeric>
#include <stdexcept>

namespace wrenchcert {

// Implementation file: the internal helpers of the lower layers by name.
using namespace internal;
namespace {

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
// ---------------------------------------------------------------------------
// build_polyhedron's stages, in the order it runs them (docs/theory.md#hull).

// Stage 1, V-representation: the Minkowski sum of q_known, the
// force-controlled parts' vertex images and the free columns (as rays).
struct VRepresentation {
  std::vector<Generator> points, rays;
  /// Set when a force-controlled contact cannot realise its torque: P is empty.
  std::optional<int> infeasible_contact;
};

VRepresentation minkowski_generators(const WrenchData& data) {
  VRepresentation v;
  v.points = {{true, data.q_known, {}}};
  for (const auto& col : data.free)
    if (!is_zero(col.wrench)) v.rays.push_back({false, col.wrench, {{col.contact, col.edge}}});
  for (const auto& part : data.force_controlled) {
    auto kp = nonnegative_solutions(part.A, part.tau);
    if (!kp) {
      v.infeasible_contact = part.contact;
      return v;
    }
    std::vector<RVec> images;
    for (const auto& x : kp->vertices) push_unique(images, part.GC * x);
    std::vector<Generator> next;
    for (const auto& p : v.points)
      for (std::size_t j = 0; j < images.size(); ++j) {
        RVec w = p.w + images[j];
        bool seen = false;
        for (const auto& q : next) seen = seen || q.w == w;
        if (seen) continue;
        Generator g{true, std::move(w), p.sources};
        g.sources.emplace_back(part.contact, static_cast<int>(j));
        next.push_back(std::move(g));
      }
    v.points = std::move(next);
    for (std::size_t j = 0; j < kp->rays.size(); ++j) {
      RVec w = part.GC * kp->rays[j];
      if (!is_zero(w)) v.rays.push_back({false, std::move(w), {{part.contact, -1 - static_cast<int>(j)}}});
    }
  }
  return v;
}

// Stage 2, homogenised generators (w, 1) / (r, 0) of the cone C with
// P = {x : (x,1) in C}.  Each is scaled to its primitive integer multiple:
// the cone, and every sign and tight set below, are invariant under positive
// scaling, and short integer coordinates keep the exact arithmetic (and
// CGAL's filters) fast.
std::vector<RVec> homogenised(const std::vector<Generator>& generators) {
  std::vector<RVec> hom(generators.size());
  for (std::size_t i = 0; i < generators.size(); ++i) {
    hom[i] = generators[i].w;
    hom[i].push_back(generators[i].is_point ? Rational(1) : Rational(0));
    hom[i] = primitive_integer(hom[i]);
  }
  return hom;
}

// Stage 3, fast path past the lineality LP: if c = sum of the rays scaled to
// unit 1-norm (perceptron-corrected when it misses) has c.r > 0 for every ray (checked exactly), the recession
// cone is pointed, there is no lineality, and (c, 1 - min_p c.p) is a
// slicing functional.  The candidate is rounded to small integers
// (1024 r / |r|_1 per ray) so that the slice coordinates g / (c.g) stay
// short.  nullopt: not proved pointed (no rays, or no separator found).
std::optional<RVec> pointed_slicing_candidate(const VRepresentation& v, bool ask_glpk) {
  if (v.rays.empty()) return std::nullopt;
  std::vector<RVec> ray_w;
  for (const auto& r : v.rays) ray_w.push_back(r.w);
  RVec cx = rounded_separator_candidate(ray_w, separator_correction_budget(ray_w.size()));
  bool pointed = true;
  for (const auto& r : v.rays) pointed = pointed && dot(cx, r.w) > 0;
  if (!pointed && ask_glpk) {
    // A skewed cone can defeat the 1-norm sum: ask GLPK for a separator
    // (rounded to integers, verified exactly inside) before the exact LPs.
    if (auto y = float_guided_separator(ray_w)) {
      cx = std::move(*y);
      pointed = true;
    }
  }
  if (!pointed) return std::nullopt;
  // c_t: the smallest integer with c_x . w + c_t >= 1 at every point.
  Rational need = 1 - dot(cx, v.points.front().w);
  for (const auto& p : v.points) need = std::max(need, Rational(1 - dot(cx, p.w)));
  Integer ct;
  mpz_cdiv_q(ct.get_mpz_t(), need.get_num().get_mpz_t(), need.get_den().get_mpz_t());
  cx.push_back(Rational(ct));
  return cx;
}

// Stage 4, lineality space: the rays r_i with -r_i in the cone.
struct Lineality {
  std::vector<bool> in_lineality;  ///< per generator
  std::vector<RVec> basis;         ///< primitive integer, in R^N (t = 0)
};

// One exact LP: maximise sum t_i, sum lambda_i r_i = 0, 0 <= t_i <= min(lambda_i, 1).
// Because the feasible lambdas form a cone, the optimum has t_i = 1 exactly on
// the rays that lie in the lineality space and 0 elsewhere.
// The lineality space of a cone whose rays span every wrench: e_1 .. e_n in
// R^N (t = 0), which is also the reduced row echelon form of those rays.
std::vector<RVec> full_lineality_basis(std::size_t N) {
  std::vector<RVec> basis;
  for (std::size_t k = 0; k + 1 < N; ++k) {
    RVec e(N);
    e[k] = 1;
    basis.push_back(std::move(e));
  }
  return basis;
}

// The basis of the lineality space spanned by the indicated rays.
void lineality_basis(Lineality& lin, const std::vector<RVec>& hom, std::size_t N) {
  std::vector<RVec> lin_rays;
  for (std::size_t i = 0; i < hom.size(); ++i)
    if (lin.in_lineality[i]) lin_rays.push_back(hom[i]);
  if (lin_rays.empty()) return;
  // Rays of full rank n modulo a prime span every wrench (t = 0): the reduced
  // row echelon basis is then e_1 .. e_n, without an elimination over every
  // ray, which long-digit rays make expensive (force-closure grasps).
  if (ModVectors(lin_rays).rank() == static_cast<int>(N) - 1) {
    lin.basis = full_lineality_basis(N);
    return;
  }
  RMat m = RMat::from_columns(lin_rays, N).transposed();
  auto piv = rref(m);
  for (std::size_t i = 0; i < piv.size(); ++i) lin.basis.push_back(primitive_integer(m.row(i)));
}

// The rays scaled by powers of two: each primitive integer ray (hom's wrench
// part, t = 0) divided by 2^e, with 2^e above its largest entry.  Which rays
// lie in the lineality space is invariant under positive scaling; the
// entries stay within double range for the float proposals; and the proofs'
// sums over many rays have powers of two as denominators.  The rational
// rays from unrelated long-digit contacts would make the sum over hundreds
// of them carry the product of all their denominators.
std::vector<RVec> dyadic_rays(const std::vector<RVec>& hom, std::size_t first_ray, std::size_t n) {
  std::vector<RVec> rays;
  rays.reserve(hom.size() - first_ray);
  for (std::size_t i = first_ray; i < hom.size(); ++i) {
    std::size_t e = 0;
    for (std::size_t k = 0; k < n; ++k) e = std::max(e, mpz_sizeinbase(hom[i][k].get_num_mpz_t(), 2));
    RVec r(n);
    for (std::size_t k = 0; k < n; ++k) mpq_div_2exp(r[k].get_mpq_t(), hom[i][k].get_mpq_t(), static_cast<mp_bitcnt_t>(e));
    rays.push_back(std::move(r));
  }
  return rays;
}

// Floats propose first (hull/lineality.h: GLPK's support with an exact
// two-sided proof); the exact LP runs only when that proof does not verify.
// `ray_w`: the rays as dyadic_rays gives them.
Lineality lineality_space(const VRepresentation& v, const std::vector<RVec>& hom, const std::vector<RVec>& ray_w,
                          std::size_t n, LinealityRoute& route) {
  const std::size_t R = v.rays.size(), first_ray = v.points.size(), N = n + 1;
  Lineality lin;
  lin.in_lineality.assign(hom.size(), false);
  if (auto proof = float_guided_lineality(ray_w)) {
    for (std::size_t i = 0; i < R; ++i) lin.in_lineality[first_ray + i] = proof->in_lineality[i];
    lineality_basis(lin, hom, N);
    route = LinealityRoute::float_verified;
    return lin;
  }
  route = LinealityRoute::exact_lp;
  const std::vector<bool> S = exact_lineality_support(ray_w);
  for (std::size_t i = 0; i < R; ++i) lin.in_lineality[first_ray + i] = S[i];
  lineality_basis(lin, hom, N);
  return lin;
}

// Stage 5, span of the cone and the affine hull of P.
struct AffineHull {
  std::vector<RVec> span_perp;      ///< basis of span(C)^perp, in R^N
  std::size_t span_dimension = 0;   ///< dim span(C) = dim P + 1
  std::vector<Equation> equations;  ///< canonical: reduced row echelon form, primitive rows
};

AffineHull affine_hull(const std::vector<RVec>& hom, std::size_t n) {
  const std::size_t N = n + 1;
  AffineHull a;
  RMat gen_rows = RMat::from_columns(hom, N).transposed();  // G x N
  a.span_perp = null_space(gen_rows);
  a.span_dimension = N - a.span_perp.size();
  for (const auto& e : a.span_perp) {
    RVec ex(e.begin(), e.end() - 1);
    if (is_zero(ex)) internal_error("affine_hull", "an affine-hull equation has no wrench part");
    RVec full = primitive_integer(e);
    a.equations.push_back({RVec(full.begin(), full.end() - 1), -full.back()});
  }
  if (!a.equations.empty()) {  // canonical equations: reduced row echelon form of [a | b], primitive rows
    RMat m(a.equations.size(), n + 1);
    for (std::size_t i = 0; i < a.equations.size(); ++i) {
      for (std::size_t j = 0; j < n; ++j) m(i, j) = a.equations[i].a[j];
      m(i, n) = a.equations[i].b;
    }
    rref(m);
    for (std::size_t i = 0; i < a.equations.size(); ++i) {
      RVec row = primitive_integer(m.row(i));
      a.equations[i] = {RVec(row.begin(), row.end() - 1), row.back()};
    }
  }
  return a;
}

// Stage 6, quotient by the lineality space and a chart of the pointed cone:
// the generators projected onto the complement of the lineality space,
// written in the pivot coordinates of their span (injective there).
struct Quotient {
  RMat chart_rows;                  ///< rref of the nonzero projections (rows = dim)
  std::vector<std::size_t> chart;   ///< pivot coordinates
  std::vector<std::size_t> active;  ///< generators of the pointed cone (nonzero, not lineality)
  std::vector<RVec> coords;         ///< per generator: its chart coordinates (active ones only)
  std::size_t dimension() const { return chart.size(); }
};

Quotient pointed_quotient(const std::vector<RVec>& hom, const Lineality& lin, std::size_t span_dimension,
                          std::size_t N) {
  const std::size_t G = hom.size();
  Quotient q;
  ComplementProjector project(lin.basis, N);
  std::vector<RVec> proj(G);
  std::vector<RVec> nonzero_rows;
  for (std::size_t i = 0; i < G; ++i) {
    if (lin.in_lineality[i]) continue;
    proj[i] = project(hom[i]);
    if (!is_zero(proj[i])) nonzero_rows.push_back(proj[i]);
  }
  if (lin.basis.empty() && span_dimension == N) {
    // Full rank, nothing projected away: the reduced echelon form is the identity.
    q.chart_rows = RMat::identity(N);
    for (std::size_t k = 0; k < N; ++k) q.chart.push_back(k);
  } else {
    q.chart_rows = RMat::from_columns(nonzero_rows, N).transposed();
    q.chart = rref(q.chart_rows);
  }
  const std::size_t dq = q.chart.size();
  if (dq != span_dimension - lin.basis.size()) internal_error("pointed_quotient", "the quotient dimension mismatches");
  q.coords.resize(G);
  for (std::size_t i = 0; i < G; ++i)
    if (!lin.in_lineality[i] && !is_zero(proj[i])) {
      q.active.push_back(i);
      RVec c(dq);
      for (std::size_t k = 0; k < dq; ++k) c[k] = proj[i][q.chart[k]];
      q.coords[i] = std::move(c);
    }
  return q;
}

// Stage 7, the slicing hyperplane: c with c.g >= 1 for every active generator.
RVec slicing_functional(const Quotient& q, const std::vector<Generator>& generators,
                        const std::optional<RVec>& c_hat, std::size_t N) {
  const std::size_t dq = q.dimension();
  RVec c(dq);
  bool t_only = true;  // all active generators are points and t is a chart coordinate
  std::size_t t_pos = dq;
  for (std::size_t k = 0; k < dq; ++k)
    if (q.chart[k] == N - 1) t_pos = k;
  for (auto i : q.active) t_only = t_only && generators[i].is_point;
  if (t_only && t_pos < dq) {
    c[t_pos] = 1;  // points keep t = 1 through the projection
  } else if (c_hat) {
    // No lineality: g = sum_k g[chart[k]] row_k(rref) for g in the span, so
    // c_hat . g = sum_k g[chart[k]] (c_hat . row_k).
    for (std::size_t k = 0; k < dq; ++k) c[k] = dot(*c_hat, q.chart_rows.row(k));
  } else {
    Program lp;
    lp.variables = dq;
    for (auto i : q.active) lp.add_row(q.coords[i], Relation::greater_equal, 1);
    lp.lower.assign(dq, std::nullopt);
    lp.upper.assign(dq, std::nullopt);
    ProgramSolution sol = solve_program(lp);
    if (sol.status != ProgramStatus::optimal) internal_error("slicing_functional", "the quotient cone is not pointed");
    c = primitive_integer(sol.x);  // a positive multiple: still c.g > 0, shorter numbers
  }
  return c;
}

// Stage 8, the slice {c.x = 1} of the pointed cone: one point per active
// generator, g / (c.g), with one coordinate where c is nonzero dropped.
std::vector<RVec> slice_points(const Quotient& q, const RVec& c) {
  const std::size_t dq = q.dimension();
  std::size_t drop = 0;
  while (c[drop] == 0) ++drop;
  std::vector<RVec> slice;
  slice.reserve(q.active.size());
  for (auto i : q.active) {
    Rational scale = 1 / dot(c, q.coords[i]);
    RVec x;
    x.reserve(dq - 1);
    for (std::size_t k = 0; k < dq; ++k)
      if (k != drop) x.push_back(q.coords[i][k] * scale);
    slice.push_back(std::move(x));
  }
  return slice;
}

// Stage 9, the facets of the homogenised cone from the slice's hull.
// Route 1 (fast): qhull proposes the slice's facets in floating point; each
// is accepted exactly, and completeness is proved (filtered_hull.h).
// Route 2 (fallback, or on request): an exact CGAL hull (cgal_hull.h).
struct ConeFacets {
  std::vector<ConeFacet> facets;
  HullRoute route = HullRoute::cgal_triangulation_dd;
};

ConeFacets cone_facets(const std::vector<RVec>& hom, const Lineality& lin, const AffineHull& aff, const Quotient& q,
                       const std::vector<RVec>& slice, const HullOptions& options) {
  const int h = static_cast<int>(q.dimension()) - 1;  // dimension of the slice
  std::vector<RVec> orthogonal = lin.basis;
  for (const auto& e : aff.span_perp) orthogonal.push_back(primitive_integer(e));
  const ConeFacetBuilder builder(hom, orthogonal);
  ConeFacets out;
  if (options.method == HullMethod::automatic) {
    std::vector<RVec> active_coords;
    for (auto i : q.active) active_coords.push_back(q.coords[i]);
    if (auto f = filtered_cone_facets(builder, q.active, slice, active_coords, static_cast<int>(q.dimension()),
                                      options.max_facets)) {
      out.facets = std::move(*f);
      out.route = HullRoute::qhull_verified;
      return out;
    }
  }
  const bool use_hull3 = h == 3 && options.method != HullMethod::triangulation_dd;
  std::vector<std::vector<std::size_t>> facet_simplices =
      use_hull3 ? facet_simplices_hull3(slice) : facet_simplices_dd(slice, h, options.max_facets);
  out.route = use_hull3 ? HullRoute::cgal_convex_hull_3 : HullRoute::cgal_triangulation_dd;
  for (const auto& simplex : facet_simplices) {
    std::vector<std::size_t> on;
    for (auto v : simplex) on.push_back(q.active[v]);
    auto f = builder.facet_through(on);
    if (!f) internal_error("cone_facets", "a CGAL hull facet is not a facet (not unique, or a generator violates it)");
    out.facets.push_back(std::move(*f));
    if (out.facets.size() > options.max_facets) facet_limit_exceeded(options.max_facets);
  }
  return out;
}

// Stage 10, the facets of P: the cone's facets through a point (the others
// are the face at infinity), outward, canonical (primitive integer normals in
// the direction space of aff(P)), sorted.
std::vector<Facet> polyhedron_facets(std::vector<ConeFacet> cone, const std::vector<Generator>& generators,
                                     const std::vector<Equation>& equations, std::size_t n) {
  std::vector<Facet> facets;
  facets.reserve(cone.size());
  Integer g;
  // The projection onto the direction space of aff(P), built once for all
  // facets (its Gram inverse is the costly part).
  std::optional<ComplementProjector> to_affine_directions;
  if (!equations.empty()) {
    std::vector<RVec> ex;
    for (const auto& e : equations) ex.push_back(e.a);
    to_affine_directions.emplace(ex, n);  // ex rows are independent (rref)
  }
  for (auto& cf : cone) {
    RVec& a = cf.a;
    std::vector<int>& tight = cf.tight;
    bool has_point = false;
    for (int t : tight) has_point = has_point || generators[static_cast<std::size_t>(t)].is_point;
    if (!has_point) continue;  // the face at infinity (t >= 0), not a facet of P
    bool integral = equations.empty();
    for (const auto& x : a) integral = integral && x.get_den() == 1;
    if (integral) {
      // P full-dimensional and a an integer vector (the cone's normals are):
      // the primitive outward normal is -a_x / g, g = gcd(a_x) > 0 (a_x != 0,
      // or a point on the facet would force a = 0), and b = a_t / g.  The
      // same numbers as the general route below, on integers only.
      g = 0;
      for (std::size_t k = 0; k < n; ++k) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), a[k].get_num_mpz_t());
      Facet f;
      f.a.resize(n);
      for (std::size_t k = 0; k < n; ++k) {
        mpz_divexact(f.a[k].get_num_mpz_t(), a[k].get_num_mpz_t(), g.get_mpz_t());
        mpz_neg(f.a[k].get_num_mpz_t(), f.a[k].get_num_mpz_t());
      }
      mpz_set(f.b.get_num_mpz_t(), a[n].get_num_mpz_t());
      mpz_set(f.b.get_den_mpz_t(), g.get_mpz_t());
      f.b.canonicalize();
      f.tight = std::move(tight);
      facets.push_back(std::move(f));
      continue;
    }
    RVec ax(a.begin(), a.end() - 1);
    RVec out_a = Rational(-1) * ax;  // outward: out_a . w <= a_t
    Rational out_b = a.back();
    if (to_affine_directions) {
      // Canonical normal: the orthogonal projection onto the complement of
      // span(equations), the direction space of aff(P).
      out_a = (*to_affine_directions)(out_a);
      const Generator* on = nullptr;
      for (int t : tight)
        if (generators[static_cast<std::size_t>(t)].is_point) { on = &generators[static_cast<std::size_t>(t)]; break; }
      out_b = dot(out_a, on->w);
    }
    // Primitive integer normal; b scaled by the same positive factor.
    RVec prim = primitive_integer(out_a);
    std::size_t nz = 0;
    while (out_a[nz] == 0) ++nz;
    Rational factor = prim[nz] / out_a[nz];
    facets.push_back({prim, out_b * factor, std::move(tight)});
  }
  std::sort(facets.begin(), facets.end(), [](const Facet& x, const Facet& y) {
    if (x.a != y.a) return lex_less(x.a, y.a);
    return x.b < y.b;
  });
  for (std::size_t i = 1; i < facets.size(); ++i)
    if (facets[i].a == facets[i - 1].a) internal_error("polyhedron_facets", "two facets share a normal");
  return facets;
}

// Stage 11, the vertices of a pointed P: the points (the first point_count
// generators) whose tight facet normals, with the equations, span R^n; one
// per distinct wrench.
std::vector<int> pointed_vertices(const Polyhedron& P, std::size_t point_count) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  std::vector<int> vertices;
  // A rank modulo a prime is a lower bound of the true rank: reaching n
  // proves a vertex; only the other points need the rational rank.
  std::vector<RVec> all_normals;
  for (const auto& f : P.facets) all_normals.push_back(f.a);
  for (const auto& e : P.equations) all_normals.push_back(e.a);
  const ModVectors normals_mod(all_normals);
  std::vector<std::vector<int>> tight_facets(point_count);
  for (std::size_t k = 0; k < P.facets.size(); ++k)
    for (int t : P.facets[k].tight)
      if (static_cast<std::size_t>(t) < point_count) tight_facets[static_cast<std::size_t>(t)].push_back(static_cast<int>(k));
  std::vector<RVec> seen;
  for (std::size_t i = 0; i < point_count; ++i) {
    std::vector<int> ids = tight_facets[i];
    for (std::size_t e = 0; e < P.equations.size(); ++e) ids.push_back(static_cast<int>(P.facets.size() + e));
    if (ids.empty()) {
      if (P.dimension == 0) vertices.push_back(static_cast<int>(i));
      continue;
    }
    bool spans = normals_mod.rank(ids) == static_cast<int>(n);
    if (!spans) {
      std::vector<RVec> normals;
      for (int k : ids) normals.push_back(all_normals[static_cast<std::size_t>(k)]);
      spans = rank(RMat::from_columns(normals, n)) == n;
    }
    const RVec& w = P.generators[i].w;
    if (spans && std::find(seen.begin(), seen.end(), w) == seen.end()) {
      seen.push_back(w);
      vertices.push_back(static_cast<int>(i));
    }
  }
  return vertices;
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

namespace {

// Stages 2-11 on a V-representation with at least one point.
Polyhedron polyhedron_of(int dim, const VRepresentation& v, const HullOptions& options) {
  Polyhedron P;
  P.n = dim;
  const std::size_t n = static_cast<std::size_t>(dim), N = n + 1;
  P.generators = v.points;
  P.generators.insert(P.generators.end(), v.rays.begin(), v.rays.end());
  P.bounded = v.rays.empty();
  const std::vector<RVec> hom = homogenised(P.generators);

  // The LPs decide the lineality only when the fast path cannot prove the
  // recession cone pointed (no rays: nothing to decide).
  // Cheapest first: the rounded sum (pointed); then, for the force-closure
  // grasps that make most non-pointed cones, every ray in the lineality space
  // by one small float-guided system; then GLPK's separator; then the general
  // lineality proof and, last, the exact LP.
  std::optional<RVec> c_hat = pointed_slicing_candidate(v, false);
  Lineality lin;
  lin.in_lineality.assign(hom.size(), false);
  LinealityRoute lineality_route = v.rays.empty() ? LinealityRoute::no_rays : LinealityRoute::pointed;
  if (!v.rays.empty() && !c_hat) {
    const std::vector<RVec> ray_w = dyadic_rays(hom, v.points.size(), n);
    if (float_guided_spanning_dependency(ray_w)) {
      // cone(rays) = R^n: every ray is in the lineality space, whose basis
      // (the reduced echelon form of the rays, t = 0) is e_1, ..., e_n.
      for (std::size_t i = 0; i < v.rays.size(); ++i) lin.in_lineality[v.points.size() + i] = true;
      lin.basis = full_lineality_basis(N);
      lineality_route = LinealityRoute::float_verified;
    } else if (float_guided_full_lineality(ray_w)) {
      for (std::size_t i = 0; i < v.rays.size(); ++i) lin.in_lineality[v.points.size() + i] = true;
      lineality_basis(lin, hom, N);
      lineality_route = LinealityRoute::float_verified;
    } else if (!(c_hat = pointed_slicing_candidate(v, true))) {
      lin = lineality_space(v, hom, ray_w, n, lineality_route);
    }
  }
  for (const auto& l : lin.basis) P.lineality.push_back(RVec(l.begin(), l.end() - 1));

  // A lineality space of dimension n (t = 0) plus any point spans all of R^N:
  // no equations, and no elimination over every generator to find that out.
  // So do generators of full rank modulo a prime (a nonzero minor mod p is a
  // nonzero minor): the common full-dimensional case skips that elimination,
  // which long-digit generators make expensive.
  AffineHull aff;
  if ((lin.basis.size() == n && !v.points.empty()) || ModVectors(hom).rank() == static_cast<int>(N))
    aff.span_dimension = N;
  else
    aff = affine_hull(hom, n);
  P.dimension = static_cast<int>(aff.span_dimension) - 1;
  P.equations = aff.equations;

  const Quotient q = pointed_quotient(hom, lin, aff.span_dimension, N);
  const std::size_t dq = q.dimension();
  P.construction = {HullRoute::no_facets, lineality_route, lin.basis.size(), dq == 0 ? 0 : dq - 1};
  if (dq <= 1) {
    // The quotient cone is one ray (through a point of P): P is an affine
    // subspace (point + lineality), with no facets.
    return P;
  }

  const RVec c = slicing_functional(q, P.generators, c_hat, N);
  const std::vector<RVec> slice = slice_points(q, c);
  // The cone has at most one facet more than P (the face at infinity).
  HullOptions cone_options = options;
  cone_options.max_facets = options.max_facets == static_cast<std::size_t>(-1) ? options.max_facets : options.max_facets + 1;
  ConeFacets cone;
  try {
    cone = cone_facets(hom, lin, aff, q, slice, cone_options);
  } catch (const ExactWorkExceeded&) {
    exact_work_exceeded(options.max_facets);  // said with P's bound, not the cone's
  } catch (const InputError&) {
    facet_limit_exceeded(options.max_facets);  // said with P's bound, not the cone's
  }
  P.construction.route = cone.route;
  P.facets = polyhedron_facets(std::move(cone.facets), P.generators, P.equations, n);
  if (P.facets.size() > options.max_facets) facet_limit_exceeded(options.max_facets);
  if (lin.basis.empty()) P.vertices = pointed_vertices(P, v.points.size());
  return P;
}

}  // namespace

Polyhedron build_polyhedron(const WrenchData& data, const HullOptions& options) {
  VRepresentation v = minkowski_generators(data);
  if (v.infeasible_contact) {
    Polyhedron P;
    P.n = data.n;
    P.empty = true;
    P.empty_contact = *v.infeasible_contact;
    P.dimension = -1;
    P.construction = {HullRoute::empty, LinealityRoute::no_rays, 0, 0};
    return P;
  }
  return polyhedron_of(data.n, v, options);
}

Polyhedron build_polyhedron_from_generators(int n, const std::vector<Generator>& generators,
                                            const HullOptions& options) {
  if (n < 1) throw std::invalid_argument("build_polyhedron_from_generators: n must be >= 1");
  VRepresentation v;
  std::map<RVec, std::size_t> point_at;  // repeated points: one generator, the sources merged
  for (const auto& g : generators) {
    if (g.w.size() != static_cast<std::size_t>(n))
      throw std::invalid_argument("build_polyhedron_from_generators: a generator's length is not n");
    if (!g.is_point) {
      if (!is_zero(g.w)) v.rays.push_back(g);
      continue;
    }
    auto [it, fresh] = point_at.emplace(g.w, v.points.size());
    if (fresh) v.points.push_back(g);
    else v.points[it->second].sources.insert(v.points[it->second].sources.end(), g.sources.begin(), g.sources.end());
  }
  if (v.points.empty()) throw std::invalid_argument("build_polyhedron_from_generators: no point generator");
  return polyhedron_of(n, v, options);
}

}  // namespace wrenchcert
