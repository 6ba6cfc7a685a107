// Self-test of the independent oracle: hand-derived examples (derivations in
// the comments) plus brute_force_hrep == cdd_hrep and the two measure
// implementations against each other on random small integer inputs.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string>

#include "oracle.h"

using oracle::HRep;
using oracle::Halfspace;
using oracle::Mat;
using oracle::Measure;
using oracle::Q;
using oracle::Vec;

namespace {

Q q(const char* s) {
  Q r(s);
  r.canonicalize();
  return r;
}
Vec V(std::initializer_list<long> xs) {
  Vec v;
  for (long x : xs) v.push_back(Q(x));
  return v;
}
Vec VQ(std::initializer_list<const char*> xs) {
  Vec v;
  for (const char* x : xs) v.push_back(q(x));
  return v;
}
Halfspace H(std::initializer_list<long> a, const char* b) { return Halfspace{V(a), q(b)}; }
Mat I3() { return Mat{V({1, 0, 0}), V({0, 1, 0}), V({0, 0, 1})}; }
Mat Diag(const Vec& d) {
  Mat M(d.size(), Vec(d.size(), Q(0)));
  for (size_t i = 0; i < d.size(); ++i) M[i][i] = d[i];
  return M;
}
Measure Meas(int sign, const char* sq) { return Measure{sign, q(sq), false}; }

// Both H-rep routes must agree with the hand-derived expectation.
void expect_hrep(const std::vector<Vec>& pts, const std::vector<Vec>& rays, int n,
                 const HRep& expected) {
  const HRep bf = oracle::brute_force_hrep(pts, rays, n);
  const HRep cd = oracle::cdd_hrep(pts, rays, n);
  EXPECT_EQ(bf, expected) << "brute force:\n" << oracle::to_string(bf) << "\nexpected:\n"
                          << oracle::to_string(expected);
  EXPECT_EQ(cd, expected) << "cdd:\n" << oracle::to_string(cd) << "\nexpected:\n"
                          << oracle::to_string(expected);
}

HRep make(int dim, std::vector<Halfspace> facets, std::vector<Halfspace> eqs = {}) {
  HRep h;
  h.dim = dim;
  h.facets = std::move(facets);
  h.equations = std::move(eqs);
  return h;
}

// All four measure routes (HRep and generator based) must agree.
void expect_z(const std::vector<Vec>& pts, const std::vector<Vec>& rays, const Mat& M,
              const Measure& expected) {
  const HRep h = oracle::cdd_hrep(pts, rays, static_cast<int>(pts[0].size()));
  const Measure a = oracle::z_measure(h, M), b = oracle::z_measure_gen(h, pts, rays, M);
  EXPECT_EQ(oracle::z_measure_facets(h, M), expected);
  EXPECT_EQ(a, expected) << oracle::to_string(a) << " vs " << oracle::to_string(expected);
  EXPECT_EQ(b, expected) << oracle::to_string(b) << " vs " << oracle::to_string(expected);
}
void expect_z1(const std::vector<Vec>& pts, const std::vector<Vec>& rays, const Vec& Md,
               const Measure& expected) {
  const HRep h = oracle::cdd_hrep(pts, rays, static_cast<int>(pts[0].size()));
  const Measure a = oracle::z1_measure(h, Md), b = oracle::z1_measure_gen(h, pts, rays, Md);
  EXPECT_EQ(oracle::z1_measure_facets(h, Md), expected);
  EXPECT_EQ(a, expected) << oracle::to_string(a) << " vs " << oracle::to_string(expected);
  EXPECT_EQ(b, expected) << oracle::to_string(b) << " vs " << oracle::to_string(expected);
}

std::vector<Vec> box(long lo0, long hi0, long lo1, long hi1, long lo2, long hi2) {
  std::vector<Vec> p;
  for (long x : {lo0, hi0})
    for (long y : {lo1, hi1})
      for (long z : {lo2, hi2}) p.push_back(V({x, y, z}));
  return p;
}

}  // namespace

// ---------------------------------------------------------------- linear algebra
TEST(OracleLA, NullspaceSolveInverse) {
  // x + y + z = 0 has a 2-dim nullspace.
  EXPECT_EQ(oracle::la::nullspace(Mat{V({1, 1, 1})}, 3).size(), 2u);
  // [[2,1],[1,3]] x = [3,5]  ->  x = (4/5, 7/5)
  const auto x = oracle::la::solve_unique(Mat{V({2, 1}), V({1, 3})}, V({3, 5}), 2);
  ASSERT_TRUE(x);
  EXPECT_EQ(*x, VQ({"4/5", "7/5"}));
  EXPECT_FALSE(oracle::la::solve_unique(Mat{V({1, 1}), V({2, 2})}, V({1, 3}), 2));  // inconsistent
  EXPECT_FALSE(oracle::la::solve_unique(Mat{V({1, 1})}, V({1}), 2));                // not unique
  // inverse of [[2,1],[1,2]] = (1/3)[[2,-1],[-1,2]]
  EXPECT_EQ(oracle::la::inverse(Mat{V({2, 1}), V({1, 2})}),
            (Mat{VQ({"2/3", "-1/3"}), VQ({"-1/3", "2/3"})}));
  // (1/2, -3/4) -> (2, -3): factor 4
  EXPECT_EQ(oracle::la::primitive_factor(VQ({"1/2", "-3/4"})), Q(4));
  EXPECT_EQ(oracle::la::primitive_factor(V({4, 6})), q("1/2"));
}

