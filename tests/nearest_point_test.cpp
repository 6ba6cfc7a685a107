// The nearest point of P from its facets (analysis/nearest_point.h,
// nearest_point_from_facets): a float proposal of the tight facets, accepted
// only through the exact KKT conditions.  Checked against a hand derivation
// (docs/derivations.md, "Nearest point of a half-space in the metric M^-1")
// and against the exact QP over P's generators (CGAL's QP solver), which is
// an independent route to the same unique optimum.
#include "analysis/nearest_point.h"

#include "wrenchcert/linalg.h"
#include "wrenchcert/polyhedron.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;

namespace {

Generator point(RVec w) { return Generator{true, std::move(w), {}}; }
Generator ray(RVec w) { return Generator{false, std::move(w), {}}; }

RMat diagonal(const std::vector<Rational>& d) {
  RMat m(d.size(), d.size());
  for (std::size_t i = 0; i < d.size(); ++i) m(i, i) = d[i];
  return m;
}

}  // namespace

// P = {w : w1 + w2 >= 2} in R^3 (the point (2, 0, 0), the rays (1, -1, 0),
// (-1, 1, 0), (1, 1, 0), +-e3), M = diag(1, 3, 1): minimising
// q1^2 + q2^2 / 3 + q3^2 on q1 + q2 = 2 gives q = (1/2, 3/2, 0).
TEST(NearestPointFromFacets, HalfSpaceInTheInertiaMetric) {
  Polyhedron P = build_polyhedron_from_generators(
      3, {point({2, 0, 0}), ray({1, -1, 0}), ray({-1, 1, 0}), ray({1, 1, 0}), ray({0, 0, 1}), ray({0, 0, -1})});
  ASSERT_EQ(P.facets.size(), 1u);
  auto q = nearest_point_from_facets(P, diagonal({1, 3, 1}));
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(*q, (RVec{Rational(1, 2), Rational(3, 2), 0}));
}

// The same half-space inside the plane w3 = 1 (an equation): the nearest
// point of {w1 + w2 >= 2, w3 = 1} is (1/2, 3/2, 1), since w3 is fixed and
// the metric is diagonal.
TEST(NearestPointFromFacets, LowerDimensionalP) {
  Polyhedron P = build_polyhedron_from_generators(3, {point({2, 0, 1}), ray({1, -1, 0}), ray({-1, 1, 0}), ray({1, 1, 0})});
  ASSERT_EQ(P.equations.size(), 1u);
  auto q = nearest_point_from_facets(P, diagonal({1, 3, 1}));
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(*q, (RVec{Rational(1, 2), Rational(3, 2), 1}));
}

// The square [1, 2]^2 with M = I: the nearest point is (1, 1), where the
// facets w1 >= 1 and w2 >= 1 are tight.  Wrong proposals are refused: w1 >= 1
// alone gives (1, 0), outside P; w1 <= 2 alone gives (2, 0) with a negative
// multiplier (and outside P).
TEST(NearestPointFromFacets, WrongProposalsAreRefused) {
  Polyhedron P = build_polyhedron_from_generators(2, {point({1, 1}), point({2, 1}), point({1, 2}), point({2, 2})});
  ASSERT_EQ(P.facets.size(), 4u);
  std::vector<std::size_t> low, high;
  for (std::size_t i = 0; i < P.facets.size(); ++i) {
    const Facet& f = P.facets[i];
    if (f.b == -1 && (f.a == RVec{-1, 0} || f.a == RVec{0, -1})) low.push_back(i);
    if (f.a == RVec{1, 0} && f.b == 2) high.push_back(i);
  }
  ASSERT_EQ(low.size(), 2u);
  ASSERT_EQ(high.size(), 1u);
  const RMat I = RMat::identity(2);
  auto q = nearest_point_kkt(P, I, low);
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(*q, (RVec{1, 1}));
  EXPECT_FALSE(nearest_point_kkt(P, I, {low[0]}).has_value());
  EXPECT_FALSE(nearest_point_kkt(P, I, high).has_value());
  EXPECT_FALSE(nearest_point_kkt(P, I, {}).has_value());
  auto fast = nearest_point_from_facets(P, I);
  ASSERT_TRUE(fast.has_value());
  EXPECT_EQ(*fast, (RVec{1, 1}));
}

