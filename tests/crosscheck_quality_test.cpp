// crosscheck --quality: the peers' float grasp and balance measures
// (GraspIt!'s qhull epsilon_L1, force closure and volume; hpp's generator
// margin with GLPK) against the hand-derived values of the cases'
// "expected.quality" blocks (docs/derivations.md), and how crosscheck
// judges them (docs/crosscheck.md#grasp-and-balance-measures).
#include "wrenchcert/crosscheck.h"

#include "hull/float_gws.h"
#include "test_support.h"
#include "tools/seed_float_lp.h"
#include "wrenchcert/case_io.h"

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <unistd.h>

using namespace wrenchcert;
namespace fs = std::filesystem;

namespace {

const std::string kCases = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/";

CrosscheckResult run(const Model& m, GwsQhull mode = GwsQhull::graspit) {
  AnalyzeOptions ao;
  ao.quality = true;
  CrosscheckOptions co;
  co.quality = true;
  co.qhull = mode;
  return crosscheck(m, analyze(m, ao), co);
}

CrosscheckResult run(const std::string& rel, GwsQhull mode = GwsQhull::graspit) { return run(load_case(kCases + rel), mode); }

// |v - x| <= 1e-9 absolutely or relatively: the tolerance crosscheck uses.
bool close(double v, double x) { return std::fabs(v - x) <= 1e-9 || std::fabs(v - x) <= 1e-9 * std::fabs(x); }

double value_of(const std::string& rational) { return to_double(*parse_rational(rational)); }

// The cases of cases/quality and cases/peers whose expected.quality block
// gives the measures (derived by hand in docs/derivations.md).
std::vector<std::string> quality_cases() {
  std::vector<std::string> out;
  for (const auto& f : testing_support::case_files()) {
    const std::string rel = fs::relative(f, kCases).string();
    if (rel.rfind("quality/", 0) != 0 && rel.rfind("peers/", 0) != 0) continue;
    auto doc = nlohmann::json::parse(testing_support::read_file(f));
    if (doc.contains("expected") && doc["expected"].contains("quality")) out.push_back(f);
  }
  return out;
}

class QualityFloat : public ::testing::TestWithParam<std::string> {};

TEST_P(QualityFloat, FloatValuesAgreeWithTheHandDerivedOnes) {
  const auto ex = nlohmann::json::parse(testing_support::read_file(GetParam()))["expected"]["quality"];
  CrosscheckResult r = run(load_case(GetParam()));
  ASSERT_TRUE(r.quality);
  const QualityCrosscheck& q = *r.quality;
  const FloatGwsResult& g = q.gws;
  SCOPED_TRACE(to_text(r));

  if (ex.contains("volume_l1")) {
    const double vol = value_of(ex["volume_l1"].get<std::string>());
    // A full-dimensional GWS_L1 is hulled; qhull fails only on flat ones,
    // where GraspIt!'s volume 0 after the failure is the right value.
    if (vol > 0) EXPECT_EQ(g.status, FloatHullStatus::hull);
    ASSERT_NE(g.status, FloatHullStatus::failed);
    EXPECT_TRUE(close(g.volume, vol)) << g.volume << " vs " << vol;
    EXPECT_TRUE(q.volume_l1.agree);
  }
  if (ex.contains("epsilon_l1_sign")) {
    const int s = ex["epsilon_l1_sign"].get<int>();
    const double eps = s * std::sqrt(value_of(ex["epsilon_l1_squared"].get<std::string>()));
    if (g.status == FloatHullStatus::hull) {
      if (s >= 0) {
        EXPECT_TRUE(close(g.epsilon, eps)) << g.epsilon << " vs " << eps;
      } else {  // the most violated facet: minus a lower bound on the distance
        EXPECT_LE(g.epsilon, 1e-9);
        EXPECT_GE(g.epsilon, eps - 1e-9);
      }
      EXPECT_TRUE(q.epsilon_l1.agree);
    } else {
      // No hull (a flat or too small GWS_L1): GraspIt! reports -1, which
      // agrees with an origin outside and not with one on the boundary.
      EXPECT_EQ(g.status, FloatHullStatus::qhull_error);
      EXPECT_EQ(g.graspit_epsilon, -1.0);
      EXPECT_EQ(q.epsilon_l1.agree, s < 0);
      EXPECT_EQ(q.epsilon_l1.sign_agree, s < 0);
    }
    // GraspIt!'s force closure is right away from the boundary (nearer than
    // the tolerance it is the joggle's: matrix_rounding_flips_epsilon_sign).
    if (std::fabs(eps) > 1e-9 && ex.contains("force_closure")) {
      EXPECT_EQ(g.force_closure, ex["force_closure"].get<bool>());
      EXPECT_TRUE(q.force_closure_agree);
    }
  }
  if (ex.contains("generator_margin")) {
    const std::string m = ex["generator_margin"].get<std::string>();
    if (m == "inf") {
      EXPECT_EQ(q.float_margin.status, FloatStatus::unbounded);
    } else if (m == "infeasible") {
      EXPECT_EQ(q.float_margin.status, FloatStatus::infeasible);
    } else {
      ASSERT_EQ(q.float_margin.status, FloatStatus::optimal);
      EXPECT_TRUE(close(q.float_margin.value, value_of(m))) << q.float_margin.value << " vs " << m;
    }
    EXPECT_TRUE(q.generator_margin.agree);
    EXPECT_TRUE(q.generator_margin.sign_agree);
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, QualityFloat, ::testing::ValuesIn(quality_cases()), testing_support::case_name);

TEST(CrosscheckQuality, OriginOnTheBoundaryIsBorderline) {
  // planar_pinch_on_floor_frictionless: epsilon_L1 = 0 exactly with a
  // full-dimensional GWS_L1 (volume 1/3, docs/derivations.md).
  for (GwsQhull mode : {GwsQhull::graspit, GwsQhull::triangulated}) {
    CrosscheckResult r = run("quality/planar_pinch_on_floor_frictionless.json", mode);
    SCOPED_TRACE(to_text(r));
    ASSERT_TRUE(r.quality);
    EXPECT_EQ(r.quality->epsilon_l1.exact_class, 0);
    EXPECT_EQ(r.quality->gws.status, FloatHullStatus::hull);
    EXPECT_LE(std::fabs(r.quality->gws.epsilon), 1e-9);
    EXPECT_TRUE(r.quality->epsilon_l1.borderline);
    EXPECT_TRUE(r.borderline());
  }
  // Not joggled, the facet through the origin has offset 0 exactly (the data
  // are small integers and halves): no facet has offset > 0, which
  // GraspIt!'s test reads as force closure, against the exact "no".
  CrosscheckResult t = run("quality/planar_pinch_on_floor_frictionless.json", GwsQhull::triangulated);
  EXPECT_EQ(t.quality->gws.epsilon, 0.0);
  EXPECT_TRUE(t.quality->gws.force_closure);
  EXPECT_FALSE(t.quality->force_closure_agree);
  EXPECT_TRUE(t.wrong_sign_or_verdict());
  EXPECT_FALSE(t.agree());
}

TEST(CrosscheckQuality, RoundingGetsTheSignOfEpsilonWrong) {
  // matrix_rounding_flips_epsilon_sign (docs/derivations.md): exactly,
  // epsilon_L1 = -1/sqrt(2^123 + 2^62 + 1) < 0; in double 1 + 2^-60 is 1 and
  // the rounded edge (-1, -1)-(1, 1) passes through the origin, so qhull
  // without joggle finds the offset 0: a wrong sign, within tolerance.
  CrosscheckResult t = run("quality/matrix_rounding_flips_epsilon_sign.json", GwsQhull::triangulated);
  SCOPED_TRACE(to_text(t));
  ASSERT_TRUE(t.quality);
  const QualityCrosscheck& q = *t.quality;
  EXPECT_EQ(q.epsilon_l1.exact_class, -1);
  EXPECT_EQ(q.epsilon_l1.exact_text, "-sqrt(1/10633823966279326987842142500670144513)");
  ASSERT_EQ(q.gws.status, FloatHullStatus::hull);
  EXPECT_EQ(q.gws.epsilon, 0.0);
  EXPECT_FALSE(q.epsilon_l1.sign_agree);
  EXPECT_TRUE(q.epsilon_l1.agree);  // |0 - (-3.07e-19)| is far within 1e-9
  EXPECT_TRUE(q.epsilon_l1.borderline);
  EXPECT_TRUE(q.wrong_sign_or_verdict());
  EXPECT_TRUE(t.wrong_sign_or_verdict());
  EXPECT_FALSE(q.outside_tolerance());
  // GraspIt!'s force closure test (no facet offset > 0) says yes.
  EXPECT_FALSE(q.force_closure_agree);
  // The area is 2 for every value of 2^-60 (base AC, height 2).
  EXPECT_EQ(q.gws.volume, 2.0);
  EXPECT_TRUE(q.volume_l1.agree);

  // Joggled (GraspIt!'s options) the sign is the joggle's, about 1e-11: within
  // tolerance of 0, so borderline whichever way it falls.
  CrosscheckResult j = run("quality/matrix_rounding_flips_epsilon_sign.json", GwsQhull::graspit);
  ASSERT_EQ(j.quality->gws.status, FloatHullStatus::hull);
  EXPECT_GT(j.quality->gws.joggle, 0);
  EXPECT_LE(std::fabs(j.quality->gws.epsilon), 1e-9);
  EXPECT_TRUE(j.quality->epsilon_l1.borderline);
  EXPECT_TRUE(j.borderline());
}

TEST(CrosscheckQuality, NotRepresentableInDoubleIsAResult) {
  // W with an entry 1e400: the exact side answers, the float side reports.
  Model m = parse_case(R"J({"matrix": {"W0": [[1, -1, 0, 0], [0, 0, 1, -1]],
                                        "W":  [["1e400", -1, 0, 0], [0, 0, 1, -1]]}})J",
                       "huge.json");
  CrosscheckResult r = run(m);
  SCOPED_TRACE(to_text(r));
  ASSERT_TRUE(r.quality);
  EXPECT_EQ(r.quality->gws.status, FloatHullStatus::failed);
  EXPECT_NE(r.quality->gws.note.find("not representable"), std::string::npos);
  EXPECT_EQ(r.quality->float_margin.status, FloatStatus::failed);
  EXPECT_FALSE(r.quality->epsilon_l1.sign_agree);
  EXPECT_FALSE(r.quality->epsilon_l1.agree);
  EXPECT_FALSE(r.quality->force_closure_agree);
  EXPECT_FALSE(r.agree());
  const auto j = to_json(r);
  EXPECT_EQ(j["quality"]["qhull"]["status"], "failed");
  EXPECT_EQ(j["quality"]["generator_margin"]["float_status"], "failed");
}

