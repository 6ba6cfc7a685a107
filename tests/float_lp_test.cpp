// The floating-point fast path (src/tools/seed_float_lp.h) on cases whose answers are known
// from the spec (§5) and docs/derivations.md; double results are compared
// with those exact values within a stated tolerance.
#include "tools/seed_float_lp.h"
#include "hull/float_guidance.h"
#include "hull/glpk.h"

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/certificate_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include <random>

using namespace wrenchcert;
using namespace wrenchcert::internal;  // white-box tests of internal helpers

namespace {

FloatWrenchData load(const std::string& rel) {
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/" + rel);
  return to_float(m, wrench_data(m));
}

TEST(FloatLp, SeedForceControlledZ1) {
  FloatWrenchData d = load("seed/seed_force_controlled.json");
  FloatLpResult r = float_z1(d);
  ASSERT_EQ(r.status, FloatStatus::optimal) << r.note;
  EXPECT_NEAR(r.value, 67.0 / 340.0, 1e-12);  // docs/theory.md §8: z1 = 67/340
  // 2n = 6 blocks; each: n = 3 wrench rows + 2 torque rows (force shorthand
  // J = I); columns: z' + 6 * (4 floor/wall edges + 2 robot edges).
  EXPECT_EQ(r.rows, 6 * (3 + 2));
  EXPECT_EQ(r.columns, 1 + 6 * (4 + 2));
}

TEST(FloatLp, SeedInternalForce) {
  // docs/theory.md §8: force-controlled robot -> never (LP optimum 0); position-controlled -> may (unbounded).
  FloatLpResult never = float_internal_force(load("seed/seed_force_controlled.json"));
  ASSERT_EQ(never.status, FloatStatus::optimal);
  EXPECT_EQ(never.value, 0.0);
  EXPECT_EQ(float_internal_force(load("seed/seed_position_controlled.json")).status, FloatStatus::unbounded);
}

TEST(FloatLp, OriginOutsideIsInfeasible) {
  // docs/derivations.md: planar_frictionless_slope is non_equilibrium.
  EXPECT_EQ(float_z1(load("planar_frictionless_slope.json")).status, FloatStatus::infeasible);
  // P empty (the pusher cannot pull): infeasible as well.
  EXPECT_EQ(float_z1(load("planar_pusher_commanded_to_pull_infeasible.json")).status, FloatStatus::infeasible);
}

TEST(FloatLp, WholeSpaceIsUnbounded) {
  // docs/derivations.md: planar_pinch_force_closure has P = R^3.
  EXPECT_EQ(float_z1(load("planar_pinch_force_closure.json")).status, FloatStatus::unbounded);
}

TEST(FloatLp, InertiaFactorUsed) {
  // planar_box_on_floor_heavy_rotation_inertia: z1 = 1/2 (docs/derivations.md) with K = diag(sqrt M_ii).
  FloatLpResult r = float_z1(load("planar_box_on_floor_heavy_rotation_inertia.json"));
  ASSERT_EQ(r.status, FloatStatus::optimal);
  EXPECT_NEAR(r.value, 0.5, 1e-12);
}

TEST(FloatLp, Margins) {
  // Seed force-controlled W0 (floor + wall edges): y = (1,1,0)/... proves never; margin > 0.
  FloatInternalMargins m = float_internal_margins(load("seed/seed_force_controlled.json"));
  ASSERT_EQ(m.gordan.status, FloatStatus::optimal);
  EXPECT_GT(m.gordan.value, 0.1);
  EXPECT_EQ(m.depth.status, FloatStatus::infeasible);
  // planar_pinch_force_closure: W0 positively spans R^3, so the origin is deep inside the hull.
  FloatInternalMargins p = float_internal_margins(load("planar_pinch_force_closure.json"));
  EXPECT_EQ(p.span_dimension, 3);
  ASSERT_EQ(p.depth.status, FloatStatus::optimal);
  EXPECT_GT(p.depth.value, 0.1);
}

TEST(FloatLp, OverflowIsReportedNotSolved) {
  Model m = parse_case(R"({"dimension": 2, "object": {"center_of_mass": [0,0], "weight": 1, "gravity_direction": [0,-1]},
    "friction": {"mu": 1, "edges": 2},
    "contacts": [{"name": "floor", "kind": "environment", "position": [0, "-1e400"], "normal": [0, 1]}]})",
                       "overflow");
  FloatWrenchData d = to_float(m, wrench_data(m));
  EXPECT_FALSE(d.finite);
  EXPECT_EQ(float_z1(d).status, FloatStatus::failed);
}

}  // namespace

