// Exact values outside double's range never pass through a conversion that
// can throw or overflow: the JSON number field is null where the decimal is
// outside double's normal range (decimal_text carries it), and the float
// LPs of crosscheck report such data as not representable, as a result.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/crosscheck.h"
#include "wrenchcert/report.h"

#include "test_support.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

using namespace wrenchcert;

TEST(ExtremeValues, DecimalToNormalDouble) {
  EXPECT_EQ(decimal_to_normal_double("1.5"), 1.5);
  EXPECT_EQ(decimal_to_normal_double("-0.25"), -0.25);
  EXPECT_EQ(decimal_to_normal_double("0"), 0.0);
  EXPECT_EQ(decimal_to_normal_double("2.2250738585072014e-308"), DBL_MIN);  // smallest normal
  EXPECT_FALSE(decimal_to_normal_double("4.9e-324"));                        // subnormal
  EXPECT_FALSE(decimal_to_normal_double("1e-308"));                          // subnormal
  EXPECT_FALSE(decimal_to_normal_double("1e-400"));                          // underflow
  EXPECT_FALSE(decimal_to_normal_double("1e400"));                           // overflow
  EXPECT_FALSE(decimal_to_normal_double("-1e400"));
  EXPECT_FALSE(decimal_to_normal_double("nan"));
  EXPECT_FALSE(decimal_to_normal_double("inf"));
  EXPECT_FALSE(decimal_to_normal_double("1.5x"));
  EXPECT_FALSE(decimal_to_normal_double(""));
}

TEST(ExtremeValues, RationalToNormalDouble) {
  EXPECT_EQ(to_normal_double(Rational(3, 4)), 0.75);
  EXPECT_EQ(to_normal_double(Rational(0)), 0.0);
  EXPECT_FALSE(to_normal_double(*parse_rational("1e400")));
  EXPECT_FALSE(to_normal_double(*parse_rational("-1e400")));
  EXPECT_FALSE(to_normal_double(*parse_rational("1e-400")));
  EXPECT_FALSE(to_normal_double(*parse_rational("1e-308")));  // below DBL_MIN = 2.2e-308
  EXPECT_TRUE(to_normal_double(*parse_rational("1e-307")));
  EXPECT_TRUE(to_normal_double(*parse_rational("1e308")));
}

namespace {

std::string seed_with(const std::string& field, const std::string& value) {
  nlohmann::json doc = parse_json_exact(
      testing_support::read_file(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json"), "seed");
  if (field == "weight") doc["object"]["weight"] = value;
  if (field == "mu") doc["friction"]["mu"] = value;
  return doc.dump();
}

}  // namespace

TEST(ExtremeValues, AnalyzeJsonAndCrosscheckDoNotCrash) {
  for (auto [field, value] : std::vector<std::pair<std::string, std::string>>{
           {"weight", "1e400"}, {"weight", "1e-400"}, {"weight", "1e-308"}, {"weight", "4.9e-324"},
           {"mu", "1e-308"}, {"mu", "1e-400"}}) {
    SCOPED_TRACE(field + " = " + value);
    Model m = parse_case(seed_with(field, value), "seed");
    Analysis a = analyze(m);
    nlohmann::json j;
    ASSERT_NO_THROW(j = to_json(m, a));
    for (const char* key : {"z", "z1"}) {
      const auto& z = j["stability"][key];
      ASSERT_TRUE(z.contains("decimal_text"));
      const std::string text = z["decimal_text"].get<std::string>();
      if (text == "inf" || text == "unavailable") continue;
      // The number is present exactly when its decimal is a normal double.
      EXPECT_EQ(z["decimal"].is_null(), !decimal_to_normal_double(text)) << key << " " << text;
    }
    CrosscheckResult r;
    ASSERT_NO_THROW(r = crosscheck(m, a));
    if (field == "weight" && (value == "1e400" || value == "1e-400" || value == "4.9e-324" || value == "1e-308")) {
      // The weight enters q_known: the float LPs cannot see the data.
      EXPECT_EQ(r.float_z1.status, FloatStatus::failed);
      bool said = false;
      for (const auto& why : r.reasons) said = said || why.find("not representable in double") != std::string::npos;
      EXPECT_TRUE(said);
    }
  }
}

TEST(ExtremeValues, HugeDistanceHasANullNumberAndAnExactText) {
  // A frictionless floor contact at (0, -1) and a sideways push of 1e400 at
  // the centre: P = {(1e400, t - 1, 0) : t >= 0} (the floor's wrench is
  // (0, t, 0), moment (0,-1) x (0,t) = 0).  The nearest point is t = 1, so
  // z = -1e400 exactly (M = I): z^2 = 1e800, beyond double.
  Model m = parse_case(R"({"dimension": 2,
      "object": {"center_of_mass": [0, 0], "weight": 1, "gravity_direction": [0, -1]},
      "friction": {"mu": 0, "edges": 2},
      "contacts": [{"kind": "environment", "position": [0, -1], "normal": [0, 1]}],
      "external_wrenches": [{"wrench": ["1e400", 0, 0]}]})",
                       "push");
  Analysis a = analyze(m);
  nlohmann::json j = to_json(m, a);
  EXPECT_EQ(j["stability"]["verdict"], "non_equilibrium");
  EXPECT_EQ(j["stability"]["z"]["squared"], "1" + std::string(800, '0'));
  EXPECT_TRUE(j["stability"]["z"]["decimal"].is_null());
  const std::string text = j["stability"]["z"]["decimal_text"];
  EXPECT_EQ(text, "-1e400");  // printed from the exact value, trailing zeros dropped
  EXPECT_EQ(j["stability"]["z"]["exact"], "-1" + std::string(400, '0'));
}