TEST(CrosscheckQuality, UnavailableMeasuresSaySo) {
  // Matrix mode without W: no grasp wrenches, nothing to judge.
  Model m = parse_case(R"J({"matrix": {"W0": [[1, -1], [0, 1]]}})J", "w0only.json");
  CrosscheckResult r = run(m);
  ASSERT_TRUE(r.quality);
  EXPECT_FALSE(r.quality->epsilon_l1.available);
  EXPECT_NE(r.quality->epsilon_l1.unavailable.find("matrix.W"), std::string::npos);
  EXPECT_FALSE(r.quality->generator_margin.available);
  EXPECT_TRUE(r.quality->agree());
  EXPECT_NE(to_text(r).find("epsilon_L1: unavailable"), std::string::npos);
  EXPECT_TRUE(to_json(r)["quality"]["epsilon_l1"].contains("unavailable"));
}

TEST(FloatGws, HullOfATetrahedronAndTooFewPoints) {
  using namespace internal;
  // The tetrahedron of planar_four_frictionless_force_closure: epsilon^2 = 1/8, volume 2/3.
  const std::vector<std::vector<double>> t{{1, 0, -0.5}, {-1, 0, -0.5}, {0, -1, 0.5}, {0, 1, 0.5}};
  for (GwsQhullMode mode : {GwsQhullMode::graspit, GwsQhullMode::triangulated}) {
    FloatGwsHull h = float_gws_hull(t, mode);
    ASSERT_TRUE(h.hull);
    EXPECT_EQ(h.facets, 4u);
    EXPECT_EQ(h.positive_offsets, 0u);
    EXPECT_NEAR(h.min_minus_offset, std::sqrt(0.125), 1e-9);
    EXPECT_NEAR(h.volume, 2.0 / 3.0, 1e-9);
    EXPECT_EQ(h.joggle > 0, mode == GwsQhullMode::graspit);
  }
  // Moved by (0, 0, 2): the origin is outside, beyond the two lower facets.
  std::vector<std::vector<double>> up = t;
  for (auto& p : up) p[2] += 2;
  FloatGwsHull o = float_gws_hull(up, GwsQhullMode::triangulated);
  ASSERT_TRUE(o.hull);
  EXPECT_GT(o.positive_offsets, 0u);
  EXPECT_LT(o.min_minus_offset, 0);
  // Three points in R^3: qhull needs four (its error QH6214).
  FloatGwsHull f = float_gws_hull({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, GwsQhullMode::graspit);
  EXPECT_FALSE(f.hull);
  EXPECT_NE(f.qhull_exit, 0);
  EXPECT_NE(f.message.find("QH6214"), std::string::npos) << f.message;
}

TEST(FloatGeneratorMargin, HandSolvedLps) {
  using internal::float_generator_margin;
  auto col = [](std::vector<long> v) {
    WrenchColumn c;
    for (long x : v) c.wrench.push_back(Rational(x));
    return c;
  };
  // k1 + 2 k2 = 3 (q = -3): max min(k1, k2) is at k1 = k2 = 1.
  FloatLpResult a = float_generator_margin({col({1}), col({2})}, {Rational(-3)});
  ASSERT_EQ(a.status, FloatStatus::optimal);
  EXPECT_NEAR(a.value, 1.0, 1e-12);
  // Columns 1 and -1 cancel: the margin is unbounded.
  EXPECT_EQ(float_generator_margin({col({1}), col({-1})}, {Rational(0)}).status, FloatStatus::unbounded);
  // -q = (0, 1) is not in the span of (1, 0): infeasible.
  EXPECT_EQ(float_generator_margin({col({1, 0})}, {Rational(0), Rational(-1)}).status, FloatStatus::infeasible);
}

int cli(const std::string& args, std::string* out = nullptr) {
  const auto dir = fs::temp_directory_path() / ("wrenchcert_qcross_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto r = testing_support::run_shell(WRENCHCERT_SOURCE_DIR, dir, "\"$W\" " + args);
  if (out) *out = r.out;
  fs::remove_all(dir);
  return r.status;
}

TEST(CrosscheckQualityCli, FlagsJsonAndExitCodes) {
  std::string out;
  EXPECT_EQ(cli("crosscheck --quality cases/quality/planar_four_frictionless_force_closure.json", &out), 0);
  EXPECT_NE(out.find("epsilon_L1 exact: 0.35355339059327379 = sqrt(1/8)"), std::string::npos) << out;
  EXPECT_NE(out.find("with a grasp measure outside tolerance"), std::string::npos) << out;
  EXPECT_EQ(cli("crosscheck --quality --json cases/quality/matrix_rounding_flips_epsilon_sign.json", &out), 5);
  auto j = nlohmann::json::parse(out);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0]["quality"]["epsilon_l1"]["exact_text"], "-sqrt(1/10633823966279326987842142500670144513)");
  EXPECT_EQ(j[0]["quality"]["force_closure"]["agree"], false);
  EXPECT_EQ(j[0]["wrong_sign_or_verdict"], true);
  // Without --quality nothing about the measures is printed.
  EXPECT_EQ(cli("crosscheck cases/quality/planar_four_frictionless_force_closure.json", &out), 0);
  EXPECT_EQ(out.find("epsilon_L1"), std::string::npos);
  EXPECT_EQ(out.find("grasp measure"), std::string::npos);
  // --qhull needs --quality, and a known mode.
  EXPECT_EQ(cli("crosscheck --qhull triangulated cases/quality/planar_cantilever.json"), 64);
  EXPECT_EQ(cli("crosscheck --quality --qhull QX cases/quality/planar_cantilever.json"), 64);
}

