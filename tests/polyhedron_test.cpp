// build_polyhedron on polyhedra whose facets are known by hand.
#include "wrenchcert/polyhedron.h"
#include "hull/origin_in_hull.h"

#include <gtest/gtest.h>

using namespace wrenchcert;
using namespace wrenchcert::internal;  // white-box tests of internal helpers

namespace {

// A force-controlled part whose image is the segment [-1, 1] e_axis:
// k = (k1, k2) >= 0, k1 + k2 = 1, wrench = (k1 - k2) e_axis.
ForceControlledPart segment(int n, int axis) {
  ForceControlledPart p;
  p.A = RMat(1, 2);
  p.A(0, 0) = p.A(0, 1) = 1;
  p.tau = {1};
  p.GC = RMat(static_cast<std::size_t>(n), 2);
  p.GC(static_cast<std::size_t>(axis), 0) = 1;
  p.GC(static_cast<std::size_t>(axis), 1) = -1;
  return p;
}

WrenchData empty_data(int n) {
  WrenchData d;
  d.n = n;
  d.q_known = RVec(static_cast<std::size_t>(n));
  return d;
}

}  // namespace

TEST(NonnegativeSolutions, SimplexAndRays) {
  RMat a(1, 3);
  a(0, 0) = 1;
  a(0, 1) = 2;
  a(0, 2) = 0;  // third variable is free: a ray
  auto k = nonnegative_solutions(a, {2});
  ASSERT_TRUE(k.has_value());
  EXPECT_EQ(k->vertices.size(), 2u);  // (2,0,0) and (0,1,0)
  ASSERT_EQ(k->rays.size(), 1u);
  EXPECT_EQ(k->rays[0], (RVec{0, 0, 1}));
  EXPECT_FALSE(nonnegative_solutions(a, {-1}).has_value());  // k >= 0 cannot reach -1
}

TEST(BuildPolyhedron, CubeFromThreeSegments) {
  // Minkowski sum of three segments = the cube [-1,1]^3 + q: 6 facets, 8 vertices.
  WrenchData d = empty_data(3);
  d.q_known = {Rational(1, 2), 0, 0};
  for (int ax = 0; ax < 3; ++ax) d.force_controlled.push_back(segment(3, ax));
  Polyhedron P = build_polyhedron(d);
  EXPECT_FALSE(P.empty);
  EXPECT_TRUE(P.bounded);
  EXPECT_EQ(P.dimension, 3);
  ASSERT_EQ(P.facets.size(), 6u);
  EXPECT_EQ(P.vertices.size(), 8u);
  // Facets (canonical order: lexicographic normals): -x <= 1/2, -y <= 1, -z <= 1, z <= 1, y <= 1, x <= 3/2.
  EXPECT_EQ(P.facets[0].a, (RVec{-1, 0, 0}));
  EXPECT_EQ(P.facets[0].b, Rational(1, 2));
  EXPECT_EQ(P.facets[5].a, (RVec{1, 0, 0}));
  EXPECT_EQ(P.facets[5].b, Rational(3, 2));
}

TEST(BuildPolyhedron, SquareInR3IsLowerDimensional) {
  WrenchData d = empty_data(3);
  d.force_controlled.push_back(segment(3, 0));
  d.force_controlled.push_back(segment(3, 1));
  Polyhedron P = build_polyhedron(d);
  EXPECT_EQ(P.dimension, 2);
  ASSERT_EQ(P.equations.size(), 1u);
  EXPECT_EQ(P.equations[0].a, (RVec{0, 0, 1}));
  EXPECT_EQ(P.equations[0].b, 0);
  EXPECT_EQ(P.facets.size(), 4u);  // the square's 4 edges, normals in the plane
  for (const auto& f : P.facets) EXPECT_EQ(f.a[2], 0);
}

TEST(BuildPolyhedron, ConeWithLineality) {
  // Rays +x, -x, +y: a half-space y >= 0 (through q = (0, -1, 0)... in R^2 x {0}) -> here n = 2.
  WrenchData d = empty_data(2);
  d.q_known = {0, -1};
  d.free.push_back({0, 0, {1, 0}});
  d.free.push_back({0, 1, {-1, 0}});
  d.free.push_back({0, 2, {0, 1}});
  Polyhedron P = build_polyhedron(d);
  EXPECT_EQ(P.lineality.size(), 1u);
  ASSERT_EQ(P.facets.size(), 1u);
  EXPECT_EQ(P.facets[0].a, (RVec{0, -1}));  // -y <= 1
  EXPECT_EQ(P.facets[0].b, 1);
  EXPECT_FALSE(P.bounded);
}

TEST(BuildPolyhedron, WholeSpace) {
  WrenchData d = empty_data(2);
  for (RVec r : {RVec{1, 0}, RVec{0, 1}, RVec{-1, -1}}) d.free.push_back({0, 0, r});
  Polyhedron P = build_polyhedron(d);
  EXPECT_TRUE(P.whole_space());
  EXPECT_EQ(P.lineality.size(), 2u);
}

TEST(BuildPolyhedron, EmptyNamesTheContact) {
  WrenchData d = empty_data(2);
  ForceControlledPart p;
  p.contact = 4;
  p.A = RMat(1, 1);
  p.A(0, 0) = 1;
  p.tau = {-1};
  p.GC = RMat(2, 1);
  d.force_controlled.push_back(p);
  Polyhedron P = build_polyhedron(d);
  EXPECT_TRUE(P.empty);
  EXPECT_EQ(P.empty_contact, 4);
}

TEST(BuildPolyhedron, CoplanarGeneratorsMergeIntoOneFacet) {
  // A square pyramid apex up: rays (+-1, +-1, 1) -> 4 facets, plus 5 extra
  // rays inside one face (coplanar): still 4 facets.
  WrenchData d = empty_data(3);
  for (int sx : {-1, 1})
    for (int sy : {-1, 1}) d.free.push_back({0, 0, {sx, sy, 1}});
  for (int i = 1; i <= 5; ++i) d.free.push_back({0, 0, {Rational(2 * i - 6, 5), 1, 1}});  // on the face y = z
  Polyhedron P = build_polyhedron(d);
  EXPECT_EQ(P.facets.size(), 4u);
  EXPECT_EQ(P.dimension, 3);
}

TEST(OriginInConvexHull, Basic) {
  EXPECT_TRUE(origin_in_convex_hull({{1, 0}, {-1, 0}}, 2));           // on a segment
  EXPECT_FALSE(origin_in_convex_hull({{1, 0}, {0, 1}}, 2));
  EXPECT_TRUE(origin_in_convex_hull({{0, 0}}, 2));                    // a zero column
  EXPECT_TRUE(origin_in_convex_hull({{1, 1, 0}, {-1, 0, 0}, {0, -1, 0}}, 3));
  EXPECT_FALSE(origin_in_convex_hull({}, 3));
}
