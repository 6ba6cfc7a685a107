// Determinism (report.h: "same input, same bytes"): for every case file
// under cases/, two separate runs of `wrenchcert analyze --json` must print
// byte-identical output with the same exit code.  Separate processes, so
// that address-dependent orders (hash tables or pointer sorting inside the
// hull code) would show up as differences.
#include <gtest/gtest.h>

#include "test_support.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

using wrenchcert::testing_support::case_files;
using wrenchcert::testing_support::case_name;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct CliRun {
  int status = -1;
  std::string out;
};

CliRun analyze_json(const std::string& file, const fs::path& out) {
  std::string cmd = std::string("\"") + WRENCHCERT_CLI + "\" analyze \"" + file + "\" --json >\"" + out.string() +
                    "\" 2>/dev/null";
  int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(out)};
}

class Determinism : public ::testing::TestWithParam<std::string> {};

TEST_P(Determinism, TwoRunsByteIdentical) {
  fs::path dir = fs::temp_directory_path() / ("wrenchcert_determinism_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  CliRun a = analyze_json(GetParam(), dir / "a.json");
  CliRun b = analyze_json(GetParam(), dir / "b.json");
  fs::remove_all(dir);
  EXPECT_EQ(a.status, b.status);
  EXPECT_TRUE(a.status == 0 || a.status == 2) << "exit " << a.status;  // a case either analyses or is refused
  EXPECT_EQ(a.out, b.out) << GetParam();
  if (a.status == 0) {
    EXPECT_FALSE(a.out.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Determinism, ::testing::ValuesIn(case_files()), case_name);

}  // namespace
