// z1's point outside P: the lexicographically smallest minimiser of |u|_1
// over {u : K u in P} (hull/l1_lexmin.h, analysis/nearest_point.h).  Hand
// derivations on half-spaces whose minimisers form a segment, and random
// polyhedra against an independent oracle: the same stages solved by CGAL's
// exact solver over P's generators (the V-representation; every route under
// test works on P's facets).
#include "analysis/nearest_point.h"
#include "hull/exact_lp.h"
#include "hull/l1_lexmin.h"

#include "wrenchcert/linalg.h"
#include "wrenchcert/polyhedron.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;

namespace {

Generator point(RVec w) { return Generator{true, std::move(w), {}}; }
Generator ray(RVec w) { return Generator{false, std::move(w), {}}; }

// z1's program on P's facets and equations, written out directly: rows a^T K.
struct Rows {
  std::vector<RVec> le, eq;
  RVec b_le, b_eq;
};

RVec row_times(const RVec& a, const RMat& K) {
  RVec r(K.cols);
  for (std::size_t j = 0; j < K.cols; ++j)
    for (std::size_t i = 0; i < K.rows; ++i) r[j] += a[i] * K(i, j);
  return r;
}

Rows rows_of(const Polyhedron& P, const RMat& K) {
  Rows r;
  for (const auto& f : P.facets) {
    r.le.push_back(row_times(f.a, K));
    r.b_le.push_back(f.b);
  }
  for (const auto& e : P.equations) {
    r.eq.push_back(row_times(e.a, K));
    r.b_eq.push_back(e.b);
  }
  return r;
}

// The oracle: over Q = sum lambda g (convex on the points, >= 0 on the
// rays), s >= +-(K^-1 Q); stage 0 minimises sum s, stage k the coordinate
// (K^-1 Q)_{k-1} with sum s <= value and the earlier coordinates fixed.
LexicographicL1Minimum oracle(const Polyhedron& P, const RMat& K) {
  const std::size_t n = static_cast<std::size_t>(P.n), G = P.generators.size(), nv = n + G + n;
  const RMat Kinv = inverse(K);
  Program base;
  base.variables = nv;
  base.lower.assign(nv, Rational(0));
  base.upper.assign(nv, std::nullopt);
  for (std::size_t i = 0; i < n; ++i) base.set_free(i);
  for (std::size_t r = 0; r < n; ++r) {
    RVec row(nv);
    row[r] = 1;
    for (std::size_t g = 0; g < G; ++g) row[n + g] = -P.generators[g].w[r];
    base.add_row(std::move(row), Relation::equal, 0);
  }
  RVec conv(nv);
  for (std::size_t g = 0; g < G; ++g)
    if (P.generators[g].is_point) conv[n + g] = 1;
  base.add_row(std::move(conv), Relation::equal, 1);
  auto coordinate = [&](std::size_t i) {  // (K^-1 Q)_i as a row
    RVec row(nv);
    for (std::size_t j = 0; j < n; ++j) row[j] = Kinv(i, j);
    return row;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (int sign : {1, -1}) {
      RVec row = Rational(-sign) * coordinate(i);
      row[n + G + i] = 1;
      base.add_row(std::move(row), Relation::greater_equal, 0);
    }
  LexicographicL1Minimum out;
  out.u.assign(n, Rational(0));
  RVec q;
  for (std::size_t k = 0; k <= n; ++k) {
    Program p = base;
    if (k == 0) {
      p.objective = RVec(nv);
      for (std::size_t i = 0; i < n; ++i) p.objective[n + G + i] = 1;
    } else {
      p.objective = coordinate(k - 1);
      RVec sum(nv);
      for (std::size_t i = 0; i < n; ++i) sum[n + G + i] = 1;
      p.add_row(std::move(sum), Relation::less_equal, out.value);
      for (std::size_t j = 0; j + 1 < k; ++j) p.add_row(coordinate(j), Relation::equal, out.u[j]);
    }
    ProgramSolution s = solve_program(p);
    EXPECT_EQ(s.status, ProgramStatus::optimal);
    if (k == 0) out.value = s.value;
    else out.u[k - 1] = s.value;
    q.assign(s.x.begin(), s.x.begin() + static_cast<long>(n));
  }
  EXPECT_EQ(Kinv * q, out.u);
  return out;
}

// s proves the value: |s|_inf <= 1, s.u = value, s.(K^-1 g) >= value on
// P's points and >= 0 on its rays (so s.u >= value on all of K^-1 P).
void expect_dual_proves(const LexicographicL1Minimum& m, const Polyhedron& P, const RMat& K) {
  if (!m.s) return;
  const RMat Kinv = inverse(K);
  for (const auto& x : *m.s) EXPECT_LE(abs(x), 1);
  EXPECT_EQ(dot(*m.s, m.u), m.value);
  for (const auto& g : P.generators) {
    const Rational t = dot(*m.s, Kinv * g.w);
    if (g.is_point) EXPECT_GE(t, m.value);
    else EXPECT_GE(t, 0);
  }
}

void expect_every_route(const Polyhedron& P, const RMat& K, const RVec& u, const Rational& value) {
  const std::size_t n = static_cast<std::size_t>(P.n);
  Rows r = rows_of(P, K);
  LexicographicL1Minimum a = nearest_point_z1(P, K);
  EXPECT_EQ(a.u, u);
  EXPECT_EQ(a.value, value);
  expect_dual_proves(a, P, K);
  LexicographicL1Minimum b = lexicographic_l1_minimum(r.le, r.b_le, r.eq, r.b_eq, n);
  EXPECT_EQ(b.u, u);
  auto c = float_guided_lexicographic_l1_minimum(r.le, r.b_le, r.eq, r.b_eq, n);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->u, u);
  EXPECT_EQ(c->value, value);
  expect_dual_proves(*c, P, K);
  LexicographicL1Minimum d = exact_lexicographic_l1_minimum(r.le, r.b_le, r.eq, r.b_eq, n);
  EXPECT_EQ(d.u, u);
  EXPECT_EQ(d.value, value);
  LexicographicL1Minimum o = oracle(P, K);
  EXPECT_EQ(o.u, u);
  EXPECT_EQ(o.value, value);
}

}  // namespace

