// Every case file under cases/ that carries an "expected" block is analysed
// and compared exactly.  The expected values come from the seed paper
// (cases/seed) or from hand derivations written down in docs/derivations.md;
// none was produced by wrenchcert.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <gtest/gtest.h>

#include "test_support.h"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace wrenchcert;

namespace {

using wrenchcert::testing_support::case_files;
using wrenchcert::testing_support::case_name;
std::string read(const std::string& p) { return wrenchcert::testing_support::read_file(p); }

void expect_measure(const SignedMeasure& m, const nlohmann::json& ex, const char* sign_key, const char* sq_key,
                    const std::string& what) {
  if (ex.contains(sign_key)) EXPECT_EQ(m.sign, ex[sign_key].get<int>()) << what;
  if (!ex.contains(sq_key)) return;
  std::string sq = ex[sq_key].get<std::string>();
  if (sq == "inf") {
    EXPECT_TRUE(m.infinite) << what;
    return;
  }
  EXPECT_FALSE(m.infinite) << what;
  ASSERT_TRUE(m.squared.has_value()) << what << ": " << measure_note(m.basis);
  EXPECT_EQ(*m.squared, *parse_rational(sq)) << what << ": got " << to_string(*m.squared) << ", expected " << sq;
}

// The grasp and balance measures of an "expected.quality" block (docs/case-format.md#the-expected-block).
void expect_quality(const QualityResult& q, const nlohmann::json& ex, const std::string& path) {
  if (ex.contains("force_closure")) {
    ASSERT_TRUE(q.force_closure.available()) << path << ": " << q.force_closure.unavailable;
    EXPECT_EQ(q.force_closure.value->force_closure, ex["force_closure"].get<bool>()) << path;
  }
  for (auto [key, m] : {std::pair{std::string("epsilon_l1"), &q.epsilon_l1}, std::pair{std::string("epsilon_linf"), &q.epsilon_linf}}) {
    if (!ex.contains(key + "_sign") && !ex.contains(key + "_squared")) continue;
    ASSERT_TRUE(m->available()) << path << " " << key << ": " << m->unavailable;
    if (ex.contains(key + "_sign")) EXPECT_EQ(m->value->sign, ex[key + "_sign"].get<int>()) << path << " " << key;
    if (ex.contains(key + "_squared"))
      EXPECT_EQ(m->value->squared, *parse_rational(ex[key + "_squared"].get<std::string>()))
          << path << " " << key << ": got " << to_string(m->value->squared);
  }
  if (ex.contains("volume_l1")) {
    ASSERT_TRUE(q.volume_l1.available()) << path << ": " << q.volume_l1.unavailable;
    EXPECT_EQ(*q.volume_l1.value, *parse_rational(ex["volume_l1"].get<std::string>())) << path << ": got " << to_string(*q.volume_l1.value);
  }
  if (ex.contains("generator_margin") || ex.contains("generator_margin_sign")) {
    ASSERT_TRUE(q.generator_margin.available()) << path << ": " << q.generator_margin.unavailable;
    const GeneratorMargin& g = *q.generator_margin.value;
    if (ex.contains("generator_margin")) {
      const std::string want = ex["generator_margin"].get<std::string>();
      if (want == "inf") EXPECT_EQ(g.status, MarginStatus::unbounded) << path;
      else if (want == "infeasible") EXPECT_EQ(g.status, MarginStatus::infeasible) << path;
      else {
        ASSERT_EQ(g.status, MarginStatus::finite) << path;
        EXPECT_EQ(g.t, *parse_rational(want)) << path << ": got " << to_string(g.t);
      }
    }
    if (ex.contains("generator_margin_sign")) {
      ASSERT_EQ(g.status, MarginStatus::finite) << path;
      EXPECT_EQ(sgn(g.t), ex["generator_margin_sign"].get<int>()) << path << ": got " << to_string(g.t);
    }
  }
  if (ex.contains("support_region")) {
    ASSERT_TRUE(q.support_region.available()) << path << ": " << q.support_region.unavailable;
    const SupportRegion& r = *q.support_region.value;
    const auto& er = ex["support_region"];
    EXPECT_EQ(to_string(r.kind), er["kind"].get<std::string>()) << path;
    for (auto [key, got] : {std::pair{"vertices", &r.vertices}, std::pair{"rays", &r.rays}}) {
      if (!er.contains(key)) continue;
      std::vector<RVec> want;
      for (const auto& v : er[key]) {
        RVec x;
        for (const auto& c : v) x.push_back(*parse_rational(c.get<std::string>()));
        want.push_back(std::move(x));
      }
      EXPECT_EQ(*got, want) << path << " support_region." << key;
    }
  }
}

class CaseFile : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseFile, MatchesExpected) {
  const std::string path = GetParam();
  nlohmann::json doc = parse_json_exact(read(path), path);
  if (!doc.contains("expected")) GTEST_SKIP() << "no expected block";
  const auto& ex = doc["expected"];
  Model model = load_case(path);
  AnalyzeOptions options;
  options.quality = ex.contains("quality");
  Analysis a = analyze(model, options);
  if (ex.contains("stability")) {
    const auto& es = ex["stability"];
    ASSERT_TRUE(a.stability.has_value());
    const StabilityResult& s = *a.stability;
    EXPECT_EQ(to_string(s.verdict), es["verdict"].get<std::string>()) << path;
    if (es.contains("infeasible_contact")) {
      ASSERT_GE(s.infeasible_contact, 0);
      EXPECT_EQ(model.contacts[static_cast<std::size_t>(s.infeasible_contact)].name, es["infeasible_contact"].get<std::string>());
    }
    expect_measure(s.z, es, "z_sign", "z_squared", path + " z");
    expect_measure(s.z1, es, "z1_sign", "z1_squared", path + " z1");
    if (es.contains("facets")) EXPECT_EQ(a.polyhedron->facets.size(), es["facets"].get<std::size_t>()) << path;
  }
  if (ex.contains("internal_force"))
    EXPECT_EQ(to_string(a.internal_force.verdict), ex["internal_force"]["verdict"].get<std::string>()) << path;
  if (ex.contains("quality")) expect_quality(*a.quality, ex["quality"], path);
}

INSTANTIATE_TEST_SUITE_P(Cases, CaseFile, ::testing::ValuesIn(case_files()), case_name);

}  // namespace
