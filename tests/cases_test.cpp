// Every case file under cases/ that carries an "expected" block is analysed
// and compared exactly.  The expected values come from the seed paper
// (cases/seed) or from hand derivations written down in docs/derivations.md;
// none was produced by wrenchcert.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace wrenchcert;

namespace {

std::vector<std::string> case_files() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(WRENCHCERT_SOURCE_DIR) / "cases"))
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const std::string& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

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
  ASSERT_TRUE(m.squared.has_value()) << what << ": " << m.note;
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

std::string case_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string rel = fs::relative(info.param, fs::path(WRENCHCERT_SOURCE_DIR) / "cases").string();
  for (auto& ch : rel)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return rel;
}

INSTANTIATE_TEST_SUITE_P(Cases, CaseFile, ::testing::ValuesIn(case_files()), case_name);

}  // namespace
