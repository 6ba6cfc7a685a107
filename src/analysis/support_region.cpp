#include "analysis/support_region.h"

#include "wrenchcert/error.h"

#include <algorithm>
#include <set>

namespace wrenchcert::internal {

namespace {

// Exact counter-clockwise angle order of directions around the origin,
// starting at the positive x axis.
bool angle_less(const RVec& u, const RVec& v) {
  auto half = [](const RVec& w) { return w[1] > 0 || (w[1] == 0 && w[0] > 0) ? 0 : 1; };
  const int hu = half(u), hv = half(v);
  if (hu != hv) return hu < hv;
  return u[0] * v[1] - u[1] * v[0] > 0;
}

Rational cross(const RVec& u, const RVec& v) { return u[0] * v[1] - u[1] * v[0]; }

// 1-D: the constraints a s <= b.
void interval_region(SupportRegion& r) {
  std::optional<Rational> lo, hi;
  for (const auto& c : r.constraints) {
    const Rational& a = c.a[0];
    if (a == 0) {
      if (c.b < 0) {
        r.kind = RegionKind::empty;
        return;
      }
      continue;
    }
    const Rational bound = c.b / a;
    if (a > 0) hi = hi ? std::min(*hi, bound) : bound;
    else lo = lo ? std::max(*lo, bound) : bound;
  }
  if (lo && hi && *lo > *hi) {
    r.kind = RegionKind::empty;
  } else if (!lo && !hi) {
    r.kind = RegionKind::everywhere;
  } else if (lo && hi) {
    r.kind = RegionKind::interval;
    r.vertices.push_back({*lo});
    if (*hi != *lo) r.vertices.push_back({*hi});
  } else {
    r.kind = RegionKind::unbounded;
    r.vertices.push_back({lo ? *lo : *hi});
    r.rays.push_back({Rational(lo ? 1 : -1)});
  }
}

// 2-D: R = {u : a.u <= b} through its homogenisation C = {(u, t) : a.u <= b t,
// t >= 0}.  C is the polar cone of K = cone{(a, -b)} + cone{(0, 0, -1)}, so
// C = cone(K's facet normals) + span(K's equation normals); the generators
// with t > 0 are R's vertices (scaled to t = 1), those with t = 0 its rays,
// the equation normals its lines.
void polygon_region(SupportRegion& r, const HullOptions& hull) {
  std::set<RVec> rays;
  rays.insert({Rational(0), Rational(0), Rational(-1)});
  for (const auto& c : r.constraints) {
    RVec h{c.a[0], c.a[1], -c.b};
    if (!is_zero(h)) rays.insert(primitive_integer(h));
  }
  std::vector<Generator> gens{{true, RVec(3), {}}};
  for (const auto& h : rays) gens.push_back({false, h, {}});
  const Polyhedron K = build_polyhedron_from_generators(3, gens, hull);
  std::vector<RVec> points, pointed_rays, lines;
  for (const auto& f : K.facets) {
    if (f.b != 0) internal_error("support_region", "a facet of a cone misses its apex");
    const RVec& a = f.a;
    if (a[2] < 0) internal_error("support_region", "a generator of the homogenised region has t < 0");
    if (a[2] > 0) points.push_back({a[0] / a[2], a[1] / a[2]});
    else pointed_rays.push_back({a[0], a[1]});
  }
  for (const auto& e : K.equations) {
    if (e.a[2] != 0) internal_error("support_region", "a line of the homogenised region leaves t = 0");
    lines.push_back(primitive_integer(RVec{e.a[0], e.a[1]}));
  }
  if (points.empty()) {  // C lies in t = 0 (or is {0}): no point satisfies every constraint
    r.kind = RegionKind::empty;
    return;
  }
  if (lines.size() >= 2) {
    r.kind = RegionKind::everywhere;
    return;
  }
  if (lines.size() == 1) {  // a line, a strip or a half-plane
    r.kind = RegionKind::unbounded;
    std::sort(points.begin(), points.end());
    r.vertices = points;
    RVec l = lines.front();
    if (l < Rational(-1) * l) l = Rational(-1) * l;
    r.rays = {l, Rational(-1) * l};
    for (auto& p : pointed_rays) r.rays.push_back(primitive_integer(p));
    return;
  }
  if (pointed_rays.empty()) {
    r.kind = RegionKind::polygon;
    std::sort(points.begin(), points.end());  // the lexicographically smallest vertex first
    if (points.size() >= 3) {
      // Around an interior point (the vertices' centroid), counter-clockwise.
      RVec c{0, 0};
      for (const auto& p : points) c = c + p;
      c = Rational(1, static_cast<long>(points.size())) * c;
      const RVec first = points.front();
      std::sort(points.begin(), points.end(), [&](const RVec& p, const RVec& q) { return angle_less(p - c, q - c); });
      std::rotate(points.begin(), std::find(points.begin(), points.end(), first), points.end());
    }
    r.vertices = std::move(points);
    return;
  }
  // Pointed and unbounded: at most two extreme rays.  The boundary comes in
  // along the one counter-clockwise of the other and leaves along that other;
  // for d inside the recession cone the boundary is monotone in u . (d_y, -d_x).
  r.kind = RegionKind::unbounded;
  for (auto& p : pointed_rays) p = primitive_integer(p);
  if (pointed_rays.size() > 2) internal_error("support_region", "a pointed planar cone with more than two extreme rays");
  RVec in = pointed_rays.front(), out = pointed_rays.back();
  if (pointed_rays.size() == 2 && cross(out, in) < 0) std::swap(in, out);
  const RVec d = in + out;
  const RVec key{d[1], -d[0]};
  std::sort(points.begin(), points.end(), [&](const RVec& p, const RVec& q) { return dot(p, key) < dot(q, key); });
  r.vertices = std::move(points);
  r.rays = {in};
  if (pointed_rays.size() == 2) r.rays.push_back(out);
}

// P - t: the same facet normals and rays, offsets and points moved.
Polyhedron translated(const Polyhedron& P, const RVec& t) {
  Polyhedron out = P;
  for (auto& g : out.generators)
    if (g.is_point) g.w = g.w - t;
  for (auto& f : out.facets) f.b -= dot(f.a, t);
  for (auto& e : out.equations) e.b -= dot(e.a, t);
  return out;
}

}  // namespace

Measured<SupportRegion> support_region(const Model& model, const WrenchData& data, const HullOptions& hull,
                                       const Polyhedron* P) {
  Measured<SupportRegion> out;
  const std::size_t d = static_cast<std::size_t>(model.dimension);
  int axis = -1, nonzero = 0;
  for (std::size_t i = 0; i < d; ++i)
    if (model.gravity_direction[i] != 0) {
      axis = static_cast<int>(i);
      ++nonzero;
    }
  if (nonzero != 1) {
    out.unavailable = "gravity_direction is not along a coordinate axis (the region is given for gravity along x, y or z)";
    return out;
  }
  SupportRegion r;
  for (int i = 0; i < static_cast<int>(d); ++i)
    if (i != axis) r.axes.push_back(i);

  // P' = P without the gravity wrench (parse_case puts it first; validate
  // checks that): a translate of P, whose hull analyze has built already.
  RVec F(d), gravity(static_cast<std::size_t>(data.n));
  if (model.weight != 0) {
    gravity = model.known_wrenches.front().wrench;
    const Rational len = *exact_sqrt(dot(model.gravity_direction, model.gravity_direction));
    F = (model.weight / len) * model.gravity_direction;
  }
  if (P) {
    r.base = translated(*P, gravity);
  } else {
    WrenchData base = data;
    base.q_known = base.q_known - gravity;
    r.base = build_polyhedron(base, hull);
  }
  if (r.base.empty) {
    r.kind = RegionKind::empty;
    out.value = std::move(r);
    return out;
  }
  // g(c) = G0 + sum_j (c_j - O_j) G_j over the region's axes (G along gravity's axis is 0).
  const RVec& O = model.reference_point;
  const RVec G0 = contact_wrench(model, O, F);
  std::vector<RVec> G;
  for (int j : r.axes) {
    RVec p = O;
    p[static_cast<std::size_t>(j)] += 1;
    G.push_back(contact_wrench(model, p, F) - G0);
  }
  // a . (-g(c)) <= b  <=>  sum_j (-a . G_j) c_j <= b + a . G0 - sum_j O_j (a . G_j).
  auto constraint = [&](const RVec& a, const Rational& b) {
    RegionConstraint c;
    c.b = b + dot(a, G0);
    for (std::size_t k = 0; k < r.axes.size(); ++k) {
      const Rational aG = dot(a, G[k]);
      c.a.push_back(-aG);
      c.b -= O[static_cast<std::size_t>(r.axes[k])] * aG;
    }
    return c;
  };
  for (std::size_t f = 0; f < r.base.facets.size(); ++f) {
    RegionConstraint c = constraint(r.base.facets[f].a, r.base.facets[f].b);
    c.facet = static_cast<int>(f);
    r.constraints.push_back(std::move(c));
  }
  for (std::size_t e = 0; e < r.base.equations.size(); ++e)
    for (int sign : {1, -1}) {
      const Equation& eq = r.base.equations[e];
      RegionConstraint c = constraint(Rational(sign) * eq.a, Rational(sign) * eq.b);
      c.equation = static_cast<int>(e);
      c.equation_sign = sign;
      r.constraints.push_back(std::move(c));
    }
  if (r.axes.size() == 1) interval_region(r);
  else polygon_region(r, hull);
  out.value = std::move(r);
  return out;
}

}  // namespace wrenchcert::internal
