// Invariance properties of the stability measure, on randomly generated
// tasks (fixed seeds; the failing case is printed):
//  * a rigid change of frame by an exact rational rotation leaves z unchanged;
//  * scaling every force by lambda > 0 scales z and z1 by lambda;
//  * a circumscribed pyramid never gives a smaller z than an inscribed one
//    (P_inscribed is a subset of P_circumscribed).
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;
using nlohmann::json;

namespace {

std::string q(const Rational& x) { return to_string(x); }
json vec(const RVec& v) {
  json a = json::array();
  for (const auto& x : v) a.push_back(q(x));
  return a;
}

// Signed key monotone in z: sign * z^2, +inf as a flag.
struct Key {
  bool inf;
  Rational v;
};
Key key(const SignedMeasure& m) { return {m.infinite, m.infinite ? Rational(0) : Rational(m.sign * *m.squared)}; }

struct Rot2 {
  Rational c, s;
  RVec operator()(const RVec& x) const { return {c * x[0] - s * x[1], s * x[0] + c * x[1]}; }
};
Rot2 rot_from_tan_half(const Rational& t) { return {(1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)}; }

// Rational rotation from a quaternion (a,b,c,d) (Euler-Rodrigues), |q|^2 = a^2+b^2+c^2+d^2.
struct Rot3 {
  RMat r;
  RVec operator()(const RVec& x) const { return r * x; }
};
Rot3 rot_from_quaternion(int a, int b, int c, int d) {
  Rational n = a * a + b * b + c * c + d * d;
  Rot3 R{RMat(3, 3)};
  R.r(0, 0) = Rational(a * a + b * b - c * c - d * d) / n;
  R.r(0, 1) = Rational(2 * (b * c - a * d)) / n;
  R.r(0, 2) = Rational(2 * (b * d + a * c)) / n;
  R.r(1, 0) = Rational(2 * (b * c + a * d)) / n;
  R.r(1, 1) = Rational(a * a - b * b + c * c - d * d) / n;
  R.r(1, 2) = Rational(2 * (c * d - a * b)) / n;
  R.r(2, 0) = Rational(2 * (b * d - a * c)) / n;
  R.r(2, 1) = Rational(2 * (c * d + a * b)) / n;
  R.r(2, 2) = Rational(a * a - b * b - c * c + d * d) / n;
  return R;
}

struct PlanarContact {
  RVec p, n;
  Rational mu;
  std::string kind;
  RVec force;  // force-controlled only
};

// A square of half-side 1; contacts on its sides with inward normals.
std::vector<PlanarContact> random_planar(std::mt19937& rng) {
  std::uniform_int_distribution<int> side(0, 3), pos(-4, 4), nc(2, 4), mu(0, 3), kind(0, 5);
  std::vector<PlanarContact> cs;
  int count = nc(rng);
  for (int i = 0; i < count; ++i) {
    Rational along(pos(rng), 4);
    PlanarContact c;
    switch (side(rng)) {
      case 0: c.p = {along, -1}; c.n = {0, 1}; break;
      case 1: c.p = {along, 1}; c.n = {0, -1}; break;
      case 2: c.p = {-1, along}; c.n = {1, 0}; break;
      default: c.p = {1, along}; c.n = {-1, 0}; break;
    }
    c.mu = Rational(mu(rng), 4);
    int k = kind(rng);
    c.kind = k < 3 ? "environment" : k < 5 ? "position_controlled" : "force_controlled";
    if (c.kind == "force_controlled") {  // a push inside the pyramid: n/2 + (mu/4) t
      RVec t{-c.n[1], c.n[0]};
      c.force = (Rational(1, 2) * c.n) + (c.mu / 4) * t;
    }
    cs.push_back(c);
  }
  return cs;
}

json planar_case(const std::vector<PlanarContact>& cs, const Rot2* R, const Rational& scale) {
  auto rot = [&](const RVec& v) { return R ? (*R)(v) : v; };
  json j;
  j["name"] = "property";
  j["dimension"] = 2;
  j["object"] = {{"center_of_mass", vec({0, 0})}, {"weight", q(scale)}, {"gravity_direction", vec(rot({0, -1}))}};
  json arr = json::array();
  for (std::size_t i = 0; i < cs.size(); ++i) {
    const auto& c = cs[i];
    json cj = {{"name", "c" + std::to_string(i)}, {"kind", c.kind}, {"position", vec(rot(c.p))},
               {"normal", vec(rot(c.n))}, {"mu", q(c.mu)}};
    if (c.kind == "force_controlled") cj["force"] = vec(rot(scale * c.force));
    arr.push_back(cj);
  }
  j["contacts"] = arr;
  j["external_wrenches"] = json::array({{{"name", "push"}, {"wrench", vec(RVec{scale / 5, 0, 0})}}});
  if (R) {  // the external wrench is a vector (f, m): rotate its force part
    RVec f = rot({scale / 5, 0});
    j["external_wrenches"][0]["wrench"] = vec({f[0], f[1], 0});
  }
  return j;
}

Analysis run(const json& j, Model* out = nullptr) {
  Model m = parse_case(j.dump(), "<property test>");
  Analysis a = analyze(m);
  if (out) *out = m;
  return a;
}

}  // namespace