// P = {w : w1 + w2 >= 2} in R^3, K = I.  |u|_1 >= u1 + u2 >= 2 on P, with
// equality exactly on the segment u1 + u2 = 2, u1, u2 >= 0, u3 = 0: the
// minimisers are a segment.  The smallest u1 on it is 0, so the point is
// (0, 2, 0).
TEST(LexicographicL1Minimum, SegmentOfMinimisersTakesTheSmallestFirstCoordinate) {
  Polyhedron P = build_polyhedron_from_generators(
      3, {point({2, 0, 0}), ray({1, -1, 0}), ray({-1, 1, 0}), ray({1, 1, 0}), ray({0, 0, 1}), ray({0, 0, -1})});
  ASSERT_EQ(P.facets.size(), 1u);
  EXPECT_FALSE(nearest_point_z1_from_facets(P, RMat::identity(3)).has_value());  // no unique optimum
  expect_every_route(P, RMat::identity(3), RVec{0, 2, 0}, 2);
}

// P = {w : w1 + w2 <= -2}: the minimisers are the segment from (-2, 0, 0) to
// (0, -2, 0); the smallest u1 is -2, so the point is (-2, 0, 0).  With
// K = diag(1, 1, 1/2) nothing changes on the first two axes (u3 = 0).
TEST(LexicographicL1Minimum, NegativeSegmentTakesTheMostNegativeFirstCoordinate) {
  Polyhedron P = build_polyhedron_from_generators(
      3, {point({-2, 0, 0}), ray({1, -1, 0}), ray({-1, 1, 0}), ray({-1, -1, 0}), ray({0, 0, 1}), ray({0, 0, -1})});
  ASSERT_EQ(P.facets.size(), 1u);
  expect_every_route(P, RMat::identity(3), RVec{-2, 0, 0}, 2);
  RMat K = RMat::identity(3);
  K(2, 2) = Rational(1, 2);
  expect_every_route(P, K, RVec{-2, 0, 0}, 2);
}

