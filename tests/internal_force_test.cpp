// Internal-force judgement on hand-derived cases.
//
// Two-contact squeeze (planar): contact A at (-1, 0) with normal (1, 0) and
// contact B at (1, h) with normal (-1, 0), friction mu at both.  Forces
// f_A = -f_B along the segment AB = (2, h) balance each other (equal,
// opposite and collinear, so no moment); they are admissible iff (2, h) is
// in A's cone (|h|/2 <= mu) and (-2, -h) in B's cone (the same condition).
// Any other self-equilibrating pair must also be collinear along AB, so
// internal force may be generated iff mu >= |h|/2: the threshold is exact.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/polyhedron.h"
#include "hull/origin_in_hull.h"

#include <gtest/gtest.h>

using namespace wrenchcert;
using namespace wrenchcert::internal;  // white-box tests of internal helpers

namespace {

std::string squeeze(const std::string& mu, const std::string& h, int dimension = 2) {
  std::string pa = dimension == 2 ? "[-1, 0]" : "[-1, 0, 0]", na = dimension == 2 ? "[1, 0]" : "[1, 0, 0]";
  std::string pb = dimension == 2 ? "[1, \"" + h + "\"]" : "[1, \"" + h + "\", 0]";
  std::string nb = dimension == 2 ? "[-1, 0]" : "[-1, 0, 0]";
  return R"({"name": "squeeze", "dimension": )" + std::to_string(dimension) + R"(, "friction": {"mu": ")" + mu +
         R"("}, "contacts": [
    {"name": "A", "kind": "environment", "position": )" + pa + R"(, "normal": )" + na + R"(},
    {"name": "B", "kind": "position_controlled", "position": )" + pb + R"(, "normal": )" + nb + R"(}]})";
}

InternalForceResult judge(const std::string& text) {
  Model m = parse_case(text, "<internal force test>");
  return judge_internal_force(m, wrench_data(m));
}

void expect_certificate_holds(const InternalForceResult& r) {
  const std::size_t n = r.columns.empty() ? 0 : r.columns[0].wrench.size();
  if (r.verdict == InternalForceVerdict::may) {
    RVec sum(n);
    Rational total = 0;
    for (std::size_t j = 0; j < r.columns.size(); ++j) {
      EXPECT_GE(r.k[j], 0);
      sum = sum + r.k[j] * r.columns[j].wrench;
      total += r.k[j];
    }
    EXPECT_TRUE(is_zero(sum));
    EXPECT_GT(total, 0);
  } else {
    for (const auto& c : r.columns) EXPECT_GT(dot(r.y, c.wrench), 0);
  }
  EXPECT_EQ(r.lp_may, r.hull_may);
}

}  // namespace

TEST(InternalForce, SqueezeThresholdIsExactPlanar) {
  // h = 1: threshold mu* = 1/2.
  for (auto [mu, expected] : {std::pair{"0.499", InternalForceVerdict::never}, std::pair{"1/2", InternalForceVerdict::may},
                              std::pair{"0.501", InternalForceVerdict::may}, std::pair{"0", InternalForceVerdict::never}}) {
    auto r = judge(squeeze(mu, "1"));
    EXPECT_EQ(r.verdict, expected) << "mu = " << mu;
    expect_certificate_holds(r);
  }
  // Just below, by 1e-30: floating point cannot see the difference, exact arithmetic can.
  auto r = judge(squeeze("0.499999999999999999999999999999", "1"));
  EXPECT_EQ(r.verdict, InternalForceVerdict::never);
  expect_certificate_holds(r);
}

