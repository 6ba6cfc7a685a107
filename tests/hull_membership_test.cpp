// The certificate's LP-free witnesses (src/analysis/certificate_completeness.h
// HullMembership; src/hull/float_guidance.h UniqueL1Minimum::s).  Every
// witness is checked here against the definitions, from the wrench data
// alone (q_known + sum k_i free_i + sum GC_j k_j = target, k >= 0,
// A_j k_j = tau_j), not against another run of the program; targets are
// built from P's generators with chosen weights, so they are in P by
// construction, and points pushed across a facet are outside by construction.
#include "analysis/certificate_completeness.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"

#include <gtest/gtest.h>

#include <iostream>

#include "test_support.h"

using namespace wrenchcert;
using json = nlohmann::json;

namespace {

RVec vec(const json& a) {
  RVec v;
  for (const auto& x : a) v.push_back(*parse_rational(x.get<std::string>()));
  return v;
}

// The witness proves target in P (homogeneous: in its recession cone).
void expect_valid(const WrenchData& d, const json& w, const RVec& target, bool homogeneous, const std::string& where) {
  ASSERT_TRUE(w.contains(homogeneous ? "direction" : "point")) << where;
  EXPECT_EQ(vec(w[homogeneous ? "direction" : "point"]), target) << where;
  const RVec k = vec(w["k"]);
  ASSERT_EQ(k.size(), d.free.size()) << where;
  ASSERT_EQ(w["k_parts"].size(), d.force_controlled.size()) << where;
  RVec sum = homogeneous ? RVec(static_cast<std::size_t>(d.n)) : d.q_known;
  for (std::size_t i = 0; i < k.size(); ++i) {
    EXPECT_GE(k[i], 0) << where;
    sum = sum + k[i] * d.free[i].wrench;
  }
  for (std::size_t j = 0; j < d.force_controlled.size(); ++j) {
    const auto& fc = d.force_controlled[j];
    const RVec kj = vec(w["k_parts"][j]);
    ASSERT_EQ(kj.size(), fc.A.cols) << where;
    for (const auto& x : kj) EXPECT_GE(x, 0) << where;
    const RVec torques = fc.A * kj;
    EXPECT_EQ(torques, homogeneous ? RVec(fc.A.rows) : fc.tau) << where;
    sum = sum + fc.GC * kj;
  }
  EXPECT_EQ(sum, target) << where;
}

struct CaseRun {
  Model model;
  Analysis analysis;
};

CaseRun run_case(const std::string& path) {
  Model m = load_case(path);
  Analysis a = analyze(m);
  return CaseRun{std::move(m), std::move(a)};
}

}  // namespace

// Points of P from its generators (each point generator, the mean of the
// points plus rays, weights 1..k over their sum), and directions of its
// recession cone: each has a witness, and the witness is right.
TEST(HullMembership, GeneratorCombinationsOfEveryCase) {
  std::size_t found = 0, asked = 0;
  for (const auto& path : wrenchcert::testing_support::case_files()) {
    CaseRun r = run_case(path);
    if (!r.analysis.polyhedron || !r.analysis.data.has_stability) continue;
    const Polyhedron& P = *r.analysis.polyhedron;
    if (P.empty || !P.lineality.empty()) continue;
    const std::size_t n = static_cast<std::size_t>(P.n);
    internal::HullMembership hm(r.analysis.data, P);
    std::vector<std::pair<RVec, bool>> targets;
    RVec mean(n), weighted(n), rays(n);
    Rational points = 0, wsum = 0;
    int idx = 0;
    for (const auto& g : P.generators) {
      ++idx;
      if (g.is_point) {
        targets.emplace_back(g.w, false);
        mean = mean + g.w;
        points += 1;
        weighted = weighted + Rational(idx) * g.w;
        wsum += idx;
      } else {
        targets.emplace_back(g.w, true);
        rays = rays + Rational(idx) * g.w;
      }
    }
    if (points == 0) continue;
    targets.emplace_back((1 / points) * mean, false);
    targets.emplace_back((1 / points) * mean + rays, false);
    targets.emplace_back((1 / wsum) * weighted, false);
    if (!is_zero(rays)) targets.emplace_back(rays, true);
    for (std::size_t t = 0; t < targets.size(); ++t) {
      ++asked;
      auto w = hm.witness(targets[t].first, targets[t].second);
      if (!w) continue;  // allowed (then the LP answers); counted below
      ++found;
      expect_valid(r.analysis.data, *w, targets[t].first, targets[t].second, path + " target " + std::to_string(t));
    }
  }
  ASSERT_GT(asked, 100u);
  std::cout << "hull witnesses: " << found << " of " << asked << "\n";
  // The hull route is meant to answer nearly always on pointed P; a route
  // that silently gave up would only show as slowness.
  EXPECT_GE(found * 10, asked * 9) << found << " of " << asked;
}

