// float_guided_lineality against the exact lineality LP (CGAL's exact QP
// solver: exact_lineality_support, the route that decides when no proof
// verifies), and the exact proof check against tampering.
#include "hull/lineality.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;  // white-box tests of internal helpers

namespace {

RVec v(std::initializer_list<long> xs) {
  RVec r;
  for (long x : xs) r.emplace_back(x);
  return r;
}

// A cone with a lineality space of dimension `lin` in R^n: `lin` random
// vectors and minus their sum (so they positively span a subspace L), plus
// `pointed` rays with a positive last coordinate after adding random elements
// of L (so none of them is in L: the last coordinate is 0 on L).
std::vector<RVec> random_cone(std::mt19937& rng, std::size_t n, std::size_t lin, std::size_t pointed) {
  std::uniform_int_distribution<int> d(-5, 5), pos(1, 5);
  std::vector<RVec> L, rays;
  RVec sum(n);
  for (std::size_t i = 0; i < lin; ++i) {
    RVec x(n);
    for (std::size_t k = 0; k + 1 < n; ++k) x[k] = d(rng);
    if (is_zero(x)) x[0] = 1;
    L.push_back(x);
    sum = sum + x;
    rays.push_back(x);
  }
  if (lin > 0) rays.push_back(Rational(-1) * sum);
  if (lin > 0 && is_zero(sum)) rays.pop_back();
  for (std::size_t j = 0; j < pointed; ++j) {
    RVec x(n);
    for (std::size_t k = 0; k + 1 < n; ++k) x[k] = d(rng);
    x[n - 1] = pos(rng);
    rays.push_back(x);
  }
  std::shuffle(rays.begin(), rays.end(), rng);
  return rays;
}

}  // namespace

TEST(Lineality, HandExamples) {
  // The square's four rays +-e1, +-e2 in R^3 plus e3: S = the first four
  // (lambda = 1 each sums to 0); y = e3 separates e3.
  std::vector<RVec> rays{v({1, 0, 0}), v({-1, 0, 0}), v({0, 1, 0}), v({0, -1, 0}), v({0, 0, 1})};
  auto p = float_guided_lineality(rays);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->in_lineality, (std::vector<bool>{true, true, true, true, false}));
  EXPECT_GT(dot(p->y, rays[4]), 0);
  // A pointed cone: S empty, y separates all.
  std::vector<RVec> pointed{v({1, 0}), v({1, 1}), v({0, 1})};
  p = float_guided_lineality(pointed);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->in_lineality, (std::vector<bool>{false, false, false}));
  // Positive spanning set of R^2: every ray in S, no y needed.
  std::vector<RVec> all{v({1, 0}), v({-1, 1}), v({-1, -1})};
  p = float_guided_lineality(all);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->in_lineality, (std::vector<bool>{true, true, true}));
  EXPECT_TRUE(p->y.empty());
  // A half-plane: e1, -e1, e2 in R^2 (the boundary line is the lineality).
  std::vector<RVec> half{v({1, 0}), v({-1, 0}), v({0, 1})};
  p = float_guided_lineality(half);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->in_lineality, (std::vector<bool>{true, true, false}));
}

TEST(Lineality, RandomConesAgreeWithExactLp) {
  std::mt19937 rng(20261215);
  int proved = 0;
  for (int trial = 0; trial < 150; ++trial) {
    std::size_t n = 3 + static_cast<std::size_t>(trial % 4);  // 3..6
    std::size_t lin = static_cast<std::size_t>(trial % 5);
    std::size_t pointed = static_cast<std::size_t>(trial % 7);
    auto rays = random_cone(rng, n, lin, pointed);
    if (rays.empty()) continue;
    auto expected = exact_lineality_support(rays);
    auto p = float_guided_lineality(rays);
    if (!p) continue;  // "not found this way" is allowed; a wrong proof is not
    ++proved;
    EXPECT_EQ(p->in_lineality, expected) << "trial " << trial;
    EXPECT_TRUE(lineality_proof_holds(rays, *p));
  }
  EXPECT_GT(proved, 140);  // the float route should nearly always succeed on such data
}