TEST(Properties, PlanarRotationLeavesZUnchanged) {
  std::mt19937 rng(20261213);
  const Rational tans[] = {Rational(1, 2), Rational(1, 3), Rational(2, 3), Rational(3, 7), Rational(-5, 4)};
  for (int trial = 0; trial < 150; ++trial) {
    auto cs = random_planar(rng);
    Rot2 R = rot_from_tan_half(tans[trial % 5]);
    json base = planar_case(cs, nullptr, 1), rotated = planar_case(cs, &R, 1);
    Analysis a = run(base), b = run(rotated);
    ASSERT_EQ(to_string(a.stability->verdict), to_string(b.stability->verdict)) << base.dump();
    if (a.stability->verdict == Verdict::infeasible) continue;
    Key ka = key(a.stability->z), kb = key(b.stability->z);
    EXPECT_EQ(ka.inf, kb.inf) << base.dump();
    EXPECT_EQ(ka.v, kb.v) << base.dump() << "\n" << rotated.dump();
    EXPECT_EQ(a.polyhedron->facets.size(), b.polyhedron->facets.size()) << base.dump();
    EXPECT_EQ(a.internal_force.verdict, b.internal_force.verdict) << base.dump();
  }
}

TEST(Properties, SpatialRotationLeavesZUnchanged) {
  // A cube of half-side 1 held by contacts on its faces with explicit
  // 4-edge pyramids (so the pyramid rotates with the frame), M = I.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> face(0, 5), pos(-2, 2), count(3, 5), mu(0, 2);
  const int quats[][4] = {{1, 1, 0, 0}, {2, 1, 2, 0}, {1, 2, 3, 4}, {3, 0, 1, 1}};
  for (int trial = 0; trial < 40; ++trial) {
    Rot3 R = rot_from_quaternion(quats[trial % 4][0], quats[trial % 4][1], quats[trial % 4][2], quats[trial % 4][3]);
    json base, rotated;
    for (json* j : {&base, &rotated}) {
      (*j)["name"] = "spatial property";
      (*j)["dimension"] = 3;
      (*j)["contacts"] = json::array();
    }
    auto put = [&](json& j, const RVec& g) {
      j["object"] = {{"center_of_mass", vec({0, 0, 0})}, {"weight", "1"}, {"gravity_direction", vec(g)}};
    };
    put(base, {0, 0, -1});
    put(rotated, R({0, 0, -1}));
    int n = count(rng);
    for (int i = 0; i < n; ++i) {
      int f = face(rng), axis = f / 2;
      Rational sgn_ = f % 2 ? -1 : 1;
      RVec nrm(3), p(3), t1(3), t2(3);
      nrm[static_cast<std::size_t>(axis)] = sgn_;
      p[static_cast<std::size_t>(axis)] = -sgn_;
      p[static_cast<std::size_t>((axis + 1) % 3)] = Rational(pos(rng), 2);
      p[static_cast<std::size_t>((axis + 2) % 3)] = Rational(pos(rng), 2);
      t1[static_cast<std::size_t>((axis + 1) % 3)] = 1;
      t2[static_cast<std::size_t>((axis + 2) % 3)] = 1;
      Rational m(mu(rng), 4);
      std::vector<RVec> edges{nrm + m * t1, nrm - m * t1, nrm + m * t2, nrm - m * t2};
      json eb = json::array(), er = json::array();
      for (const auto& e : edges) {
        eb.push_back(vec(e));
        er.push_back(vec(R(e)));
      }
      std::string name = "c" + std::to_string(i);
      base["contacts"].push_back({{"name", name}, {"kind", "environment"}, {"position", vec(p)}, {"normal", vec(nrm)}, {"edge_vectors", eb}});
      rotated["contacts"].push_back({{"name", name}, {"kind", "environment"}, {"position", vec(R(p))}, {"normal", vec(R(nrm))}, {"edge_vectors", er}});
    }
    Analysis a = run(base), b = run(rotated);
    ASSERT_EQ(to_string(a.stability->verdict), to_string(b.stability->verdict)) << base.dump();
    Key ka = key(a.stability->z), kb = key(b.stability->z);
    EXPECT_EQ(ka.inf, kb.inf) << base.dump();
    EXPECT_EQ(ka.v, kb.v) << base.dump();
    EXPECT_EQ(a.polyhedron->facets.size(), b.polyhedron->facets.size()) << base.dump();
    EXPECT_EQ(a.internal_force.verdict, b.internal_force.verdict) << base.dump();
  }
}

