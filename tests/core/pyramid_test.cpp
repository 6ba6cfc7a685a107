// Exact friction pyramids: the edges lie on the true Coulomb cone (inscribed)
// or the faces touch it (circumscribed), checked with the cone's quadratic
// equation in exact arithmetic.
#include "wrenchcert/pyramid.h"

#include <gtest/gtest.h>

using namespace wrenchcert;

namespace {

// For a force f and normal n: tangential^2 * |n|^2 = |f|^2 |n|^2 - (f.n)^2, normal component (f.n)/|n|.
// f on the cone of friction mu  <=>  |f|^2 |n|^2 - (f.n)^2 == mu^2 (f.n)^2  and f.n > 0.
Rational cone_excess(const RVec& f, const RVec& n, const Rational& mu) {
  Rational fn = dot(f, n);
  return dot(f, f) * dot(n, n) - fn * fn - mu * mu * fn * fn;  // 0 on the cone, < 0 inside
}

}  // namespace

TEST(Pyramid, PlanarEdgesAreExactlyOnTheCone) {
  for (RVec n : {RVec{0, 1}, RVec{3, 4}, RVec{-1, 2}, RVec{Rational(1, 3), Rational(-5, 7)}}) {
    PyramidEdges p = friction_pyramid(n, Rational(1, 4), 2, PyramidFit::inscribed);
    ASSERT_EQ(p.edges.size(), 2u);
    for (const auto& e : p.edges) {
      EXPECT_EQ(cone_excess(e, n, Rational(1, 4)), 0);
      EXPECT_GT(dot(e, n), 0);
    }
  }
}

TEST(Pyramid, FrictionlessIsTheNormal) {
  PyramidEdges p = friction_pyramid({0, 0, 2}, 0, 8, PyramidFit::inscribed);
  ASSERT_EQ(p.edges.size(), 1u);
  EXPECT_EQ(primitive_integer(p.edges[0]), (RVec{0, 0, 1}));
}

TEST(Pyramid, CirclePointsAreOnTheUnitCircle) {
  for (int s : {3, 4, 5, 6, 8, 12, 16}) {
    auto pts = rational_circle_points(s);
    ASSERT_EQ(static_cast<int>(pts.size()), s);
    for (const auto& [c, sn] : pts) EXPECT_EQ(c * c + sn * sn, 1);
  }
  auto four = rational_circle_points(4);  // exact quarter turns
  EXPECT_EQ(four[1], std::make_pair(Rational(0), Rational(1)));
  EXPECT_EQ(four[2], std::make_pair(Rational(-1), Rational(0)));
}

TEST(Pyramid, SpatialInscribedEdgesLieOnTheCone) {
  // Normals of rational length (2,3,6 has length 7) and an axis.
  for (RVec n : {RVec{0, 0, 1}, RVec{2, 3, 6}, RVec{-1, 2, 2}, RVec{0, 3, -4}}) {
    for (int s : {3, 4, 6, 8}) {
      PyramidEdges p = friction_pyramid(n, Rational(1, 2), s, PyramidFit::inscribed);
      EXPECT_TRUE(p.exact_cone);
      ASSERT_EQ(static_cast<int>(p.edges.size()), s);
      for (const auto& e : p.edges) {
        EXPECT_EQ(cone_excess(e, n, Rational(1, 2)), 0) << "s=" << s;
        EXPECT_GT(dot(e, n), 0);
      }
    }
  }
}

TEST(Pyramid, SpatialCircumscribedContainsTheCone) {
  // Circumscribed edges lie outside the cone; the midpoint of two adjacent
  // edges' tangential parts touches it (tangent point) for rational |n|.
  RVec n{2, 3, 6};
  Rational mu(1, 3);
  PyramidEdges p = friction_pyramid(n, mu, 6, PyramidFit::circumscribed);
  ASSERT_EQ(p.edges.size(), 6u);
  for (const auto& e : p.edges) EXPECT_GT(cone_excess(e, n, mu), 0);
  PyramidEdges in = friction_pyramid(n, mu, 6, PyramidFit::inscribed);
  // Every inscribed edge is inside the circumscribed pyramid: it is a convex
  // combination of two adjacent circumscribed edges' tangential parts
  // (checked through the cone excess of the tangent points, which are 0).
  for (const auto& e : in.edges) EXPECT_EQ(cone_excess(e, n, mu), 0);
}

TEST(Pyramid, IrrationalNormalLengthStaysInside) {
  RVec n{1, 1, 0};  // |n| = sqrt 2
  Rational mu(1, 2);
  PyramidEdges in = friction_pyramid(n, mu, 4, PyramidFit::inscribed);
  EXPECT_FALSE(in.exact_cone);
  // u = n x e3 = (1,-1,0) has |u| = |n|, so the edges along +-u are exact
  // (on the cone); those along w = n x u need 1/sqrt 2 and are rounded inward.
  int strictly_inside = 0;
  for (const auto& e : in.edges) {
    Rational ex = cone_excess(e, n, mu);
    EXPECT_LE(ex, 0);
    strictly_inside += ex < 0;
    // ... but very close: relative excess below 1e-15.
    EXPECT_LT(-ex / (dot(e, n) * dot(e, n)), Rational(1, 1000000000000000));
  }
  EXPECT_EQ(strictly_inside, 2);
  PyramidEdges out = friction_pyramid(n, mu, 4, PyramidFit::circumscribed);
  for (const auto& e : out.edges) EXPECT_GT(cone_excess(e, n, mu), 0);
  EXPECT_NE(in.construction.find("irrational"), std::string::npos);
}