// float_guided_nonnegative_solution: GLPK only chooses the basis, the point
// must satisfy the system exactly.
namespace {
RVec q(std::initializer_list<const char*> xs) {
  RVec v;
  for (const char* x : xs) v.push_back(*parse_rational(x));
  return v;
}
}  // namespace

TEST(FloatGuided, ExactPointOnThirdsAndSevenths) {
  // 3 x0 = 1, 7 x1 = 1: the only solution (1/3, 1/7), not a double.
  auto x = float_guided_nonnegative_solution({q({"3", "0"}), q({"0", "7"})}, q({"1", "1"}), 2);
  ASSERT_TRUE(x);
  EXPECT_EQ((*x)[0], Rational(1, 3));
  EXPECT_EQ((*x)[1], Rational(1, 7));
}

TEST(FloatGuided, UnderdeterminedSystemGivesAVerifiedPoint) {
  // x0 + x1 = 1, x1 + x2 = 1/3, x >= 0: many solutions; whichever is returned
  // must satisfy the system exactly.
  std::vector<RVec> rows{q({"1", "1", "0"}), q({"0", "1", "1"})};
  RVec b = q({"1", "1/3"});
  auto x = float_guided_nonnegative_solution(rows, b, 3);
  ASSERT_TRUE(x);
  for (const auto& v : *x) EXPECT_GE(v, 0);
  EXPECT_EQ(dot(rows[0], *x), b[0]);
  EXPECT_EQ(dot(rows[1], *x), b[1]);
}

TEST(FloatGuided, InfeasibleAndBorderlineAreNotAnswered) {
  // x0 + x1 = -1 has no nonnegative solution.
  EXPECT_FALSE(float_guided_nonnegative_solution({q({"1", "1"})}, q({"-1"}), 2));
  // x0 - x1 = -1e-12, x0 + x1 = 0: only x = (-5e-13, 5e-13) solves it, which
  // GLPK's tolerance may accept as feasible; the exact check must refuse it.
  EXPECT_FALSE(float_guided_nonnegative_solution({q({"1", "-1"}), q({"1", "1"})}, q({"-1e-12", "0"}), 2));
  // Malformed sizes are "not found", not a crash.
  EXPECT_FALSE(float_guided_nonnegative_solution({q({"1", "1"})}, q({"1", "2"}), 2));
}

TEST(FloatGuided, SeparatorForASkewedCone) {
  // Twenty vectors near (1, 0) and one (-1, 1/100): their unit-1-norm sum is
  // about (18.8, 0.19), negative on the skewed one (the cheap candidate of
  // polyhedron.cpp fails), but y = (1, 200) separates all, so GLPK must find one.
  std::vector<RVec> v;
  for (int i = 0; i < 20; ++i) v.push_back({1, Rational(i, 1000)});
  v.push_back({-1, Rational(1, 100)});
  auto y = float_guided_separator(v);
  ASSERT_TRUE(y);
  for (const auto& w : v) EXPECT_GT(dot(*y, w), 0);
  for (const auto& x : *y) EXPECT_EQ(x.get_den(), 1);
}

TEST(FloatGuided, NoSeparatorWhenTheConeIsNotPointed) {
  // (1,0), (-1,0), (0,1): e1 and -e1 admit no y with y.e1 > 0 and y.(-e1) > 0.
  EXPECT_FALSE(float_guided_separator({{1, 0}, {-1, 0}, {0, 1}}));
  // A zero vector never has y.0 > 0.
  EXPECT_FALSE(float_guided_separator({{1, 0}, {0, 0}}));
  // Separable only by a margin below double resolution after rounding to
  // 2^20: (1, 0) and (-1, 10^-30): y = (a, b) needs b > 10^30 a > 0; the
  // rounded y either verifies exactly or is refused, never accepted wrongly.
  std::vector<RVec> thin{{1, 0}, {-1, Rational(1, Integer("1000000000000000000000000000000"))}};
  if (auto y = float_guided_separator(thin))
    for (const auto& w : thin) EXPECT_GT(dot(*y, w), 0);
}