TEST(InternalForce, AtTheThresholdTheModeIsAlongTheSegment) {
  // mu = 1/2, h = 1: the only internal-force mode is f_A = -f_B parallel to (2, 1).
  auto r = judge(squeeze("1/2", "1"));
  ASSERT_EQ(r.verdict, InternalForceVerdict::may);
  ASSERT_EQ(r.forces.size(), 2u);
  const RVec& fa = r.forces[0].force;
  const RVec& fb = r.forces[1].force;
  EXPECT_EQ(fa + fb, (RVec{0, 0}));
  EXPECT_EQ(fa[0], 2 * fa[1]);  // parallel to (2, 1)
  EXPECT_GT(fa[0], 0);
}

TEST(InternalForce, SqueezeThresholdIsExactSpatial) {
  // The same squeeze in 3-D with the default 4-edge pyramid, whose edges
  // n +- mu e_y, n +- mu e_z include the direction (2, h, 0) exactly at mu = h/2.
  EXPECT_EQ(judge(squeeze("0.49", "1", 3)).verdict, InternalForceVerdict::never);
  EXPECT_EQ(judge(squeeze("1/2", "1", 3)).verdict, InternalForceVerdict::may);
  EXPECT_EQ(judge(squeeze("0.51", "1", 3)).verdict, InternalForceVerdict::may);
}

TEST(InternalForce, FrictionlessOpposingContacts) {
  // mu = 0: opposite normals on one line can squeeze (h = 0); offset, they cannot (a couple remains).
  EXPECT_EQ(judge(squeeze("0", "0")).verdict, InternalForceVerdict::may);
  EXPECT_EQ(judge(squeeze("0", "1/10")).verdict, InternalForceVerdict::never);
}

TEST(InternalForce, DuplicateContactCannotSqueezeItself) {
  // Two identical floor contacts: all columns push up (+y), y = (0, 1, 0) separates them.
  auto r = judge(R"({"dimension": 2, "friction": {"mu": "1/2"}, "contacts": [
    {"name": "a", "kind": "environment", "position": [0, -1], "normal": [0, 1]},
    {"name": "b", "kind": "environment", "position": [0, -1], "normal": [0, 1]}]})");
  EXPECT_EQ(r.verdict, InternalForceVerdict::never);
  expect_certificate_holds(r);
}

TEST(InternalForce, MatrixModeDegenerateColumns) {
  // A zero column alone gives an unbounded 1^T k: "may".
  auto zero = judge(R"({"matrix": {"W0": [[1, 0, 2], [0, 0, 1]]}})");
  EXPECT_EQ(zero.verdict, InternalForceVerdict::may);
  ASSERT_EQ(zero.zero_columns.size(), 1u);
  expect_certificate_holds(zero);
  // Collinear columns: opposite ones cancel ("may"), same-direction ones do not ("never").
  EXPECT_EQ(judge(R"({"matrix": {"W0": [[1, 2, -3]]}})").verdict, InternalForceVerdict::may);
  auto same = judge(R"({"matrix": {"W0": [[1, 2, 3], [2, 4, 6]]}})");
  EXPECT_EQ(same.verdict, InternalForceVerdict::never);
  expect_certificate_holds(same);
  // No columns at all (only force-controlled contacts): never, vacuously.
  auto none = judge(R"({"dimension": 2, "contacts": [
    {"name": "r", "kind": "force_controlled", "position": [0, -1], "normal": [0, 1], "force": [0, 1]}]})");
  EXPECT_EQ(none.verdict, InternalForceVerdict::never);
  EXPECT_TRUE(none.columns.empty());
}

TEST(InternalForce, ForceControlledContactsAreExcludedFromW0) {
  // The seed: with the robot force-controlled, W0 has the floor's and wall's 4 columns only.
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  auto r = judge_internal_force(m, wrench_data(m));
  EXPECT_EQ(r.columns.size(), 4u);
  EXPECT_EQ(r.verdict, InternalForceVerdict::never);
  expect_certificate_holds(r);
}

