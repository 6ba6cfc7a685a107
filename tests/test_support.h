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

}  // namespace wrenchcert::testing_support
