// Helpers shared by the test files: the bundled case files and their names.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <cstdlib>

#include <sys/wait.h>

namespace wrenchcert::testing_support {

/// Every cases/**/*.json, sorted (sweep specs are *.sweep and not included).
inline std::vector<std::string> case_files() {
  namespace fs = std::filesystem;
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(WRENCHCERT_SOURCE_DIR) / "cases"))
    if (e.is_regular_file() && e.path().extension() == ".json") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// The whole file as bytes ("" if unreadable).
inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// GoogleTest parameter name of a case file: its path below cases/, alphanumeric.
inline std::string case_name(const ::testing::TestParamInfo<std::string>& info) {
  namespace fs = std::filesystem;
  std::string rel = fs::relative(info.param, fs::path(WRENCHCERT_SOURCE_DIR) / "cases").string();
  for (auto& ch : rel)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return rel;
}

#ifdef WRENCHCERT_CLI
/// What one run of the wrenchcert binary did.
struct CliRun {
  int status = -1;   ///< exit code (-1: did not exit normally)
  std::string out, err;
};

/// Run `shell` under sh in `work_dir`, with "$W" the wrenchcert binary; its
/// stdout and stderr go to files in `scratch` (outside `work_dir`, so a test
/// can list what the command wrote) unless the command redirects them.
inline CliRun run_shell(const std::filesystem::path& work_dir, const std::filesystem::path& scratch,
                        const std::string& shell) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt", script = scratch / "cmd.sh";
  std::ofstream(script) << "cd \"" << work_dir.string() << "\" || exit 99\nW=\"" << WRENCHCERT_CLI << "\"\n"
                        << shell << "\n";
  const std::string cmd = "sh \"" + script.string() + "\" >\"" + out.string() + "\" 2>\"" + err.string() + "\"";
  const int rc = std::system(cmd.c_str());
  CliRun r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.out = read_file(out.string());
  r.err = read_file(err.string());
  return r;
}
#endif

}  // namespace wrenchcert::testing_support
