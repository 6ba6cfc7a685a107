// Examples in the documentation are the program's own output: every fenced
// block in README.md or docs/*.md that follows a marker line
//   <!-- example: wrenchcert ARGS -->
// must equal, byte for byte, what `wrenchcert ARGS` prints on stdout when
// run from the repository root (a first block line "$ ..." showing the
// command is not part of the output).  A stale example fails here.
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;
using wrenchcert::testing_support::read_file;

namespace {

struct Example {
  std::string file, args, expected;
  int line = 0;
};

std::vector<Example> examples_in(const fs::path& path) {
  std::vector<Example> out;
  std::ifstream in(path);
  std::string line;
  int no = 0;
  const std::regex marker(R"(^<!-- example: wrenchcert (.*) -->\s*$)");
  while (std::getline(in, line)) {
    ++no;
    std::smatch m;
    if (!std::regex_match(line, m, marker)) continue;
    Example e{fs::relative(path, WRENCHCERT_SOURCE_DIR).string(), m[1].str(), "", no};
    // The next line opens the fence; collect until it closes.
    if (!std::getline(in, line) || line.rfind("```", 0) != 0) {
      ADD_FAILURE() << e.file << ":" << no << ": an example marker must be followed by a fenced block";
      continue;
    }
    ++no;
    bool first = true;
    while (std::getline(in, line)) {
      ++no;
      if (line.rfind("```", 0) == 0) break;
      if (first && line.rfind("$ ", 0) == 0) {
        first = false;
        continue;
      }
      first = false;
      e.expected += line + "\n";
    }
    out.push_back(std::move(e));
  }
  return out;
}

std::string run_from_root(const std::string& args) {
  fs::path out = fs::temp_directory_path() / ("wrenchcert_docs_example_" + std::to_string(::getpid()) + ".txt");
  std::string cmd = "cd \"" WRENCHCERT_SOURCE_DIR "\" && \"" WRENCHCERT_CLI "\" " + args + " > \"" + out.string() +
                    "\" 2>/dev/null";
  int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << "wrenchcert " << args << " failed";
  std::string text = read_file(out.string());
  fs::remove(out);
  return text;
}

}  // namespace

TEST(DocsExamples, MatchTheProgram) {
  std::vector<fs::path> files{fs::path(WRENCHCERT_SOURCE_DIR) / "README.md"};
  for (const auto& e : fs::directory_iterator(fs::path(WRENCHCERT_SOURCE_DIR) / "docs"))
    if (e.path().extension() == ".md") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  int count = 0;
  for (const auto& f : files)
    for (const auto& e : examples_in(f)) {
      ++count;
      EXPECT_EQ(run_from_root(e.args), e.expected) << e.file << ":" << e.line << ": the example of `wrenchcert "
                                                   << e.args << "` is stale: paste the program's current output";
    }
  EXPECT_GE(count, 1) << "the README's sample output must be marked as an example";
}