// ---------------------------------------------------------------- H-reps
TEST(OracleHRep, CentredCube) {
  // Cube [-1/2,1/2]^3 (unit cube, centre moved to the origin): facets
  // +-e_i.x <= 1/2.  Sorted lexicographically by a: (-1,0,0) < (0,-1,0) <
  // (0,0,-1) < (0,0,1) < (0,1,0) < (1,0,0).
  std::vector<Vec> pts;
  for (const char* x : {"-1/2", "1/2"})
    for (const char* y : {"-1/2", "1/2"})
      for (const char* z : {"-1/2", "1/2"}) pts.push_back(VQ({x, y, z}));
  pts.push_back(V({0, 0, 0}));  // an interior point: must not matter
  expect_hrep(pts, {}, 3,
              make(3, {H({-1, 0, 0}, "1/2"), H({0, -1, 0}, "1/2"), H({0, 0, -1}, "1/2"),
                       H({0, 0, 1}, "1/2"), H({0, 1, 0}, "1/2"), H({1, 0, 0}, "1/2")}));
}

TEST(OracleHRep, ConeWithOffsetApex) {
  // apex (0,0,-1) + cone{(+-1,0,1),(0,+-1,1)}.  The face through rays
  // (1,0,1),(0,1,1) has normal (1,0,1)x(0,1,1) = (-1,-1,1), outward (1,1,-1)
  // (it gives -2 on the other rays).  By symmetry the facets are
  // (+-1,+-1,-1).x <= b, b = a.apex = 1.
  const std::vector<Vec> rays{V({1, 0, 1}), V({-1, 0, 1}), V({0, 1, 1}), V({0, -1, 1})};
  expect_hrep({V({0, 0, -1})}, rays, 3,
              make(3, {H({-1, -1, -1}, "1"), H({-1, 1, -1}, "1"), H({1, -1, -1}, "1"),
                       H({1, 1, -1}, "1")}));
}

TEST(OracleHRep, SlabWithLineality) {
  // square {0} x [-1,1]^2 swept along +-e1: an infinite prism, facets
  // +-e2.x <= 1, +-e3.x <= 1, lineality e1.
  const std::vector<Vec> pts{V({0, -1, -1}), V({0, 1, -1}), V({0, -1, 1}), V({0, 1, 1})};
  expect_hrep(pts, {V({1, 0, 0}), V({-1, 0, 0})}, 3,
              make(3, {H({0, -1, 0}, "1"), H({0, 0, -1}, "1"), H({0, 0, 1}, "1"),
                       H({0, 1, 0}, "1")}));
  // a true slab -1 <= x3 <= 1 (rays +-e1, +-e2): only two facets
  expect_hrep({V({0, 0, -1}), V({0, 0, 1})},
              {V({1, 0, 0}), V({-1, 0, 0}), V({0, 1, 0}), V({0, -1, 0})}, 3,
              make(3, {H({0, 0, -1}, "1"), H({0, 0, 1}, "1")}));
}

TEST(OracleHRep, TriangleInR3) {
  // conv{e1,e2,e3}: aff hull x+y+z = 1, direction space L = {sum v = 0}.
  // Edge e1e2: normal in L orthogonal to e1-e2: (1,1,-2), value 1 on the
  // edge, -2 at e3 -> (1,1,-2).x <= 1; likewise for the other edges.
  expect_hrep({V({1, 0, 0}), V({0, 1, 0}), V({0, 0, 1})}, {}, 3,
              make(2, {H({-2, 1, 1}, "1"), H({1, -2, 1}, "1"), H({1, 1, -2}, "1")},
                   {H({1, 1, 1}, "1")}));
  // conv{(1,0,0),(0,1,0),(-1,-1,0)} in the plane x3 = 0 (RREF eq (0,0,1).x=0).
  // Edge (1,0,0)-(0,1,0): (1,1,0).x <= 1 (third vertex gives -2).
  // Edge (0,1,0)-(-1,-1,0), direction (1,2,0): normal +-(2,-1,0); (1,0,0)
  //   gives 2 > -1 for (2,-1,0), so outward is (-2,1,0), b = 1.
  // Edge (1,0,0)-(-1,-1,0), direction (2,1,0): (1,-2,0), b = 1 ((0,1,0) gives -2).
  expect_hrep({V({1, 0, 0}), V({0, 1, 0}), V({-1, -1, 0})}, {}, 3,
              make(2, {H({-2, 1, 0}, "1"), H({1, -2, 0}, "1"), H({1, 1, 0}, "1")},
                   {H({0, 0, 1}, "0")}));
  // A segment: conv{(0,0,0),(2,2,2)}.  L = span(1,1,1); eqs: RREF of
  // {x - z = 0, y - z = 0}; facets (-1,-1,-1).x <= 0 and (1,1,1).x <= 6.
  expect_hrep({V({0, 0, 0}), V({2, 2, 2}), V({1, 1, 1})}, {}, 3,
              make(1, {H({-1, -1, -1}, "0"), H({1, 1, 1}, "6")},
                   {H({1, 0, -1}, "0"), H({0, 1, -1}, "0")}));
  // A single (repeated) point (1/2, 3, -1): three equations, no facets.
  // RREF rows e_i.x = p_i; scaling e1 row is already primitive, b = 1/2.
  expect_hrep({VQ({"1/2", "3", "-1"}), VQ({"1/2", "3", "-1"})}, {}, 3,
              make(0, {}, {Halfspace{V({1, 0, 0}), q("1/2")}, H({0, 1, 0}, "3"),
                           H({0, 0, 1}, "-1")}));
}