TEST(Lineality, TamperedProofsFail) {
  std::vector<RVec> rays{v({1, 0, 0}), v({-1, 0, 0}), v({0, 1, 0}), v({0, -1, 0}), v({0, 0, 1})};
  auto p = float_guided_lineality(rays);
  ASSERT_TRUE(p);
  ASSERT_TRUE(lineality_proof_holds(rays, *p));
  auto bad = *p;
  bad.in_lineality[4] = true;  // e3 is not in the lineality space
  bad.lambda[4] = 1;
  EXPECT_FALSE(lineality_proof_holds(rays, bad));
  bad = *p;
  bad.in_lineality[0] = false;  // claiming e1 is outside: y.e1 = 0 refutes it
  bad.lambda[0] = 0;
  EXPECT_FALSE(lineality_proof_holds(rays, bad));
  bad = *p;
  bad.lambda[1] = Rational(1, 2);  // below 1
  EXPECT_FALSE(lineality_proof_holds(rays, bad));
  bad = *p;
  bad.y = Rational(-1) * bad.y;
  EXPECT_FALSE(lineality_proof_holds(rays, bad));
}

namespace {

// Random rays in R^n with huge-denominator entries (as long-digit inputs make
// them); `spanning` adds +-e_k so that the cone is all of R^n.
std::vector<RVec> long_digit_rays(std::mt19937& rng, std::size_t n, std::size_t count, bool spanning) {
  std::uniform_int_distribution<int> d(-9, 9);
  std::vector<RVec> rays;
  mpz_class big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, 40);
  for (std::size_t i = 0; i < count; ++i) {
    RVec x(n);
    for (std::size_t k = 0; k < n; ++k) {
      Rational tail(mpz_class(d(rng)), big + 7 * i + k + 1);
      tail.canonicalize();
      x[k] = Rational(d(rng)) + tail;
    }
    if (!spanning) x[n - 1] = abs(x[n - 1]) + 1;  // all in the open half-space x_n > 0
    rays.push_back(x);
  }
  if (spanning)
    for (std::size_t k = 0; k < n; ++k) {
      RVec e(n), f(n);
      e[k] = 1;
      f[k] = -1;
      rays.push_back(e);
      rays.push_back(f);
    }
  return rays;
}

}  // namespace

// The spanning dependency agrees with the exact lineality LP: it is found only
// for cones equal to R^n, and (nearly) always for them.
TEST(SpanningDependency, AgreesWithTheExactLp) {
  std::mt19937 rng(7);
  int found = 0;
  for (int trial = 0; trial < 24; ++trial) {
    const std::size_t n = 3 + static_cast<std::size_t>(trial % 4);
    const bool spanning = trial % 2 == 0;
    auto rays = long_digit_rays(rng, n, 8 + static_cast<std::size_t>(trial), spanning);
    auto proof = float_guided_spanning_dependency(rays);
    const auto S = exact_lineality_support(rays);
    bool all = true;
    for (bool b : S) all = all && b;
    EXPECT_EQ(all, spanning) << "trial " << trial;  // the generator's claim, checked by the exact LP
    if (proof) {
      ++found;
      EXPECT_TRUE(all) << "trial " << trial;
      EXPECT_TRUE(spanning_dependency_holds(rays, *proof));
      EXPECT_LE(proof->support.size(), 2 * n);
    }
  }
  EXPECT_GE(found, 10);  // of the 12 spanning cones
}

TEST(SpanningDependency, TamperedProofsFail) {
  // cone{e1, e2, -e1 - e2} = R^2: 1*e1 + 1*e2 + 1*(-e1 - e2) = 0, rank 2.
  std::vector<RVec> rays{v({1, 0}), v({0, 1}), v({-1, -1}), v({3, 1})};
  SpanningDependency good{{0, 1, 2}, v({1, 1, 1})};
  EXPECT_TRUE(spanning_dependency_holds(rays, good));
  auto bad = good;
  bad.lambda[2] = 0;  // not strictly positive
  EXPECT_FALSE(spanning_dependency_holds(rays, bad));
  bad = good;
  bad.lambda[1] = 2;  // does not sum to zero
  EXPECT_FALSE(spanning_dependency_holds(rays, bad));
  bad = {{0, 2}, v({1, 1})};  // too few rays (and not zero)
  EXPECT_FALSE(spanning_dependency_holds(rays, bad));
  // e1 + (-e1) = 0 is a positive dependency of rank 1 < 2: {e1, -e1} span a line.
  std::vector<RVec> line{v({1, 0}), v({-1, 0}), v({0, 1})};
  EXPECT_FALSE(spanning_dependency_holds(line, {{0, 1, 2}, v({1, 1, 0})}));
  bad = {{1, 0, 2}, v({1, 1, 1})};  // indices must increase
  EXPECT_FALSE(spanning_dependency_holds(rays, bad));
  // And a cone that is not R^2 has no proof: the half-plane x2 >= 0.
  std::vector<RVec> half{v({1, 0}), v({-1, 0}), v({0, 1}), v({1, 1})};
  EXPECT_FALSE(float_guided_spanning_dependency(half));
}
