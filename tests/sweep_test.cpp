// Sweeps: the expression evaluator, exact rotations, determinism across
// thread counts, and the tumbling application checked against the analytic
// internal-force condition derived in docs/sweep.md#tumbling (never against
// wrenchcert's own output).
#include "wrenchcert/sweep.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

using namespace wrenchcert;

namespace {

Rational Q(const char* s) { return *parse_rational(s); }

std::string read(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const std::string kTumbling = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/tumbling.sweep";

// docs/sweep.md#tumbling: with u = tan(theta/2), cos = (1-u^2)/(1+u^2),
// sin = 2u/(1+u^2), the finger at (s, 1) and the pivot at (0, 0), internal
// force may be generated iff d = (s, 1) lies in the floor cone (normal
// (sin, cos), mu = 1/2) and -d in the finger cone (normal (0, -1), mu = 1/2):
//   |s| <= 1/2  and  s sin + cos >= 0  and  |sin - s cos| <= (s sin + cos)/2.
bool tumbling_may(const Rational& u, const Rational& s) {
  Rational c = (1 - u * u) / (1 + u * u), sn = 2 * u / (1 + u * u);
  Rational mu = Rational(1, 2);
  Rational along = s * sn + c, across = sn - s * c;
  bool finger = abs(s) <= mu;  // -d = (-s, -1): along the finger normal 1, across |s|
  bool floor = along >= 0 && abs(across) <= mu * along;
  return finger && floor;
}

SweepSpec small_tumbling(int steps_t, int steps_s) {
  nlohmann::json doc = parse_json_exact(read(kTumbling), kTumbling);
  doc["parameters"][0]["steps"] = steps_t;
  doc["parameters"][1]["steps"] = steps_s;
  return parse_sweep_spec(doc.dump(), kTumbling);
}

}  // namespace

TEST(Expression, EvaluatesExactly) {
  std::map<std::string, Rational> v{{"t", Q("1/3")}, {"s", Q("1")}, {"x_2", Q("-2")}};
  EXPECT_EQ(evaluate_expression("(1 - t*t)/(1 + t*t)", v), Q("4/5"));
  EXPECT_EQ(evaluate_expression("2*t/(1+t*t)", v), Q("3/5"));
  EXPECT_EQ(evaluate_expression("0.5 + s/2", v), Q("1"));
  EXPECT_EQ(evaluate_expression("1/3", v), Q("1/3"));
  EXPECT_EQ(evaluate_expression("1e-9", v), Q("1/1000000000"));
  EXPECT_EQ(evaluate_expression("-x_2^2", v), Q("-4"));      // -(x^2)
  EXPECT_EQ(evaluate_expression("2^-2 * 8", v), Q("2"));
  EXPECT_EQ(evaluate_expression("1 - 2 - 3", v), Q("-4"));    // left associative
  EXPECT_EQ(evaluate_expression("12 / 2 / 3", v), Q("2"));
  EXPECT_EQ(evaluate_expression("--t", v), Q("1/3"));
  EXPECT_EQ(evaluate_expression(" ( s ) ", v), Q("1"));
  for (const char* bad : {"", "1/0", "1/(t - 1/3)", "t +", "u", "(1", "1)", "2^t", "1..2", "0^-1", "3 4"})
    EXPECT_THROW(evaluate_expression(bad, v), std::invalid_argument) << bad;
}

TEST(Sweep, SpecErrorsAreInputErrors) {
  const char* bad[] = {
      R"J({"parameters": [{"name": "t", "from": 0, "to": 1, "steps": 3}]})J",
      R"J({"template": {}, "parameters": []})J",
      R"J({"template": {}, "parameters": [{"name": "t", "from": 1, "to": 0, "steps": 3}]})J",
      R"J({"template": {}, "parameters": [{"name": "1t", "from": 0, "to": 1, "steps": 3}]})J",
      R"J({"template": {}, "parameters": [{"name": "t", "from": 0, "to": 1, "steps": 1}]})J",
      R"J({"template": {}, "parameters": [{"name": "t", "from": 0, "to": 1, "steps": 3}], "extra": 1})J",
  };
  for (const char* b : bad) EXPECT_THROW(parse_sweep_spec(b, "spec"), InputError) << b;
  // Division by zero at one grid point (t = 1/2) is bad input, not a verdict.
  SweepSpec spec = parse_sweep_spec(
      R"J({"template": {"dimension": 2, "contacts": [{"kind": "environment", "position": ["1/(2*t - 1)", 0], "normal": [0, 1]}]},
          "parameters": [{"name": "t", "from": 0, "to": 1, "steps": 3}]})J",
      "spec");
  EXPECT_THROW(run_sweep(spec), InputError);
}