TEST(Properties, ScalingForcesScalesZ) {
  std::mt19937 rng(99);
  const Rational lambdas[] = {Rational(2), Rational(1, 3), Rational(7, 5)};
  for (int trial = 0; trial < 120; ++trial) {
    auto cs = random_planar(rng);
    Rational l = lambdas[trial % 3];
    json base = planar_case(cs, nullptr, 1), scaled = planar_case(cs, nullptr, l);
    Analysis a = run(base), b = run(scaled);
    ASSERT_EQ(to_string(a.stability->verdict), to_string(b.stability->verdict)) << base.dump();
    if (a.stability->verdict == Verdict::infeasible) continue;
    for (auto [ma, mb] : {std::pair{&a.stability->z, &b.stability->z}, std::pair{&a.stability->z1, &b.stability->z1}}) {
      EXPECT_EQ(ma->sign, mb->sign) << base.dump();
      EXPECT_EQ(ma->infinite, mb->infinite);
      if (ma->infinite) continue;
      ASSERT_TRUE(ma->squared && mb->squared);
      EXPECT_EQ(*mb->squared, l * l * *ma->squared) << base.dump();
    }
  }
}

TEST(Properties, CircumscribedNeverSmallerThanInscribed) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> count(2, 4), mu(1, 3), sdist(3, 8), dir(0, 5), pos(-2, 2), force_c(0, 3);
  // Normals of rational length, so both pyramids are exact.
  const RVec normals[] = {{0, 0, 1}, {0, 0, -1}, {1, 0, 0}, {-1, 0, 0}, {2, 3, 6}, {-2, -1, 2}};
  for (int trial = 0; trial < 40; ++trial) {
    json j;
    j["name"] = "fit property";
    j["dimension"] = 3;
    j["object"] = {{"weight", "1"}};
    j["friction"] = {{"mu", q(Rational(mu(rng), 4))}, {"edges", sdist(rng)}};
    j["contacts"] = json::array();
    int n = count(rng);
    for (int i = 0; i < n; ++i) {
      RVec nrm = normals[dir(rng)];
      RVec p = Rational(-1, 2) * nrm;
      p[0] += Rational(pos(rng), 3);
      json c = {{"name", "c" + std::to_string(i)}, {"kind", "environment"}, {"position", vec(p)}, {"normal", vec(nrm)}};
      if (force_c(rng) == 0) {
        c["kind"] = "force_controlled";
        c["force"] = vec(Rational(1, 3) * nrm);  // along the normal: inside every pyramid
      }
      j["contacts"].push_back(c);
    }
    json circ = j;
    circ["friction"]["pyramid"] = "circumscribed";
    Analysis a = run(j), b = run(circ);
    if (a.stability->verdict == Verdict::infeasible) continue;
    ASSERT_NE(b.stability->verdict, Verdict::infeasible) << j.dump();
    Key ka = key(a.stability->z), kb = key(b.stability->z);
    if (ka.inf) {
      EXPECT_TRUE(kb.inf) << j.dump();
      continue;
    }
    if (kb.inf) continue;
    EXPECT_GE(kb.v, ka.v) << j.dump();
  }
}

TEST(Properties, HullRoutesAgreeOnPlanarTasks) {
  // Three routes to the facets of a planar task's P must agree exactly:
  // qhull proposals verified exactly (the default), CGAL convex_hull_3 on the
  // 3-D slice, and the CGAL dD triangulation.
  std::mt19937 rng(4242);
  int filtered = 0;
  for (int trial = 0; trial < 200; ++trial) {
    auto cs = random_planar(rng);
    Model m = parse_case(planar_case(cs, nullptr, 1).dump(), "<hull cross-check>");
    WrenchData d = wrench_data(m);
    HullOptions hull3, dd;
    hull3.method = HullMethod::cgal;
    dd.method = HullMethod::triangulation_dd;
    Polyhedron a = build_polyhedron(d), b = build_polyhedron(d, hull3), c = build_polyhedron(d, dd);
    ASSERT_EQ(a.empty, b.empty);
    ASSERT_EQ(a.empty, c.empty);
    ASSERT_EQ(a.facets.size(), b.facets.size()) << planar_case(cs, nullptr, 1).dump();
    ASSERT_EQ(a.facets.size(), c.facets.size()) << planar_case(cs, nullptr, 1).dump();
    for (std::size_t i = 0; i < a.facets.size(); ++i) {
      EXPECT_EQ(a.facets[i].a, b.facets[i].a);
      EXPECT_EQ(a.facets[i].b, b.facets[i].b);
      EXPECT_EQ(a.facets[i].tight, b.facets[i].tight);
      EXPECT_EQ(a.facets[i].a, c.facets[i].a);
      EXPECT_EQ(a.facets[i].b, c.facets[i].b);
      EXPECT_EQ(a.facets[i].tight, c.facets[i].tight);
    }
    EXPECT_EQ(a.vertices, b.vertices);
    EXPECT_EQ(a.vertices, c.vertices);
    if (!a.empty && a.dimension == 3 && a.lineality.empty() && !a.facets.empty()) {
      EXPECT_EQ(b.construction.route, HullRoute::cgal_convex_hull_3);
      EXPECT_EQ(c.construction.route, HullRoute::cgal_triangulation_dd);
    }
    filtered += a.construction.route == HullRoute::qhull_verified;
  }
  EXPECT_GT(filtered, 50);  // the filtered route was really exercised
}