// A unique minimiser at a degenerate vertex: P = {w : w1 >= 1, w1 + w2 >= 1,
// w1 - w2 >= 1} in R^2 (three facets through (1, 0)), K = I.  |u|_1 >= u1
// >= 1 with equality only at (1, 0).
TEST(LexicographicL1Minimum, DegenerateVertex) {
  Polyhedron P = build_polyhedron_from_generators(2, {point({1, 0}), ray({1, 1}), ray({1, -1})});
  expect_every_route(P, RMat::identity(2), RVec{1, 0}, 1);
}

// Random polyhedra with small integer data (where l1 ties are common) and
// random nonsingular K: every route gives the oracle's point and value, and
// the floats' stages answer on nearly all of them, including those without
// a unique-optimum proof.
TEST(LexicographicL1Minimum, EqualsTheOracleOnRandomPolyhedra) {
  std::mt19937 rng(4242);
  auto small = [&](int lo, int hi) { return static_cast<long>(lo + static_cast<int>(rng() % static_cast<unsigned>(hi - lo + 1))); };
  int compared = 0, staged = 0, without_unique_proof = 0;
  for (int trial = 0; trial < 80; ++trial) {
    const std::size_t n = trial % 2 ? 4 : 3;
    const int shape = trial % 3;  // 0: polytope, 1: rays, 2: in a hyperplane
    std::vector<Generator> g;
    const int points = 2 + static_cast<int>(rng() % 5), rays = shape == 0 ? 0 : 1 + static_cast<int>(rng() % 4);
    for (int i = 0; i < points; ++i) {
      RVec w(n);
      for (std::size_t j = 0; j < n; ++j) w[j] = small(-3, 3);
      w[0] += 5;  // away from the origin
      if (shape == 2) w[n - 1] = 1;
      g.push_back(point(w));
    }
    for (int i = 0; i < rays; ++i) {
      RVec w(n);
      for (std::size_t j = 0; j < n; ++j) w[j] = small(-2, 2);
      w[0] = small(0, 3);
      if (shape == 2) w[n - 1] = 0;
      g.push_back(ray(w));
    }
    Polyhedron P = build_polyhedron_from_generators(static_cast<int>(n), g);
    bool outside = false;
    for (const auto& f : P.facets) outside = outside || f.b < 0;
    for (const auto& e : P.equations) outside = outside || e.b != 0;
    if (!outside) continue;
    RMat K(n, n);  // identity half the time (ties), else a unimodular-ish mix
    for (std::size_t i = 0; i < n; ++i) K(i, i) = 1;
    if (trial % 4 >= 2)
      for (std::size_t i = 0; i + 1 < n; ++i) K(i, i + 1) = Rational(small(-2, 2), small(1, 2));
    ++compared;
    if (!nearest_point_z1_from_facets(P, K)) ++without_unique_proof;
    const LexicographicL1Minimum o = oracle(P, K);
    LexicographicL1Minimum a = nearest_point_z1(P, K);
    EXPECT_EQ(a.u, o.u) << "trial " << trial;
    EXPECT_EQ(a.value, o.value) << "trial " << trial;
    expect_dual_proves(a, P, K);
    Rows r = rows_of(P, K);
    if (auto c = float_guided_lexicographic_l1_minimum(r.le, r.b_le, r.eq, r.b_eq, n)) {
      ++staged;
      EXPECT_EQ(c->u, o.u) << "trial " << trial;
      expect_dual_proves(*c, P, K);
    }
    EXPECT_EQ(exact_lexicographic_l1_minimum(r.le, r.b_le, r.eq, r.b_eq, n).u, o.u) << "trial " << trial;
  }
  EXPECT_GE(compared, 40);
  // Ties and degenerate optima must be among them (15 of 80 with this seed),
  // or the stages would go untested.
  EXPECT_GE(without_unique_proof, 8);
  EXPECT_GE(staged * 10, compared * 9) << staged << " of " << compared;
}
