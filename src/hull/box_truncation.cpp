// Exact truncation of a planar task's P to a box (docs/sweep.md#pictures):
// the bounded piece that pictures draw and the OFF export writes.
#include "wrenchcert/box_truncation.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

namespace wrenchcert {

std::pair<RVec, RVec> default_box(const Polyhedron& P) {
  RVec lo(3), hi(3);
  for (const auto& g : P.generators)
    if (g.is_point)
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], g.w[i]);
        hi[i] = std::max(hi[i], g.w[i]);
      }
  Rational ext = 1;
  for (int i = 0; i < 3; ++i) ext = std::max(ext, Rational(hi[i] - lo[i]));
  for (int i = 0; i < 3; ++i) {
    lo[i] -= ext / 2;
    hi[i] += ext / 2;
  }
  return {lo, hi};
}

namespace {

struct Plane {
  RVec a;
  Rational b;
  bool equality = false;
  BoxFace::Source source;
  int index;
};

std::optional<RVec> solve3(const Plane& p, const Plane& q, const Plane& r) {
  RMat m(3, 3);
  RVec rhs{p.b, q.b, r.b};
  for (int j = 0; j < 3; ++j) {
    m(0, j) = p.a[j];
    m(1, j) = q.a[j];
    m(2, j) = r.a[j];
  }
  if (determinant(m) == 0) return std::nullopt;
  return solve(m, rhs);
}

RVec cross(const RVec& a, const RVec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

}  // namespace

BoxedPolytope truncate_to_box(const Polyhedron& P, const RVec& lo, const RVec& hi) {
  BoxedPolytope out;
  out.lo = lo;
  out.hi = hi;
  if (P.empty) return out;
  std::vector<Plane> planes;
  for (int i = 0; i < 3; ++i) {
    RVec e(3);
    e[i] = -1;
    planes.push_back({e, -lo[i], false, BoxFace::Source::box, 2 * i});
    e[i] = 1;
    planes.push_back({e, hi[i], false, BoxFace::Source::box, 2 * i + 1});
  }
  for (std::size_t f = 0; f < P.facets.size(); ++f)
    planes.push_back({P.facets[f].a, P.facets[f].b, false, BoxFace::Source::facet, static_cast<int>(f)});
  for (std::size_t e = 0; e < P.equations.size(); ++e)
    planes.push_back({P.equations[e].a, P.equations[e].b, true, BoxFace::Source::equation, static_cast<int>(e)});

  auto feasible = [&](const RVec& x) {
    for (const auto& p : planes) {
      Rational v = dot(p.a, x);
      if (p.equality ? v != p.b : v > p.b) return false;
    }
    return true;
  };
  std::set<RVec> found;
  const std::size_t N = planes.size();
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j)
      for (std::size_t k = j + 1; k < N; ++k)
        if (auto x = solve3(planes[i], planes[j], planes[k]); x && feasible(*x)) found.insert(*x);
  out.vertices.assign(found.begin(), found.end());

  for (const auto& p : planes) {
    std::vector<int> on;
    for (std::size_t v = 0; v < out.vertices.size(); ++v)
      if (dot(p.a, out.vertices[v]) == p.b) on.push_back(static_cast<int>(v));
    if (on.size() < 3) continue;
    // Centroid and an exact angular order in the plane, seen from outside.
    RVec c(3);
    for (int v : on) c = c + out.vertices[static_cast<std::size_t>(v)];
    c = Rational(1, static_cast<long>(on.size())) * c;
    RVec u = out.vertices[static_cast<std::size_t>(on[0])] - c;
    RVec w = cross(p.a, u);  // u, w span the plane; (u, w, a) is right-handed
    auto coords = [&](int v) {
      RVec d = out.vertices[static_cast<std::size_t>(v)] - c;
      return std::make_pair(dot(d, u), dot(d, w));
    };
    bool flat = true;  // all on one line: not a polygon
    for (int v : on)
      if (coords(v).second != 0) flat = false;
    if (flat) continue;
    std::sort(on.begin(), on.end(), [&](int a, int b) {
      auto [ax, ay] = coords(a);
      auto [bx, by] = coords(b);
      int ha = (ay > 0 || (ay == 0 && ax > 0)) ? 0 : 1, hb = (by > 0 || (by == 0 && bx > 0)) ? 0 : 1;
      if (ha != hb) return ha < hb;
      return ax * by - ay * bx > 0;
    });
    out.faces.push_back({p.source, p.index, p.a, on});
  }
  return out;
}

}  // namespace wrenchcert
