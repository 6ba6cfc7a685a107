// The borderline cases (cases/borderline, derivations in docs/borderline.md):
// what GLPK returns on each, that the exact verdict is the derived one, and
// that crosscheck flags every one of them.
#include "wrenchcert/crosscheck.h"

#include "wrenchcert/case_io.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <iostream>

using namespace wrenchcert;

namespace {

struct Borderline {
  const char* file;
  // Derived by hand (docs/borderline.md):
  Verdict verdict;
  int z1_sign;
  const char* z1_squared;
  InternalForceVerdict internal;
  // Observed with GLPK 5.0, glp_simplex, presolve off, default tolerances
  // (docs/borderline.md#what-glpk-returns): status of the z1 LP and of the
  // internal-force LP.  Informational: a different GLPK may differ.
  FloatStatus glpk_z1, glpk_internal;
  bool float_wrong;  // the float answer contradicts the exact one (sign or verdict)
};

const Borderline kCases[] = {
    {"tipping_limit_fifths", Verdict::unstable_equilibrium, 0, "0", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::optimal, false},
    {"nearly_tipping_stable", Verdict::stable, 1, "1.44e-30", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::optimal, false},
    {"nearly_tipping_over", Verdict::non_equilibrium, -1, "1.44e-30", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::optimal, true},
    {"slipping_limit", Verdict::unstable_equilibrium, 0, "0", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::optimal, false},
    {"pinch_at_friction_threshold", Verdict::unstable_equilibrium, 0, "0", InternalForceVerdict::may,
     FloatStatus::optimal, FloatStatus::unbounded, false},
    {"pinch_below_friction_threshold", Verdict::unstable_equilibrium, 0, "0", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::unbounded, true},
    {"nearly_parallel_walls", Verdict::unstable_equilibrium, 0, "0", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::unbounded, true},
    {"tall_pole_magnitudes", Verdict::unstable_equilibrium, 0, "0", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::optimal, true},
    {"thin_friction_many_contacts", Verdict::stable, 1, "1e-24", InternalForceVerdict::never,
     FloatStatus::optimal, FloatStatus::optimal, true},
};

class BorderlineCase : public ::testing::TestWithParam<Borderline> {};

TEST_P(BorderlineCase, ExactIsDerivedAndCrosscheckFlags) {
  const Borderline& b = GetParam();
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/borderline/" + b.file + ".json");
  Analysis a = analyze(m);
  ASSERT_TRUE(a.stability);
  EXPECT_EQ(a.stability->verdict, b.verdict);
  EXPECT_EQ(a.stability->z1.sign, b.z1_sign);
  ASSERT_TRUE(a.stability->z1.squared);
  EXPECT_EQ(*a.stability->z1.squared, *parse_rational(b.z1_squared));
  EXPECT_EQ(a.internal_force.verdict, b.internal);

  CrosscheckResult r = crosscheck(m, a);
  std::cout << "[ glpk     ] " << b.file << ": z1 " << to_string(r.float_z1.status);
  if (r.float_z1.status == FloatStatus::optimal) std::cout << " " << r.float_z1.value;
  std::cout << ", internal force " << to_string(r.float_internal.status) << ", margin " << r.internal_margin << "\n";
  EXPECT_EQ(r.float_z1.status, b.glpk_z1) << "GLPK behaviour changed: update docs/borderline.md";
  EXPECT_EQ(r.float_internal.status, b.glpk_internal) << "GLPK behaviour changed: update docs/borderline.md";

  EXPECT_TRUE(r.borderline()) << to_text(r);
  // A float answer that contradicts the exact one is flagged as such.
  const bool wrong = !r.sign_agree || !r.internal_agree;
  EXPECT_EQ(wrong, b.float_wrong) << to_text(r);
}

INSTANTIATE_TEST_SUITE_P(Borderline, BorderlineCase, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Borderline>& i) { return std::string(i.param.file); });

TEST(Crosscheck, SeedAgreesAndIsNotBorderline) {
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json");
  CrosscheckResult r = crosscheck(m, analyze(m));
  EXPECT_TRUE(r.agree());
  EXPECT_FALSE(r.borderline()) << to_text(r);
  ASSERT_TRUE(r.abs_error);
  EXPECT_LE(*r.abs_error, 1e-12);
  EXPECT_EQ(*r.exact_value, Rational(67, 340));  // docs/theory.md §8
}

TEST(Crosscheck, ToleranceDecidesAgreement) {
  // tall_pole_magnitudes: exact z1 = 0, GLPK returns ~2e-12: within 1e-9, not within 1e-13.
  Model m = load_case(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/borderline/tall_pole_magnitudes.json");
  Analysis a = analyze(m);
  CrosscheckOptions loose, tight;
  tight.tolerance = 1e-13;
  EXPECT_TRUE(crosscheck(m, a, loose).z1_agree);
  EXPECT_FALSE(crosscheck(m, a, tight).z1_agree);
}

int run(const std::string& args) {
  std::string cmd = std::string(WRENCHCERT_CLI) + " " + args + " > /dev/null 2>&1";
  int rc = std::system(cmd.c_str());
  return WEXITSTATUS(rc);
}

TEST(CrosscheckCli, ExitCodes) {
  const std::string c = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/";
  EXPECT_EQ(run("crosscheck " + c + "seed/seed_force_controlled.json"), 0);
  EXPECT_EQ(run("crosscheck --json " + c + "seed/seed_force_controlled.json " + c + "borderline/nearly_parallel_walls.json"), 5);
  EXPECT_EQ(run("crosscheck " + c + "does_not_exist.json"), 2);
}

}  // namespace
