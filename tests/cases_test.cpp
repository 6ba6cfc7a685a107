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

class CaseFile : public ::testing::TestWithParam<std::string> {};

TEST_P(CaseFile, MatchesExpected) {
  const std::string path = GetParam();
  nlohmann::json doc = parse_json_exact(read(path), path);
  if (!doc.contains("expected")) GTEST_SKIP() << "no expected block";
  const auto& ex = doc["expected"];
  Model model = load_case(path);
  Analysis a = analyze(model);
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
}

INSTANTIATE_TEST_SUITE_P(Cases, CaseFile, ::testing::ValuesIn(case_files()), case_name);

}  // namespace