TEST(OracleHRep, WholeSpaceAndHalfspace) {
  const std::vector<Vec> pm{V({1, 0, 0}), V({-1, 0, 0}), V({0, 1, 0}),
                            V({0, -1, 0}), V({0, 0, 1}), V({0, 0, -1})};
  expect_hrep({V({5, -7, 2})}, pm, 3, make(3, {}));
  // positively spanning set of 4 rays
  expect_hrep({V({0, 0, 0})}, {V({1, 0, 0}), V({0, 1, 0}), V({0, 0, 1}), V({-1, -1, -1})}, 3,
              make(3, {}));
  // halfspace x1 + 2x2 + 3x3 >= 6: point (6,0,0), ray (1,2,3), lineality
  // +-(2,-1,0), +-(3,0,-1) -> single facet (-1,-2,-3).x <= -6
  expect_hrep({V({6, 0, 0})},
              {V({1, 2, 3}), V({2, -1, 0}), V({-2, 1, 0}), V({3, 0, -1}), V({-3, 0, 1})}, 3,
              make(3, {H({-1, -2, -3}, "-6")}));
}

TEST(OracleHRep, CanonicalizeProjectsNormalsOntoDirectionSpace) {
  // Triangle conv{e1,e2,e3} described with a non-projected normal:
  // (1,1,-2) + 5*(1,1,1) = (6,6,3), b = 1 + 5*1 = 6; primitive: (2,2,1).x <= 2.
  HRep raw;
  raw.equations = {H({2, 2, 2}, "2")};
  raw.facets = {H({2, 2, 1}, "2"), H({1, -2, 1}, "1"), H({-2, 1, 1}, "1"), H({0, 0, 0}, "1")};
  EXPECT_EQ(oracle::canonicalize(raw, 3),
            make(2, {H({-2, 1, 1}, "1"), H({1, -2, 1}, "1"), H({1, 1, -2}, "1")},
                 {H({1, 1, 1}, "1")}));
  HRep bad;
  bad.equations = {H({1, 0, 0}, "0"), H({2, 0, 0}, "1")};
  EXPECT_TRUE(oracle::canonicalize(bad, 3).empty);
}

// ---------------------------------------------------------------- z and z1
TEST(OracleMeasure, InteriorCube) {
  // centred cube, facets +-e_i.x <= 1/2: z^2 = b^2/(a^T M a) = (1/4)/M_ii.
  std::vector<Vec> pts;
  for (const char* x : {"-1/2", "1/2"})
    for (const char* y : {"-1/2", "1/2"})
      for (const char* z : {"-1/2", "1/2"}) pts.push_back(VQ({x, y, z}));
  expect_z(pts, {}, I3(), Meas(+1, "1/4"));
  expect_z1(pts, {}, V({1, 1, 1}), Meas(+1, "1/4"));
  // M = diag(1,4,9): z^2 = min(1/4, 1/16, 1/36) = 1/36; z1^2 = b^2/max a_i^2 M_ii, same.
  expect_z(pts, {}, Diag(V({1, 4, 9})), Meas(+1, "1/36"));
  expect_z1(pts, {}, V({1, 4, 9}), Meas(+1, "1/36"));
  // non-diagonal M = [[2,1,0],[1,2,0],[0,0,1]]: a^T M a = M_ii = 2,2,1 -> 1/8.
  expect_z(pts, {}, Mat{V({2, 1, 0}), V({1, 2, 0}), V({0, 0, 1})}, Meas(+1, "1/8"));
  // the uncentred unit cube [0,1]^3 has the origin at a vertex: z = 0
  expect_z(box(0, 1, 0, 1, 0, 1), {}, I3(), Meas(0, "0"));
  expect_z1(box(0, 1, 0, 1, 0, 1), {}, V({1, 1, 1}), Meas(0, "0"));
}

