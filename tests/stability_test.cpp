// The stability measure on the seed example (docs/theory.md §8), beyond the exact
// values asserted from the case file: the weakest directions and the
// nearest facet, derived by hand in docs/theory.md.
#include "wrenchcert/analyze.h"
#include "analysis/nearest_facet.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <gtest/gtest.h>

#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;  // white-box tests of internal helpers

TEST(Stability, SeedWeakestDirections) {
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  Analysis a = analyze(m);
  const StabilityResult& s = *a.stability;
  ASSERT_EQ(s.verdict, Verdict::stable);
  // Nearest facet -3 fx - 5 fy - 17 m <= 67/20 (hand derivation in docs/theory.md).
  const Facet& f = a.polyhedron->facets.at(static_cast<std::size_t>(s.nearest_facet));
  EXPECT_EQ(f.a, (RVec{-3, -5, -17}));
  EXPECT_EQ(f.b, Rational(67, 20));
  // z: dq = -a / |a| = (3, 5, 17) / sqrt(323) ~ (0.17, 0.28, 0.95) as in the seed.
  EXPECT_EQ(s.weakest_direction, (RVec{3, 5, 17}));
  const std::vector<std::string> unit = weakest_direction_decimals(m, s);
  ASSERT_EQ(unit.size(), 3u);
  EXPECT_EQ(unit[0].substr(0, 5), "0.166");  // 3/sqrt(323) = 0.16692...
  EXPECT_EQ(unit[1].substr(0, 5), "0.278");  // 5/sqrt(323) = 0.27820...
  EXPECT_EQ(unit[2].substr(0, 5), "0.945");  // 17/sqrt(323) = 0.94590...
  // z1: the pure moment axis [0 0 1] (the binding vertex of the cross-polytope is +t e_3 ... signed as dq).
  EXPECT_EQ(s.weakest_direction_z1, (RVec{0, 0, 1}));
  EXPECT_EQ(*s.z1.value, Rational(67, 340));
  // Under the weakest disturbance the floor and the wall slide (one edge each is tight).
  EXPECT_EQ(s.contact_motion[0], ContactMotion::slides);
  EXPECT_EQ(s.contact_motion[1], ContactMotion::slides);
  EXPECT_EQ(s.contact_motion[2], ContactMotion::force_controlled);
}

namespace {

// x / sqrt(q) rounded to `digits` significant digits, for a value in
// [0.1, 1): computed here with GMP's integer square root alone, independently
// of the library's decimal code.  floor(x 10^(d+1) / sqrt(q)) is
// isqrt(floor(x^2 10^(2d+2) / q)); adding 5 and dropping the last digit
// rounds half up (never a tie: the value is irrational).
std::string unit_component(long x, long q, int digits) {
  mpz_class scale;
  mpz_ui_pow_ui(scale.get_mpz_t(), 10, static_cast<unsigned long>(2 * (digits + 1)));
  mpz_class y = mpz_class(x * x) * scale / mpz_class(q);
  mpz_class r;
  mpz_sqrt(r.get_mpz_t(), y.get_mpz_t());
  mpz_class rounded = (r + 5) / 10;
  return "0." + rounded.get_str();
}

}  // namespace

TEST(Stability, WeakestDirectionHasTheRequestedDigits) {
  // The report prints the unit weakest direction with the digits asked for,
  // like z (it once printed 17 whatever --digits said).  Seed: M = I and the
  // direction (3, 5, 17), so the unit vector is (3, 5, 17) / sqrt(323).
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  Analysis a = analyze(m);
  const StabilityResult& s = *a.stability;
  ASSERT_EQ(s.weakest_direction, (RVec{3, 5, 17}));
  for (int digits : {17, 30, 45}) {
    std::vector<std::string> expect;
    for (long x : {3L, 5L, 17L}) {
      expect.push_back(unit_component(x, 323, digits));
      ASSERT_EQ(expect.back().size(), static_cast<std::size_t>(digits) + 2) << "no carry, one leading zero";
    }
    EXPECT_EQ(weakest_direction_decimals(m, s, digits), expect) << digits;
    const std::string text = to_text(m, a, ReportOptions{digits});
    const std::string line =
        "weakest direction (unit twist, metric M): [" + expect[0] + ", " + expect[1] + ", " + expect[2] + "]";
    EXPECT_NE(text.find(line), std::string::npos) << "digits " << digits << ", want " << line << "\n" << text;
  }
  // Spot check of the helper against a 50-digit decimal computation: 3/sqrt(323) = 0.166924465222397168...
  EXPECT_EQ(unit_component(3, 323, 17), "0.16692446522239717");
}

