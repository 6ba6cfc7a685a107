// certify / verify-fixtures (fixtures.h).  Reference values: docs/theory.md §8 for the
// seed (z^2 = 4489/129200, z1 = 67/340, internal force never); FNV-1a test
// vectors from the algorithm's published definition.
#include "wrenchcert/fixtures.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace wrenchcert;

namespace {

TEST(Fnv1a, KnownVectors) {
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64_hex("foobar"), "85944171f73967e8");
}

std::string write_tmp(const std::string& name, const std::string& text) {
  fs::path dir = fs::temp_directory_path() / "wrenchcert_fixtures_test";
  fs::create_directories(dir);
  fs::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

const std::string kSeed = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json";

std::vector<FixtureOutcome> run_json(const std::string& entries) {
  std::string path = write_tmp("f.json", "{\"fixtures\": [" + entries + "]}");
  return verify_fixtures(load_fixtures(path));
}

std::string entry(const std::string& q, const std::string& value, const std::string& tol = "") {
  std::string e = "{\"case\": \"" + kSeed + "\", \"quantity\": \"" + q + "\", \"value\": " + value;
  if (!tol.empty()) e += ", \"tolerance\": " + tol;
  return e + "}";
}

TEST(VerifyFixtures, SeedExactAndTolerance) {
  auto out = run_json(entry("z_squared", "\"4489/129200\"") + "," +   // 0: exact, pass
                      entry("z1", "\"67/340\"") + "," +               // 1: exact, pass
                      entry("z", "0.186") + "," +                     // 2: z irrational, no tolerance: fail
                      entry("z", "0.1864", "\"1e-4\"") + "," +        // 3: z = 0.18639898..., pass
                      entry("z", "0.1864", "\"1e-7\"") + "," +        // 4: off by 1.0e-6: fail
                      entry("stability.verdict", "\"stable\"") + "," +  // 5: pass
                      entry("internal_force.verdict", "\"may\"") + "," +  // 6: fail (never)
                      entry("z1_squared", "\"4489/115600\"") + "," +  // 7: pass
                      entry("z", "\"-0.1864\"", "\"1e-4\""));         // 8: wrong sign: fail
  ASSERT_EQ(out.size(), 9u);
  const bool expect[] = {true, true, false, true, false, true, false, true, false};
  for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].pass, expect[i]) << i << ": " << out[i].reason;
  EXPECT_EQ(out[0].reference, "4489/129200");
  EXPECT_EQ(out[1].reference, "67/340");
  EXPECT_EQ(out[2].reference, "sqrt(4489/129200)");
  EXPECT_EQ(out[6].reference, "never");
}

TEST(VerifyFixtures, Csv) {
  std::string path = write_tmp("f.csv", "case,quantity,value,tolerance\n" + kSeed + ",z1,0.197,0.001\n" + kSeed +
                                            ",facets,5,\n");
  auto fx = load_fixtures(path);
  ASSERT_EQ(fx.size(), 2u);
  auto out = verify_fixtures(fx);
  EXPECT_TRUE(out[0].pass) << out[0].reason;  // |67/340 - 0.197| = 0.0000588 <= 0.001
  EXPECT_EQ(out[1].fixture.quantity, FixtureQuantity::facets);
}

TEST(VerifyFixtures, RelativeCasePath) {
  std::string path = write_tmp("rel.json", "{\"fixtures\": [{\"case\": \"" +
                                               fs::relative(kSeed, fs::temp_directory_path() / "wrenchcert_fixtures_test").string() +
                                               "\", \"quantity\": \"z1\", \"value\": \"67/340\"}]}");
  auto out = verify_fixtures(load_fixtures(path));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_TRUE(out[0].pass);
}

void expect_input_error(const std::string& text, const std::string& json_path, const char* name = "bad.json") {
  std::string path = write_tmp(name, text);
  try {
    load_fixtures(path);
    ADD_FAILURE() << "no InputError for " << text;
  } catch (const InputError& e) {
    EXPECT_EQ(e.json_path(), json_path) << e.what();
  }
}

TEST(VerifyFixtures, BadInput) {
  expect_input_error("{\"fixtures\": [{\"case\": \"x.json\", \"quantity\": \"zz\", \"value\": 1}]}", "/fixtures/0/quantity");
  expect_input_error("{\"fixtures\": [{\"case\": \"x.json\", \"quantity\": \"z\", \"value\": \"abc\"}]}", "/fixtures/0/value");
  expect_input_error("{\"fixtures\": [{\"case\": \"x.json\", \"quantity\": \"z\", \"value\": 1, \"tolerance\": \"-1\"}]}",
                     "/fixtures/0/tolerance");
  expect_input_error("{\"fixtures\": [{\"case\": \"x.json\", \"quantity\": \"stability.verdict\", \"value\": \"stable\", \"tolerance\": 1}]}",
                     "/fixtures/0/tolerance");
  expect_input_error("{\"fixtures\": [{\"case\": \"x.json\", \"quantity\": \"stability.verdict\", \"value\": \"wobbly\"}]}",
                     "/fixtures/0/value");
  expect_input_error("{\"fixture\": []}", "/fixture");
  expect_input_error("case,quantity\nx.json,z\n", "line 1", "bad.csv");
}

TEST(Certify, ReferenceJson) {
  Model m = load_case(kSeed);
  std::ifstream in(kSeed, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  nlohmann::json j = reference_json(m, analyze(m), bytes);
  EXPECT_EQ(j["quantities"]["z_squared"], "4489/129200");
  EXPECT_EQ(j["quantities"]["z1"], "67/340");
  EXPECT_EQ(j["quantities"]["internal_force.verdict"], "never");
  EXPECT_EQ(j["case_hash"]["hex"], fnv1a64_hex(bytes));
  EXPECT_TRUE(j.contains("certificate"));
}

}  // namespace