TEST(OracleMeasure, InteriorSimplexDiagonalM) {
  // Simplex {x1+x2+x3 <= 1, x_i >= -1}: vertices (-1,-1,-1), (3,-1,-1), ...
  // M = diag(1,2,3): z^2 = min(1/(1+2+3), 1/1, 1/2, 1/3) = 1/6;
  // z1^2 = min(1/max(1,2,3), 1/1, 1/2, 1/3) = 1/3.  M = I: z^2 = 1/3, z1^2 = 1.
  const std::vector<Vec> pts{V({-1, -1, -1}), V({3, -1, -1}), V({-1, 3, -1}), V({-1, -1, 3})};
  expect_z(pts, {}, Diag(V({1, 2, 3})), Meas(+1, "1/6"));
  const HRep h = oracle::cdd_hrep(pts, {}, 3);
  EXPECT_EQ(oracle::z1_measure(h, V({1, 2, 3})), Meas(+1, "1/3"));
  expect_z(pts, {}, I3(), Meas(+1, "1/3"));
  expect_z1(pts, {}, V({1, 1, 1}), Meas(+1, "1"));
}

TEST(OracleMeasure, Cone) {
  // apex (0,0,-1): facets (+-1,+-1,-1).x <= 1, z^2 = 1/3, z1 = 1 (t e1 hits
  // (1,1,-1).x = t <= 1).
  const std::vector<Vec> rays{V({1, 0, 1}), V({-1, 0, 1}), V({0, 1, 1}), V({0, -1, 1})};
  expect_z({V({0, 0, -1})}, rays, I3(), Meas(+1, "1/3"));
  expect_z1({V({0, 0, -1})}, rays, V({1, 1, 1}), Meas(+1, "1"));
  // apex (0,0,1): P = {x3 >= 1 + |x1| + |x2|}; |Q|^2 >= x3^2 >= 1 and
  // |Q|_1 >= x3 >= 1, both attained at the apex.
  expect_z({V({0, 0, 1})}, rays, I3(), Meas(-1, "1"));
  expect_z1({V({0, 0, 1})}, rays, V({1, 1, 1}), Meas(-1, "1"));
  // apex at the origin: boundary
  expect_z({V({0, 0, 0})}, rays, I3(), Meas(0, "0"));
}

TEST(OracleMeasure, SlabAndWholeSpace) {
  // slab -1 <= x3 <= 1: z^2 = 1/M_33
  const std::vector<Vec> r4{V({1, 0, 0}), V({-1, 0, 0}), V({0, 1, 0}), V({0, -1, 0})};
  expect_z({V({0, 0, -1}), V({0, 0, 1})}, r4, I3(), Meas(+1, "1"));
  expect_z({V({0, 0, -1}), V({0, 0, 1})}, r4, Diag(V({1, 1, 4})), Meas(+1, "1/4"));
  expect_z1({V({0, 0, -1}), V({0, 0, 1})}, r4, V({1, 1, 4}), Meas(+1, "1/4"));
  // slab 2 <= x3 <= 5: outside, nearest point (0,0,2): -2 (squared 4)
  expect_z({V({0, 0, 2}), V({0, 0, 5})}, r4, I3(), Meas(-1, "4"));
  expect_z1({V({0, 0, 2}), V({0, 0, 5})}, r4, V({1, 1, 4}), Meas(-1, "1"));  // |2|/sqrt(4) = 1
  // P = R^3
  std::vector<Vec> r6 = r4;
  r6.push_back(V({0, 0, 1}));
  r6.push_back(V({0, 0, -1}));
  const Measure inf{+1, 0, true};
  expect_z({V({3, 3, 3})}, r6, I3(), inf);
  expect_z1({V({3, 3, 3})}, r6, V({1, 1, 1}), inf);
}