TEST(Sweep, RotationsAreExact) {
  SweepSpec spec = load_sweep_spec(kTumbling);
  nlohmann::json c = instantiate_case(spec, {Q("1/3"), Q("1/4")});
  // theta with tan(theta/2) = 1/3: cos 4/5, sin 3/5; world things turn by -theta.
  EXPECT_EQ(c["object"]["gravity_direction"], nlohmann::json::array({"-3/5", "-4/5"}));
  EXPECT_EQ(c["contacts"][0]["normal"], nlohmann::json::array({"3/5", "4/5"}));
  EXPECT_EQ(c["contacts"][0]["position"], nlohmann::json::array({0, 0}));  // world_normal: position stays
  EXPECT_EQ(c["contacts"][1]["position"], nlohmann::json::array({"1/4", 1}));
  EXPECT_FALSE(c["object"].contains("rotation"));
  EXPECT_FALSE(c["contacts"][0].contains("frame"));
  // A contact's own rotation about a point: (2, 0) about (1, 0) by 90 degrees (u = 1) is (1, 1).
  SweepSpec r = parse_sweep_spec(
      R"J({"template": {"dimension": 2, "contacts": [{"kind": "environment", "position": [2, 0], "normal": [-1, 0],
           "rotation": {"tan_half": "u", "about": [1, 0]}}]},
          "parameters": [{"name": "u", "from": 0, "to": 1, "steps": 2}]})J",
      "spec");
  nlohmann::json rc = instantiate_case(r, {Q("1")});
  EXPECT_EQ(rc["contacts"][0]["position"], nlohmann::json::array({"1", "1"}));
  EXPECT_EQ(rc["contacts"][0]["normal"], nlohmann::json::array({"0", "-1"}));
  // The sweep point equals the hand-written case file (same verdicts).
  SweepSample s = sample_at(spec, {Q("1/3"), Q("1/4")});
  EXPECT_EQ(s.internal_force, InternalForceVerdict::may);
  EXPECT_EQ(s.stability, Verdict::stable);
  EXPECT_TRUE(s.z.infinite);
}

TEST(Sweep, OutputDoesNotDependOnThreadCount) {
  SweepSpec spec = small_tumbling(5, 6);
  spec.refine_width = Rational(1, 1000);
  SweepOptions one, two;
  one.jobs = 1;
  two.jobs = 2;
  SweepResult a = run_sweep(spec, one), b = run_sweep(spec, two);
  EXPECT_EQ(sweep_to_json(a).dump(), sweep_to_json(b).dump());
  EXPECT_EQ(sweep_to_csv(a), sweep_to_csv(b));
  EXPECT_FALSE(a.boundaries.empty());
}