// z1's program min |K^-1 Q|_1 over P, K = I: on {w1 + 2 w2 >= 2} (a line
// along e3) the only minimiser is (0, 1, 0) with value 1 (moving weight to
// w1 costs twice as much, any w3 adds |w3|).  On {w1 + w2 >= 2} every point
// of the segment from (2, 0, 0) to (0, 2, 0) is optimal: no unique optimum,
// so the facet route must decline.
TEST(NearestPointZ1FromFacets, UniqueOptimumOrNothing) {
  const RMat I = RMat::identity(3);
  Polyhedron P = build_polyhedron_from_generators(
      3, {point({2, 0, 0}), ray({2, -1, 0}), ray({-2, 1, 0}), ray({1, 1, 0}), ray({0, 0, 1}), ray({0, 0, -1})});
  ASSERT_EQ(P.facets.size(), 1u);
  auto u = nearest_point_z1_from_facets(P, I);
  ASSERT_TRUE(u.has_value());
  EXPECT_EQ(u->u, (RVec{0, 1, 0}));
  EXPECT_EQ(u->value, 1);
  Polyhedron Q = build_polyhedron_from_generators(
      3, {point({2, 0, 0}), ray({1, -1, 0}), ray({-1, 1, 0}), ray({1, 1, 0}), ray({0, 0, 1}), ray({0, 0, -1})});
  EXPECT_FALSE(nearest_point_z1_from_facets(Q, I).has_value());
}

// The origin in P: no facet is tight at the optimum 0, nothing to propose.
TEST(NearestPointFromFacets, OriginInsideGivesNothing) {
  Polyhedron P = build_polyhedron_from_generators(2, {point({-1, -1}), point({1, -1}), point({0, 2})});
  EXPECT_FALSE(nearest_point_from_facets(P, RMat::identity(2)).has_value());
}

// Random polytopes and polyhedra (n = 3 and 6, with and without rays,
// lineality and equations) and random positive definite metrics: whenever
// the facet route answers, it equals the QP's point, and it answers on
// nearly all of them (otherwise the fast path would be dead code).
TEST(NearestPointFromFacets, EqualsTheExactQp) {
  std::mt19937 rng(1312);
  auto small = [&](int lo, int hi) { return static_cast<long>(lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1))); };
  int compared = 0, answered = 0, answered_z1 = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const std::size_t n = trial % 2 ? 6 : 3;
    const int shape = trial % 4;  // 0: polytope, 1: rays, 2: a line, 3: in a hyperplane
    std::vector<Generator> g;
    const int points = 3 + static_cast<int>(rng() % 6), rays = shape == 0 ? 0 : 2 + static_cast<int>(rng() % 5);
    for (int i = 0; i < points; ++i) {
      RVec w(n);
      for (std::size_t j = 0; j < n; ++j) w[j] = Rational(small(-6, 6), small(1, 3));
      w[0] += 9;  // away from the origin
      if (shape == 3) w[n - 1] = 2;
      g.push_back(point(w));
    }
    for (int i = 0; i < rays; ++i) {
      RVec w(n);
      for (std::size_t j = 0; j < n; ++j) w[j] = small(-3, 3);
      w[0] = small(0, 4);
      if (shape == 3) w[n - 1] = 0;
      g.push_back(ray(w));
    }
    if (shape == 2) {  // a line d, -d orthogonal to e1
      RVec d(n);
      for (std::size_t j = 1; j < n; ++j) d[j] = small(-2, 2);
      d[1] = 1;
      g.push_back(ray(d));
      g.push_back(ray(Rational(-1) * d));
    }
    Polyhedron P = build_polyhedron_from_generators(static_cast<int>(n), g);
    if (P.whole_space()) continue;
    // M = B B^T + I with a small integer B: symmetric positive definite.
    RMat B(n, n);
    for (auto& x : B.data) x = small(-2, 2);
    RMat M = B * B.transposed();
    for (std::size_t i = 0; i < n; ++i) M(i, i) += 1;
    // Only non-equilibrium cases (origin outside P) are asked of the route.
    bool outside = false;
    for (const auto& f : P.facets) outside = outside || f.b < 0;
    for (const auto& e : P.equations) outside = outside || e.b != 0;
    if (!outside) continue;
    const RMat Minv = inverse(M);
    ProgramSolution s = nearest_point_program(P, &Minv, nullptr);
    const RVec expected(s.x.begin(), s.x.begin() + static_cast<long>(n));
    ++compared;
    if (auto q = nearest_point_from_facets(P, M)) {
      ++answered;
      EXPECT_EQ(*q, expected) << "trial " << trial;
    }
    // z1's l1 program with K = B + 5 I (nonsingular: diagonally dominant).
    RMat K = B;
    for (std::size_t i = 0; i < n; ++i) K(i, i) += 5 * static_cast<long>(n);
    const RMat Kinv = inverse(K);
    ProgramSolution s1 = nearest_point_program(P, nullptr, &Kinv);
    if (auto u = nearest_point_z1_from_facets(P, K)) {
      ++answered_z1;
      EXPECT_EQ(K * u->u, RVec(s1.x.begin(), s1.x.begin() + static_cast<long>(n))) << "trial " << trial;
      EXPECT_EQ(u->value, s1.value) << "trial " << trial;
    }
  }
  EXPECT_GE(compared, 60);
  EXPECT_GE(answered * 10, compared * 9) << answered << " of " << compared;
  // Ties are common in the l1 geometry of small integers: the route must
  // still prove a unique optimum on a good share.
  EXPECT_GE(answered_z1 * 4, compared * 3) << answered_z1 << " of " << compared;
}