TEST(OracleMeasure, OutsideBoxFaceEdgeVertexRegions) {
  // face region [1,3]x[-1,1]^2: nearest (1,0,0): squared 1; |.|_1 = 1.
  expect_z(box(1, 3, -1, 1, -1, 1), {}, I3(), Meas(-1, "1"));
  expect_z1(box(1, 3, -1, 1, -1, 1), {}, V({1, 1, 1}), Meas(-1, "1"));
  // edge region [1,3]^2x[-1,1]: nearest (1,1,0): squared 2; |.|_1 = 2 -> 4.
  expect_z(box(1, 3, 1, 3, -1, 1), {}, I3(), Meas(-1, "2"));
  expect_z1(box(1, 3, 1, 3, -1, 1), {}, V({1, 1, 1}), Meas(-1, "4"));
  // vertex region [1,3]^3: (1,1,1): squared 3; |.|_1 = 3 -> 9.
  expect_z(box(1, 3, 1, 3, 1, 3), {}, I3(), Meas(-1, "3"));
  expect_z1(box(1, 3, 1, 3, 1, 3), {}, V({1, 1, 1}), Meas(-1, "9"));
  // M = diag(1,4,9), Q^T M^-1 Q = x^2 + y^2/4 + z^2/9, minimised at the same points:
  // face 1, edge 1 + 1/4 = 5/4, vertex 1 + 1/4 + 1/9 = 49/36.
  // z1 weights 1/sqrt(M_ii) = 1, 1/2, 1/3: edge 3/2 -> 9/4, vertex 11/6 -> 121/36.
  const Mat D = Diag(V({1, 4, 9}));
  expect_z(box(1, 3, -1, 1, -1, 1), {}, D, Meas(-1, "1"));
  expect_z(box(1, 3, 1, 3, -1, 1), {}, D, Meas(-1, "5/4"));
  expect_z(box(1, 3, 1, 3, 1, 3), {}, D, Meas(-1, "49/36"));
  expect_z1(box(1, 3, 1, 3, -1, 1), {}, V({1, 4, 9}), Meas(-1, "9/4"));
  expect_z1(box(1, 3, 1, 3, 1, 3), {}, V({1, 4, 9}), Meas(-1, "121/36"));
  // non-diagonal M = [[2,1,0],[1,2,0],[0,0,1]], M^-1 = (1/3)[[2,-1,0],[-1,2,0],[0,0,3]].
  // On the face x = 1 of [1,3]x[-1,1]^2: (2 - 2y + 2y^2)/3 + z^2, minimum at
  // y = 1/2, z = 0: (2 - 1 + 1/2)/3 = 1/2; gradient 2 M^-1 Q = (1,0,0) is
  // the inward normal, so KKT holds.  (= b^2/(a^T M a) = 1/M_11.)
  expect_z(box(1, 3, -1, 1, -1, 1), {}, Mat{V({2, 1, 0}), V({1, 2, 0}), V({0, 0, 1})},
           Meas(-1, "1/2"));
}

TEST(OracleMeasure, OutsideLowerDimensional) {
  // triangle conv{e1,e2,e3}: nearest point (1/3,1/3,1/3), squared 1/3;
  // every point has |Q|_1 = 1.
  const std::vector<Vec> tri{V({1, 0, 0}), V({0, 1, 0}), V({0, 0, 1})};
  expect_z(tri, {}, I3(), Meas(-1, "1/3"));
  expect_z1(tri, {}, V({1, 1, 1}), Meas(-1, "1"));
  // squares in the plane x3 = 1:
  //   [-1,1]^2: nearest (0,0,1) (relative interior) -> 1
  //   [1,3]x[-1,1]: nearest (1,0,1) (relative edge) -> 2
  //   [1,3]^2: nearest (1,1,1) (vertex) -> 3
  auto sq = [](long a, long b, long c, long d) {
    return std::vector<Vec>{V({a, c, 1}), V({a, d, 1}), V({b, c, 1}), V({b, d, 1})};
  };
  expect_z(sq(-1, 1, -1, 1), {}, I3(), Meas(-1, "1"));
  expect_z(sq(1, 3, -1, 1), {}, I3(), Meas(-1, "2"));
  expect_z(sq(1, 3, 1, 3), {}, I3(), Meas(-1, "3"));
  expect_z1(sq(1, 3, -1, 1), {}, V({1, 1, 1}), Meas(-1, "4"));
  // triangle containing the origin in the plane x3 = 0: z = z1 = 0
  const std::vector<Vec> t0{V({1, 0, 0}), V({0, 1, 0}), V({-1, -1, 0})};
  expect_z(t0, {}, I3(), Meas(0, "0"));
  expect_z1(t0, {}, V({1, 1, 1}), Meas(0, "0"));
}

TEST(OracleMeasure, OutsideHalfspace) {
  // P = {a.x >= 6}, a = (1,2,3).  Euclidean: 36/|a|^2 = 36/14 = 18/7.
  // M = diag(1,4,9): 36/(a^T M a) = 36/(1+16+81) = 18/49.
  // z1, M = I: 6/max|a_i| = 2 -> 4.  Mdiag = (1,4,9): substitute
  // u_i = Q_i/sqrt(M_ii): 6/max(a_i sqrt(M_ii)) = 6/9 = 2/3 -> 4/9.
  const std::vector<Vec> pts{V({6, 0, 0})};
  const std::vector<Vec> rays{V({1, 2, 3}), V({2, -1, 0}), V({-2, 1, 0}), V({3, 0, -1}),
                              V({-3, 0, 1})};
  expect_z(pts, rays, I3(), Meas(-1, "18/7"));
  expect_z(pts, rays, Diag(V({1, 4, 9})), Meas(-1, "18/49"));
  expect_z1(pts, rays, V({1, 1, 1}), Meas(-1, "4"));
  expect_z1(pts, rays, V({1, 4, 9}), Meas(-1, "4/9"));
  // outside with Mdiag not a rational square: z1 is irrational -> refuse
  const HRep h = oracle::cdd_hrep(pts, rays, 3);
  EXPECT_THROW(oracle::z1_measure(h, V({2, 1, 1})), std::domain_error);
  // ...but the interior formula is still rational: from point (-6,0,0) the
  // facet is (-1,-2,-3).x <= 6; z1^2 = 36/max(1*2, 4*1, 9*1) = 4.
  EXPECT_EQ(oracle::z1_measure(oracle::cdd_hrep({V({-6, 0, 0})}, rays, 3), V({2, 1, 1})),
            Meas(+1, "4"));
}