// A point pushed across a facet is not in P: no witness (the checker would
// refuse one anyway; here the route itself must not produce it).
TEST(HullMembership, PointsOutsideHaveNone) {
  std::size_t tried = 0;
  for (const auto& path : wrenchcert::testing_support::case_files()) {
    CaseRun r = run_case(path);
    if (!r.analysis.polyhedron || !r.analysis.data.has_stability) continue;
    const Polyhedron& P = *r.analysis.polyhedron;
    if (P.empty || !P.lineality.empty() || P.facets.empty()) continue;
    internal::HullMembership hm(r.analysis.data, P);
    const Generator* point = nullptr;
    for (const auto& g : P.generators)
      if (g.is_point) point = &g;
    if (!point) continue;
    for (const auto& f : P.facets) {
      // a.(g + c a) = a.g + c |a|^2 > b for c = (b - a.g) / |a|^2 + 1.
      const Rational c = (f.b - dot(f.a, point->w)) / dot(f.a, f.a) + 1;
      const RVec out = point->w + c * f.a;
      ASSERT_GT(dot(f.a, out), f.b);
      EXPECT_FALSE(hm.witness(out, false)) << path;
      ++tried;
      // As a direction: a.d > 0 leaves the recession cone {a.d <= 0}.
      EXPECT_FALSE(hm.witness(f.a, true)) << path;
    }
  }
  EXPECT_GT(tried, 20u);
}

// planar_box_on_floor_friction (docs/derivations.md): P = (0,-1,0) +
// cone of the four floor edge wrenches (+-1/2, 1, -+1/2 +- 1/2 ...), no
// force control, so a witness is k over the free columns with
// q_known + sum k_i w_i = target.  (0, -1, 0) + (0, 2, 0) = (0, 1, 0) is
// in P (push up with both corners); so is q_known itself (k = 0).
TEST(HullMembership, BoxOnFloorByHand) {
  CaseRun r = run_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/planar_box_on_floor_friction.json");
  const Polyhedron& P = *r.analysis.polyhedron;
  internal::HullMembership hm(r.analysis.data, P);
  ASSERT_EQ(r.analysis.data.q_known, (RVec{0, -1, 0}));
  for (const RVec& t : {RVec{0, 1, 0}, RVec{0, -1, 0}, RVec{Rational(1, 2), 0, 0}}) {
    auto w = hm.witness(t, false);
    ASSERT_TRUE(w);
    expect_valid(r.analysis.data, *w, t, false, "box");
  }
  // Sideways with less upward force than friction allows is outside:
  // (1, -1/2, 0) has fy = 1/2 above the weight, |fx| = 1 > mu * 1/2.
  EXPECT_FALSE(hm.witness(RVec{1, Rational(-1, 2), 0}, false));
  // Pulling down is never in the cone of floor forces.
  EXPECT_FALSE(hm.witness(RVec{0, -1, 0}, true));
}

// The z1 dual the facet route returns (StabilityResult::z1_dual), by its
// definition: |s|_inf <= 1, s . K^-1 g >= |K^-1 Q1|_1 on P's points,
// s . K^-1 r >= 0 on its rays, with equality at Q1.
TEST(Z1Dual, IsFeasibleAndTightOnEveryCase) {
  std::size_t seen = 0;
  // The cases, and each again with gravity tilted sideways (most of those
  // are pushed out of equilibrium, where the dual is used).
  std::vector<std::pair<std::string, std::string>> texts;
  for (const auto& path : wrenchcert::testing_support::case_files()) {
    const std::string text = wrenchcert::testing_support::read_file(path);
    texts.emplace_back(path, text);
    json doc = json::parse(text);
    if (!doc.contains("object") || !doc["object"].contains("gravity_direction")) continue;
    json& g = doc["object"]["gravity_direction"];
    g = g.size() == 2 ? json{"3/5", "-4/5"} : json{"2/3", "1/3", "-2/3"};  // unit length
    texts.emplace_back(path + " (tilted)", doc.dump());
  }
  for (const auto& [path, text] : texts) {
    Model m = parse_case(text, path);
    CaseRun r{m, analyze(m)};
    if (!r.analysis.stability || !r.analysis.polyhedron) continue;
    const StabilityResult& s = *r.analysis.stability;
    if (!s.z1_dual) continue;
    ASSERT_EQ(s.verdict, Verdict::non_equilibrium) << path;
    ASSERT_TRUE(s.z1_factor && s.nearest_point_z1 && s.z1.squared) << path;
    const RMat Kinv = inverse(*s.z1_factor);
    const RVec& sv = *s.z1_dual;
    for (const auto& x : sv) EXPECT_LE(abs(x), 1) << path;
    Rational v = 0;
    for (const auto& x : Kinv * *s.nearest_point_z1) v += abs(x);
    EXPECT_EQ(v * v, *s.z1.squared) << path;
    EXPECT_EQ(dot(sv, Kinv * *s.nearest_point_z1), v) << path;
    for (const auto& g : r.analysis.polyhedron->generators) {
      const Rational t = dot(sv, Kinv * g.w);
      if (g.is_point) EXPECT_GE(t, v) << path;
      else EXPECT_GE(t, 0) << path;
    }
    // The certificate states this s (its self-check would throw otherwise).
    EXPECT_NO_THROW(make_certificate(m, r.analysis, text)) << path;
    ++seen;
  }
  std::cout << "z1 duals: " << seen << "\n";
  EXPECT_GE(seen, 3u);
}
