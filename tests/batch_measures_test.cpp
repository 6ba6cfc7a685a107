// batch --measures: each result line's analysis is what `analyze --measures
// LIST --json` prints for that case (compact), and a bad list is a usage error.
#include "test_support.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

namespace fs = std::filesystem;
using wrenchcert::testing_support::run_shell;

TEST(BatchMeasures, VerdictFirstLinesEqualAnalyze) {
  const fs::path dir = fs::temp_directory_path() / ("wrenchcert_batch_measures_" + std::to_string(::getpid()));
  fs::create_directories(dir / "work");
  const std::string seed = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json";
  const std::string box = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/planar_box_on_floor_friction.json";
  std::ofstream(dir / "work" / "in.jsonl") << "{\"id\": \"seed\", \"path\": \"" << seed << "\"}\n{\"id\": \"box\", \"path\": \""
                                           << box << "\"}\n";
  const std::string list = "verdict,z1,internal_force";
  auto r = run_shell(dir / "work", dir, "\"$W\" batch in.jsonl --out out.jsonl -j 2 --measures " + list);
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream in(dir / "work" / "out.jsonl");
  std::string line;
  for (const std::string& path : {seed, box}) {
    ASSERT_TRUE(std::getline(in, line));
    const auto got = nlohmann::json::parse(line).at("analysis");
    auto a = run_shell(dir / "work", dir, "\"$W\" analyze " + path + " --json --measures " + list);
    ASSERT_EQ(a.status, 0) << a.err;
    EXPECT_EQ(got, nlohmann::json::parse(a.out)) << path;
    EXPECT_FALSE(got.contains("polyhedron") && !got["polyhedron"].is_null()) << "the verdict-first route built P";
  }
  r = run_shell(dir / "work", dir, "\"$W\" batch in.jsonl --out out2.jsonl --measures verdict,volume");
  EXPECT_EQ(r.status, 64) << r.err;
  EXPECT_FALSE(fs::exists(dir / "work" / "out2.jsonl"));
  fs::remove_all(dir);
}