TEST(OracleMeasure, SeedExample) {
  // spec section 5, force-controlled robot.  Wrench (fx,fy,m = px fy - py fx).
  // gravity (0,-1,0); robot force (-3/10,0) at (1,1/2): m = -1/2*(-3/10) = 3/20.
  // Q_known = (-3/10, -1, 3/20).  floor (0,-1), edges (+-1/4, 1): m = +-1/4.
  // wall (-1,0), edges (1, +-1/4): m = -+1/4.
  const std::vector<Vec> W0{VQ({"1/4", "1", "1/4"}), VQ({"-1/4", "1", "-1/4"}),
                            VQ({"1", "1/4", "-1/4"}), VQ({"1", "-1/4", "1/4"})};
  const std::vector<Vec> pts{VQ({"-3/10", "-1", "3/20"})};
  expect_z(pts, W0, I3(), Meas(+1, "4489/129200"));
  expect_z1(pts, W0, V({1, 1, 1}), Meas(+1, "4489/115600"));  // (67/340)^2
  EXPECT_FALSE(oracle::origin_in_convex_hull(W0, 3));
  // position-controlled robot: its edges (-1, +-1/4) at (1,1/2), m = 1/2 +- 1/4
  std::vector<Vec> W0p = W0;
  W0p.push_back(VQ({"-1", "1/4", "3/4"}));
  W0p.push_back(VQ({"-1", "-1/4", "1/4"}));
  EXPECT_TRUE(oracle::origin_in_convex_hull(W0p, 3));
  const auto k = oracle::origin_convex_combination(W0p, 3);
  ASSERT_TRUE(k);
  Vec s(3, Q(0));
  Q tot = 0;
  for (size_t j = 0; j < W0p.size(); ++j) {
    EXPECT_GE((*k)[j], 0);
    tot += (*k)[j];
    for (int i = 0; i < 3; ++i) s[i] += (*k)[j] * W0p[j][i];
  }
  EXPECT_EQ(tot, 1);
  EXPECT_EQ(s, V({0, 0, 0}));
}

TEST(OracleInternalForce, Simple) {
  // +-e1 : 1/2 each.  e1, e2 : no.  zero column: yes.
  EXPECT_TRUE(oracle::origin_in_convex_hull({V({1, 0}), V({-1, 0})}, 2));
  EXPECT_FALSE(oracle::origin_in_convex_hull({V({1, 0}), V({0, 1})}, 2));
  EXPECT_TRUE(oracle::origin_in_convex_hull({V({1, 0}), V({0, 0})}, 2));
  // (1,0),(0,1),(-1,-1): 1/3 each.  (1,0),(0,1),(-1,1): 0 not in hull.
  EXPECT_TRUE(oracle::origin_in_convex_hull({V({1, 0}), V({0, 1}), V({-1, -1})}, 2));
  EXPECT_FALSE(oracle::origin_in_convex_hull({V({1, 0}), V({0, 1}), V({-1, 1})}, 2));
  EXPECT_FALSE(oracle::origin_in_convex_hull({}, 2));
}