// docs/crosscheck.md's examples that exit 5 (the docs-examples test runs only
// commands that succeed): the block after the marker, and the summary line
// of the shipped cases.
TEST(CrosscheckQualityCli, DocsExamplesAreCurrent) {
  const std::string doc = testing_support::read_file(std::string(WRENCHCERT_SOURCE_DIR) + "/docs/crosscheck.md");
  const std::string marker = "<!-- crosscheck example, exit 5: wrenchcert ";
  const auto at = doc.find(marker);
  ASSERT_NE(at, std::string::npos);
  const auto args_end = doc.find(" -->", at);
  const std::string args = doc.substr(at + marker.size(), args_end - at - marker.size());
  const auto open = doc.find("```\n", args_end);
  const auto first = doc.find('\n', open + 4);  // the "$ ..." line
  const auto close = doc.find("```\n", first);
  const std::string block = doc.substr(first + 1, close - first - 1);
  std::string out;
  EXPECT_EQ(cli(args, &out), 5);
  EXPECT_EQ(out, block) << "docs/crosscheck.md: the example of `wrenchcert " << args << "` is stale";

  const std::string summary_cmd = "$ wrenchcert crosscheck --quality cases/quality/*.json cases/peers/*.json | tail -1\n";
  const auto s = doc.find(summary_cmd);
  ASSERT_NE(s, std::string::npos);
  const auto line_start = s + summary_cmd.size();
  const std::string line = doc.substr(line_start, doc.find('\n', line_start) - line_start + 1);
  const auto dir = fs::temp_directory_path() / ("wrenchcert_qcross_sum_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto r = testing_support::run_shell(WRENCHCERT_SOURCE_DIR, dir,
                                      "\"$W\" crosscheck --quality cases/quality/*.json cases/peers/*.json | tail -1");
  fs::remove_all(dir);
  EXPECT_EQ(r.out, line) << "docs/crosscheck.md: the summary of the shipped cases is stale";
}

}  // namespace