TEST(Sweep, CliOutputIsByteIdenticalForJ1AndJ2) {
  SweepSpec spec = small_tumbling(4, 5);
  nlohmann::json doc = parse_json_exact(read(kTumbling), kTumbling);
  doc["parameters"][0]["steps"] = 4;
  doc["parameters"][1]["steps"] = 5;
  doc["refine_width"] = "1/4096";
  std::string dir = testing::TempDir();
  std::string specfile = dir + "/wrenchcert_sweep_spec.json";
  std::ofstream(specfile) << doc.dump();
  for (const char* j : {"1", "2"}) {
    std::string cmd = std::string(WRENCHCERT_CLI) + " sweep " + specfile + " -q -j " + j + " --out " + dir + "/wrenchcert_sweep_j" + j + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  for (const char* ext : {".json", ".csv"}) {
    std::string a = read(dir + "/wrenchcert_sweep_j1" + ext), b = read(dir + "/wrenchcert_sweep_j2" + ext);
    EXPECT_FALSE(a.empty());
    EXPECT_EQ(a, b) << ext;
  }
}

TEST(Sweep, TumblingBoundariesContainTheAnalyticBoundary) {
  SweepSpec spec = load_sweep_spec(kTumbling);
  SweepOptions opt;
  opt.jobs = 2;
  SweepResult r = run_sweep(spec, opt);
  const auto& pt = r.parameters[0];
  const auto& ps = r.parameters[1];
  // 1. Every grid verdict agrees with the analytic condition.
  for (int i = 0; i < pt.steps; ++i)
    for (int j = 0; j < ps.steps; ++j) {
      const SweepSample& s = r.at(i, j);
      EXPECT_EQ(s.internal_force == InternalForceVerdict::may, tumbling_may(s.values[0], s.values[1]))
          << "t = " << to_string(s.values[0]) << ", s = " << to_string(s.values[1]);
    }
  // 2. Every internal-force interval is narrow and straddles the analytic boundary.
  int internal = 0;
  for (const auto& b : r.boundaries) {
    const Rational target = spec.refine_width * (r.parameters[static_cast<std::size_t>(b.axis)].to -
                                                 r.parameters[static_cast<std::size_t>(b.axis)].from);
    EXPECT_LT(b.lo, b.hi);
    EXPECT_LE(b.hi - b.lo, target);
    EXPECT_NE(verdict_label(b.lo_sample, b.kind), verdict_label(b.hi_sample, b.kind));
    std::vector<Rational> lo = b.fixed, hi = b.fixed;
    lo[static_cast<std::size_t>(b.axis)] = b.lo;
    hi[static_cast<std::size_t>(b.axis)] = b.hi;
    if (b.kind == BoundaryKind::internal_force) {
      ++internal;
      EXPECT_NE(tumbling_may(lo[0], lo[1]), tumbling_may(hi[0], hi[1]))
          << "interval [" << to_string(b.lo) << ", " << to_string(b.hi) << "] along " << b.axis;
      EXPECT_EQ(b.lo_sample.internal_force == InternalForceVerdict::may, tumbling_may(lo[0], lo[1]));
    } else {
      // Certified: re-evaluate both ends from scratch.
      EXPECT_EQ(stability_label(sample_at(spec, lo)), stability_label(b.lo_sample));
      EXPECT_EQ(stability_label(sample_at(spec, hi)), stability_label(b.hi_sample));
    }
  }
  // 3. Every analytic change between grid neighbours has its interval.
  int expected = 0;
  for (int i = 0; i < pt.steps; ++i)
    for (int j = 0; j < ps.steps; ++j) {
      if (i + 1 < pt.steps && tumbling_may(pt.value(i), ps.value(j)) != tumbling_may(pt.value(i + 1), ps.value(j))) ++expected;
      if (j + 1 < ps.steps && tumbling_may(pt.value(i), ps.value(j)) != tumbling_may(pt.value(i), ps.value(j + 1))) ++expected;
    }
  EXPECT_EQ(internal, expected);
  EXPECT_GT(expected, 20);  // both branches of the boundary (s = 1/2 and the floor-cone curve) are crossed
}

TEST(Sweep, BoundaryDecimalsTellTheEndsApart) {
  // Centre of mass x = (d - 1)·10^20 over the floor support [-1, 1]: the
  // stability verdict changes at d = 1 + 10^-20 (stable, then unstable
  // equilibrium exactly there, then no equilibrium).
  SweepSpec spec = parse_sweep_spec(
      R"J({"template": {"dimension": 2, "object": {"weight": 1, "center_of_mass": ["(d - 1)*10^20", "1/2"]},
           "friction": {"mu": "1/2", "edges": 2},
           "contacts": [{"kind": "environment", "position": [-1, 0], "normal": [0, 1]},
                        {"kind": "environment", "position": [1, 0], "normal": [0, 1]}]},
          "parameters": [{"name": "d", "from": "1", "to": "1.00000000000000000002", "steps": 9}],
          "refine_width": "1/1000"})J",
      "narrow");
  SweepResult r = run_sweep(spec);
  nlohmann::json j = sweep_to_json(r, 17);
  ASSERT_EQ(j["boundaries"].size(), 2u);
  const Rational at = Q("1.00000000000000000001");
  for (const auto& b : j["boundaries"]) {
    Rational lo = Q(b["lo"].get<std::string>().c_str()), hi = Q(b["hi"].get<std::string>().c_str());
    EXPECT_TRUE((lo < at && hi == at) || (lo == at && hi > at));
    std::string lo_text = b["lo_decimal"], hi_text = b["hi_decimal"];
    Rational lo_dec = Q(lo_text.c_str()), hi_dec = Q(hi_text.c_str());
    EXPECT_LT(lo_dec, hi_dec) << lo_text << " " << hi_text;
    // 17 digits would print both as 1.0000000000000000; the ends differ
    // after the 20th decimal (2·10^-23 apart), so more than 21 characters.
    EXPECT_GE(lo_text.size(), 22u) << lo_text;
    // Still correctly rounded: within half a unit of the last digit shown.
    EXPECT_LE(abs(lo_dec - lo), Q("1e-22"));
    EXPECT_LE(abs(hi_dec - hi), Q("1e-22"));
  }
  // A normal range keeps --digits: the tumbling boundaries print at 17 digits.
  SweepSpec t = small_tumbling(5, 6);
  t.refine_width = Rational(1, 1000);
  SweepResult rt = run_sweep(t);
  nlohmann::json jt = sweep_to_json(rt, 17);
  ASSERT_FALSE(jt["boundaries"].empty());
  for (const auto& b : jt["boundaries"]) {
    EXPECT_EQ(b["lo_decimal"], to_decimal(Q(b["lo"].get<std::string>().c_str()), 17));
    EXPECT_EQ(b["hi_decimal"], to_decimal(Q(b["hi"].get<std::string>().c_str()), 17));
  }
}