// GLPK aborts the process (an internal assertion, or "invalid scale factor")
// on numbers far outside double's comfortable range, instead of returning an
// error.  glpk_input_in_range (hull/glpk.h) keeps such programs away from it;
// every caller then takes its exact route.  By hand: 1e150 and 1e-150 are
// outside [2^-480, 2^480] (2^480 = 3.1e144), 1e99, 1.5e-101 (a 100-digit
// family's entries, which an earlier bound of 1e-100 sent to the exact LPs
// for minutes) and an infinite bound are not.
TEST(GlpkRange, ProgramsBeyondTheRangeAreNotGivenToGlpk) {
  auto problem = [](double entry, double rhs) {
    GlpkProblem lp = make_glpk_problem();
    glp_add_rows(lp.get(), 1);
    glp_add_cols(lp.get(), 2);
    glp_set_row_bnds(lp.get(), 1, GLP_UP, 0.0, rhs);
    glp_set_col_bnds(lp.get(), 1, GLP_FR, 0.0, 0.0);  // free: its bounds read back as -+DBL_MAX
    glp_set_col_bnds(lp.get(), 2, GLP_LO, 0.0, 0.0);
    int ia[] = {0, 1, 1}, ja[] = {0, 1, 2};
    double ar[] = {0.0, entry, 1.0};
    glp_load_matrix(lp.get(), 2, ia, ja, ar);
    return lp;
  };
  EXPECT_TRUE(glpk_input_in_range(problem(1e99, 3.0).get()));
  EXPECT_TRUE(glpk_input_in_range(problem(1.5e-101, 3.0).get()));
  EXPECT_TRUE(glpk_input_in_range(problem(2.0, 1e101).get()));
  EXPECT_TRUE(glpk_input_in_range(problem(std::ldexp(1.0, 480), std::ldexp(1.0, -480)).get()));
  EXPECT_FALSE(glpk_input_in_range(problem(1e150, 3.0).get()));
  EXPECT_FALSE(glpk_input_in_range(problem(1e-150, 3.0).get()));
  EXPECT_FALSE(glpk_input_in_range(problem(std::ldexp(1.0, 481), 3.0).get()));
  EXPECT_FALSE(glpk_input_in_range(problem(2.0, 1e145).get()));
}

// A non-equilibrium matrix case with 25-digit numerators over 20-digit
// denominators: P's facet normals, primitive integers, run to hundreds of
// digits, so z1's rows reach ~1e250 in double.  Before the range checks
// GLPK aborted the process (in the z1 program's scaling, and with longer
// numbers inside its simplex).  Now the exact routes answer, and the
// certificate checks.
TEST(GlpkRange, HugeFacetNormalsGetAnExactAnswerAndACheckedCertificate) {
  std::mt19937_64 rng(3);
  auto digits = [&](int count) {
    std::string d(1, static_cast<char>('1' + rng() % 9));
    while (static_cast<int>(d.size()) < count) d += static_cast<char>('0' + rng() % 10);
    return d;
  };
  std::string w = "[";
  for (int i = 0; i < 4; ++i) {
    w += i ? ",[" : "[";
    for (int j = 0; j < 10; ++j) {
      if (j) w += ",";
      if (i == 0) w += "1";
      else w += std::string("\"") + (rng() % 2 ? "-" : "") + digits(25) + "/" + digits(20) + "\"";
    }
    w += "]";
  }
  w += "]";
  const std::string text = R"({"name": "huge normals", "matrix": {"W0": )" + w + R"(, "W": )" + w +
                           R"(, "Q_known": ["7", "123456789012345678901/7", "0", "-3"]}})";
  Model m = parse_case(text, "huge.json");
  Analysis a = analyze(m);
  ASSERT_TRUE(a.stability.has_value());
  EXPECT_EQ(a.stability->verdict, Verdict::non_equilibrium);
  nlohmann::json cert = make_certificate(m, a, text);
  CertificateCheck c = check_certificate(cert, "huge.cert");
  EXPECT_TRUE(c.ok) << c.failed_claim << ": " << c.message;
}