// The hull-side proof of "never" (polyhedron.h): facets of cone(points)
// spanning R^n.
TEST(InternalForceHull, PointedConeHasAFacetProof) {
  // cone(e1, e2, e3, (1,1,1)) is pointed; y = (1,1,1) places the slice.
  std::vector<RVec> pts{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  EXPECT_TRUE(origin_outside_hull_by_facets(pts, RVec{1, 1, 1}, 3));
  EXPECT_FALSE(origin_in_convex_hull(pts, 3));
}

TEST(InternalForceHull, NoProofWhenTheSliceIsInvalid) {
  // -e1 with e1: the origin is in the hull; y.(-e1) < 0 is refused, and the
  // point location says "inside".
  std::vector<RVec> pts{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  EXPECT_FALSE(origin_outside_hull_by_facets(pts, RVec{1, 1, 1}, 3));
  EXPECT_TRUE(origin_in_convex_hull(pts, 3));
  // A y that is positive on all points proves nothing if the points do not
  // span R^n (here a plane): no n independent facet normals exist.
  std::vector<RVec> flat{{1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_FALSE(origin_outside_hull_by_facets(flat, RVec{1, 1, 0}, 3));
  EXPECT_FALSE(origin_in_convex_hull(flat, 3));
}

TEST(InternalForceHull, FilteredPointLocationAgreesWithBruteForceOnBoundary) {
  // Origin exactly on a facet of conv(points): (1,0,0),(-1,0,0) on the x-axis
  // and two points above/around; 0 is the midpoint of the first two: inside.
  std::vector<RVec> pts{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 1, 1}};
  EXPECT_TRUE(origin_in_convex_hull(pts, 3));
  // Shifted by 1/10^30 along y: 0 leaves the hull (by a hair no double sees).
  std::vector<RVec> shifted;
  for (auto p : pts) {
    p[1] += Rational(1, Integer("1000000000000000000000000000000"));
    shifted.push_back(p);
  }
  EXPECT_FALSE(origin_in_convex_hull(shifted, 3));
}

TEST(InternalForceHull, EveryHullRouteAgreesOnTheSqueezeThreshold) {
  // The squeeze threshold (mu* = 1/2 for h = 1, derived above) through
  // analyze(), so that the hull side may use P's facets, and without P:
  // verdicts must not depend on which hull route decided.
  for (const char* mu : {"0.3", "0.499", "1/2", "0.501", "0.9"}) {
    Model m = parse_case(squeeze(mu, "1"), "<route test>");
    Analysis a = analyze(m);
    InternalForceResult alone = judge_internal_force(m, wrench_data(m));
    EXPECT_EQ(a.internal_force.verdict, alone.verdict) << mu;
    EXPECT_EQ(a.internal_force.hull_may, alone.hull_may) << mu;
    // Without P the hull side cannot have used P's facets.
    EXPECT_NE(alone.hull_method, InternalForceHullMethod::polyhedron_facets) << mu;
  }
  // Below the threshold with P available, P's facets decide on the hull side.
  Model m = parse_case(squeeze("0.3", "1"), "<route test>");
  Analysis a = analyze(m);
  ASSERT_EQ(a.internal_force.verdict, InternalForceVerdict::never);
  EXPECT_EQ(a.internal_force.hull_method, InternalForceHullMethod::polyhedron_facets);
}

TEST(InternalForceHull, PFacetsAreNotUsedWhenW0IsNotAmongItsRays) {
  // Matrix mode with W0 != W: P = Q_known + orthant is pointed (its facet
  // normals span R^3), but W0 = {e1, -e1} gives "may" (e1 - e1 = 0).  P's
  // facets say nothing about W0's cone; both methods must say "may".
  const char* text = R"({"name": "w0 differs", "matrix": {
      "W0": [[1, -1], [0, 0], [0, 0]],
      "W": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
      "Q_known": ["-1", "-1", "-1"]}})";
  Model m = parse_case(text, "<matrix>");
  Analysis a = analyze(m);
  EXPECT_EQ(a.internal_force.verdict, InternalForceVerdict::may);
  EXPECT_TRUE(a.internal_force.hull_may);
}