TEST(Stability, NonEquilibriumIsASignedDistanceNotASentinel) {
  // A unit-weight object with nothing under it: P = {gravity} = {(0, -1, 0)},
  // so z = -|Q|_M^-1 = -1 exactly, z1 = -|Q|_1 = -1.
  Model m = parse_case(R"({"dimension": 2, "object": {"weight": 1}, "contacts": []})", "<falling>");
  Analysis a = analyze(m);
  EXPECT_EQ(a.stability->verdict, Verdict::non_equilibrium);
  EXPECT_EQ(a.stability->z.sign, -1);
  EXPECT_EQ(*a.stability->z.squared, 1);
  EXPECT_EQ(*a.stability->z.value, -1);
  EXPECT_EQ(*a.stability->z1.value, -1);
  EXPECT_EQ(*a.stability->nearest_point, (RVec{0, -1, 0}));
}

// facet_minimising against a plain rational loop (strict <, first index on
// ties), on synthetic facet lists with random rational offsets and integer
// normals, for all three weights.
TEST(Stability, FacetMinimisingMatchesRationalLoop) {
  std::mt19937 rng(777);
  auto rnd = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  for (int trial = 0; trial < 60; ++trial) {
    const std::size_t n = static_cast<std::size_t>(rnd(2, 4));
    Polyhedron P;
    P.n = static_cast<int>(n);
    const int facets = rnd(1, 12);
    for (int f = 0; f < facets; ++f) {
      Facet fc;
      for (std::size_t i = 0; i < n; ++i) fc.a.push_back(Rational(rnd(-3, 3)));
      if (is_zero(fc.a)) fc.a[0] = 1;
      fc.b = Rational(rnd(1, 9), rnd(1, 4));
      P.facets.push_back(fc);
    }
    if (trial % 5 == 0) P.facets.push_back(P.facets.front());  // an exact tie: the first must win
    // An SPD metric M = L L^T + I with rational L, and a rational K.
    RMat L(n, n), K(n, n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        if (j <= i) L(i, j) = Rational(rnd(-2, 2), rnd(1, 3));
        K(i, j) = Rational(rnd(-3, 3), rnd(1, 5));
      }
    for (std::size_t i = 0; i < n; ++i) K(i, i) += 4;  // diagonally dominant: invertible
    RMat M = L * L.transposed();
    for (std::size_t i = 0; i < n; ++i) M(i, i) += 1;
    for (auto weight : {FacetWeight::metric, FacetWeight::cross_polytope, FacetWeight::diagonal}) {
      const RMat& mat = weight == FacetWeight::cross_polytope ? K : M;
      std::optional<Rational> best;
      std::size_t arg = 0;
      for (std::size_t f = 0; f < P.facets.size(); ++f) {
        const RVec& a = P.facets[f].a;
        Rational w = 0;
        if (weight == FacetWeight::metric) {
          w = dot(a, M * a);
        } else {
          for (std::size_t i = 0; i < n; ++i) {
            Rational v = weight == FacetWeight::cross_polytope ? Rational(dot(a, K.column(i)) * dot(a, K.column(i)))
                                                                : Rational(a[i] * a[i] * M(i, i));
            if (v > w) w = v;
          }
        }
        Rational value = P.facets[f].b * P.facets[f].b / w;
        if (!best || value < *best) {
          best = value;
          arg = f;
        }
      }
      EXPECT_EQ(facet_minimising(P, weight, mat), arg) << "trial " << trial;
    }
  }
}