// ---------------------------------------------------------------- random
namespace {
struct Rng {
  std::mt19937_64 g;  // exact, specified sequence: portable
  explicit Rng(uint64_t s) : g(s) {}
  long in(long lo, long hi) { return lo + static_cast<long>(g() % static_cast<uint64_t>(hi - lo + 1)); }
  Vec vec(int n, long lo, long hi) {
    Vec v;
    for (int i = 0; i < n; ++i) v.push_back(Q(in(lo, hi)));
    return v;
  }
};

struct Case {
  std::vector<Vec> pts, rays;
  int n;
};

Case random_case(uint64_t seed, int idx) {
  Rng r(seed);
  Case c;
  c.n = (idx % 5 == 4) ? 4 : (idx % 3 == 0 ? 2 : 3);
  const int n = c.n;
  const int mode = static_cast<int>(r.in(0, 6));
  const long lim = (mode == 5) ? 1 : 3;
  const int np = static_cast<int>(r.in(1, n == 4 ? 6 : 7));
  const int nr = static_cast<int>(r.in(0, n == 4 ? 2 : 3));
  for (int i = 0; i < np; ++i) c.pts.push_back(r.vec(n, -lim, lim));
  for (int i = 0; i < nr; ++i) c.rays.push_back(r.vec(n, -lim, lim));
  switch (mode) {
    case 1:  // duplicate points and rays
      c.pts.push_back(c.pts[0]);
      c.pts.push_back(c.pts.back());
      if (!c.rays.empty()) c.rays.push_back(c.rays[0]);
      break;
    case 2:  // coplanar: every generator satisfies x_n = x_0 (+1 for points)
      for (Vec& p : c.pts) p[n - 1] = p[0] + 1;
      for (Vec& v : c.rays) v[n - 1] = v[0];
      break;
    case 3:  // lineality: a ray and its negative
      if (c.rays.empty()) c.rays.push_back(r.vec(n, -2, 2));
      {
        Vec m = c.rays[0];
        for (Q& x : m) x = -x;
        c.rays.push_back(m);
      }
      break;
    case 4:  // collinear / single point: all points on a line, no rays
      c.rays.clear();
      {
        const Vec base = c.pts[0], dir = r.vec(n, -2, 2);
        for (Vec& p : c.pts) {
          const long t = r.in(-2, 2);
          for (int i = 0; i < n; ++i) p[i] = base[i] + t * dir[i];
        }
      }
      break;
    case 6:  // zero rays and a point at the origin
      c.rays.push_back(Vec(n, Q(0)));
      c.pts.push_back(Vec(n, Q(0)));
      break;
    default:
      break;
  }
  return c;
}

std::string describe(const Case& c) {
  std::string s = "n=" + std::to_string(c.n) + " points:";
  for (const Vec& p : c.pts) {
    s += " (";
    for (size_t i = 0; i < p.size(); ++i) s += (i ? "," : "") + p[i].get_str();
    s += ")";
  }
  s += " rays:";
  for (const Vec& p : c.rays) {
    s += " (";
    for (size_t i = 0; i < p.size(); ++i) s += (i ? "," : "") + p[i].get_str();
    s += ")";
  }
  return s;
}
}  // namespace

TEST(OracleRandom, BruteForceEqualsCddAndMeasuresAgree) {
  const uint64_t base_seed = 20240611;
  int outside = 0, interior = 0, boundary = 0, lowdim = 0, unbounded_lin = 0;
  for (int idx = 0; idx < 200; ++idx) {
    const uint64_t seed = base_seed + static_cast<uint64_t>(idx);
    const Case c = random_case(seed, idx);
    SCOPED_TRACE("seed=" + std::to_string(seed) + " idx=" + std::to_string(idx) + " " +
                 describe(c));
    const HRep bf = oracle::brute_force_hrep(c.pts, c.rays, c.n);
    const HRep cd = oracle::cdd_hrep(c.pts, c.rays, c.n);
    ASSERT_EQ(bf, cd) << "brute:\n" << oracle::to_string(bf) << "\ncdd:\n" << oracle::to_string(cd);
    for (const Vec& p : c.pts) EXPECT_TRUE(oracle::contains(bf, p));
    if (bf.dim < c.n) ++lowdim;
    if (c.rays.size() > 0) ++unbounded_lin;

    // measures: HRep route vs generator route, M = I and M = diag of squares
    Mat Id(c.n, Vec(c.n, Q(0)));
    Vec ones(c.n, Q(1)), sq(c.n);
    for (int i = 0; i < c.n; ++i) {
      Id[i][i] = 1;
      sq[i] = Q((i + 1) * (i + 1));
    }
    Mat Mnd = oracle::Mat(c.n, Vec(c.n, Q(0)));  // SPD tridiagonal [2 on diag, 1 off]
    for (int i = 0; i < c.n; ++i) {
      Mnd[i][i] = 2;
      if (i + 1 < c.n) Mnd[i][i + 1] = Mnd[i + 1][i] = 1;
    }
    for (const Mat& M : {Id, Mnd}) {
      const Measure a = oracle::z_measure_facets(bf, M), b = oracle::z_measure_gen(bf, c.pts, c.rays, M);
      EXPECT_EQ(a, b) << oracle::to_string(a) << " vs " << oracle::to_string(b);
      if (a.sign < 0) ++outside;
      if (a.sign > 0) ++interior;
      if (a.sign == 0) ++boundary;
    }
    for (const Vec& Md : {ones, sq}) {
      const Measure a = oracle::z1_measure_facets(bf, Md), b = oracle::z1_measure_gen(bf, c.pts, c.rays, Md);
      EXPECT_EQ(a, b) << oracle::to_string(a) << " vs " << oracle::to_string(b);
    }
    // H -> V -> H round trip through cddlib
    const oracle::VRep vr = oracle::cdd_vrep(bf, c.n);
    EXPECT_EQ(oracle::brute_force_hrep(vr.points, vr.rays, c.n), bf);
    // internal force: 0 in conv(points) <=> the polytope conv(points) contains 0
    const HRep hp = oracle::cdd_hrep(c.pts, {}, c.n);
    EXPECT_EQ(oracle::origin_in_convex_hull(c.pts, c.n), oracle::contains(hp, Vec(c.n, Q(0))));
  }
  // the generator must actually exercise the interesting cases
  EXPECT_GT(outside, 40);
  EXPECT_GT(interior, 20);
  EXPECT_GT(boundary, 10);
  EXPECT_GT(lowdim, 20);
  std::printf("random: outside %d interior %d boundary %d lowdim %d with-rays %d\n", outside,
              interior, boundary, lowdim, unbounded_lin);
}

TEST(OracleCdd, R6AgainstBruteForceAndLarger) {
  // 12 generators in R^6 (brute force feasible: C(12,6) subsets): a random
  // polytope, and a grasp-like translated pointed cone (rays with last
  // coordinate 4, like friction-pyramid edges).
  Rng r(777);
  for (int rep = 0; rep < 2; ++rep) {
    SCOPED_TRACE("rep=" + std::to_string(rep));
    std::vector<Vec> pts, rays;
    for (int i = 0; i < 12; ++i) pts.push_back(r.vec(6, -3, 3));
    EXPECT_EQ(oracle::brute_force_hrep(pts, {}, 6), oracle::cdd_hrep(pts, {}, 6));
    for (int i = 0; i < 11; ++i) {
      Vec v = r.vec(6, -3, 3);
      v[5] = 4;
      rays.push_back(v);
    }
    const std::vector<Vec> apex{r.vec(6, -2, 2)};
    const HRep h = oracle::cdd_hrep(apex, rays, 6);
    EXPECT_EQ(oracle::brute_force_hrep(apex, rays, 6), h);
    const Mat Id = [] {
      Mat M(6, Vec(6, Q(0)));
      for (int i = 0; i < 6; ++i) M[i][i] = 1;
      return M;
    }();
    // z_measure / z1_measure dispatch to cdd_vrep + generator method here
    // (too many facet subsets), so this also checks cdd_vrep.
    EXPECT_EQ(oracle::z_measure(h, Id), oracle::z_measure_gen(h, apex, rays, Id));
    EXPECT_EQ(oracle::z1_measure_gen(h, apex, rays, Vec(6, Q(1))),
              oracle::z1_measure(h, Vec(6, Q(1))));
  }
  // ~50 generators in R^6 through cdd (a few hundred facets): every
  // generator satisfies the H-rep, and each facet is tight on >= 6 of them.
  std::vector<Vec> pts{Vec(6, Q(0))}, rays;
  for (int i = 0; i < 50; ++i) {
    Vec v = r.vec(6, -3, 3);
    v[5] = 8;
    rays.push_back(v);
  }
  const HRep h = oracle::cdd_hrep(pts, rays, 6);
  EXPECT_EQ(h.dim, 6);
  EXPECT_GT(h.facets.size(), 6u);
  for (const Halfspace& f : h.facets) {
    EXPECT_EQ(f.b, 0);  // a cone with apex at the origin
    int tight = 0;
    for (const Vec& ray : rays) {
      EXPECT_LE(oracle::la::dot(f.a, ray), 0);
      tight += (oracle::la::dot(f.a, ray) == 0);
    }
    EXPECT_GE(tight, 5);  // a facet of a pointed 6-cone contains >= 5 rays
  }
}

// Volumes known in closed form: the unit cube, the standard simplex
// (1/n!), the cross-polytope conv{+-e_i} (2^n/n!), a segment, a flat set.
TEST(OracleVolume, ClosedForms) {
  std::vector<Vec> cube;
  for (int m = 0; m < 8; ++m) cube.push_back({Q(m & 1), Q((m >> 1) & 1), Q((m >> 2) & 1)});
  EXPECT_EQ(oracle::polytope_volume(cube, 3), 1);
  std::vector<Vec> simplex{Vec(4, Q(0))};
  for (int i = 0; i < 4; ++i) {
    Vec e(4, Q(0));
    e[static_cast<std::size_t>(i)] = 1;
    simplex.push_back(e);
  }
  EXPECT_EQ(oracle::polytope_volume(simplex, 4), Q(1, 24));
  std::vector<Vec> cross;
  for (int i = 0; i < 4; ++i)
    for (int s : {1, -1}) {
      Vec e(4, Q(0));
      e[static_cast<std::size_t>(i)] = s;
      cross.push_back(e);
    }
  EXPECT_EQ(oracle::polytope_volume(cross, 4), Q(2, 3));  // 2^4 / 4! = 16/24
  EXPECT_EQ(oracle::polytope_volume({{Q(-2)}, {Q(3, 2)}, {Q(0)}}, 1), Q(7, 2));
  EXPECT_EQ(oracle::polytope_volume({{Q(0), Q(0), Q(0)}, {Q(1), Q(0), Q(0)}, {Q(0), Q(1), Q(0)}, {Q(1), Q(1), Q(0)}}, 3), 0);
}
