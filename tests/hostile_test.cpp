// The hostile-input corpus (tests/hostile/): malformed and extreme files,
// each with its expected exit code and a fragment of the message
// (tests/hostile/expected.tsv), plus the inputs that cannot be committed as
// files (a FIFO, a directory, a missing file), made here.  Whatever the
// input: a documented exit code, a message naming the problem, and nothing
// on stdout unless the run succeeded.
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using wrenchcert::testing_support::read_file;

namespace {

struct Outcome {
  int status = -1;
  std::string out, err;
};

Outcome run_in(const fs::path& dir, const std::string& args, const fs::path& scratch) {
  const fs::path out = scratch / "out.txt", err = scratch / "err.txt";
  std::string cmd = "cd \"" + dir.string() + "\" && \"" WRENCHCERT_CLI "\" " + args + " >\"" + out.string() +
                    "\" 2>\"" + err.string() + "\" </dev/null";
  int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, read_file(out.string()), read_file(err.string())};
}

fs::path scratch_dir() {
  fs::path d = fs::temp_directory_path() / ("wrenchcert_hostile_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

}  // namespace

TEST(Hostile, Corpus) {
  const fs::path dir = fs::path(WRENCHCERT_SOURCE_DIR) / "tests" / "hostile";
  const fs::path scratch = scratch_dir();
  std::ifstream manifest(dir / "expected.tsv");
  ASSERT_TRUE(manifest) << "tests/hostile/expected.tsv";
  int rows = 0;
  for (std::string line; std::getline(manifest, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::size_t start = 0;
    for (std::size_t tab; (tab = line.find('\t', start)) != std::string::npos; start = tab + 1)
      f.push_back(line.substr(start, tab - start));
    f.push_back(line.substr(start));
    ASSERT_EQ(f.size(), 4u) << line;
    ++rows;
    ASSERT_TRUE(fs::exists(dir / f[0])) << f[0];
    Outcome o = run_in(dir, f[1] + " " + f[0], scratch);
    const int expected = std::stoi(f[2]);
    EXPECT_EQ(o.status, expected) << f[1] << " " << f[0] << "\n" << o.err;
    if (f[3].empty()) EXPECT_TRUE(o.err.empty()) << f[0] << ": " << o.err;
    else EXPECT_NE(o.err.find(f[3]), std::string::npos) << f[0] << ": " << o.err;
    // Batch commands report each case and a summary on stdout and go on;
    // the others print nothing on an error.
    const bool batch = f[1].rfind("crosscheck", 0) == 0 || f[1].rfind("certify", 0) == 0 || f[1].rfind("verify-fixtures", 0) == 0;
    if (expected != 0 && !batch) EXPECT_TRUE(o.out.empty()) << f[0];
    if (batch) EXPECT_NE(o.out.find("1 bad input"), std::string::npos) << f[0] << ": " << o.out;
  }
  EXPECT_GE(rows, 15);
  fs::remove_all(scratch);
}

TEST(Hostile, FifoDirectoryAndMissingFile) {
  const fs::path scratch = scratch_dir();
  const fs::path work = scratch / "work";
  fs::create_directories(work / "a_directory.json");
  // A FIFO whose writer sends a valid case: it is read like a file.
  ASSERT_EQ(::mkfifo((work / "pipe.json").c_str(), 0600), 0);
  const std::string seed = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json";
  const fs::path out = scratch / "fifo_out.txt";
  const std::string cmd = "cd \"" + work.string() + "\" && (cat \"" + seed + "\" > pipe.json &) && \"" WRENCHCERT_CLI
                          "\" analyze pipe.json > \"" + out.string() + "\" 2>&1 </dev/null";
  int rc = std::system(cmd.c_str());
  EXPECT_TRUE(WIFEXITED(rc) && WEXITSTATUS(rc) == 0) << read_file(out.string());
  EXPECT_NE(read_file(out.string()).find("(exactly 67/340)"), std::string::npos);  // z1, docs/theory.md §8.3

  Outcome d = run_in(work, "analyze a_directory.json", scratch);
  EXPECT_EQ(d.status, 2);
  EXPECT_NE(d.err.find("is a directory"), std::string::npos) << d.err;
  EXPECT_TRUE(d.out.empty());

  Outcome m = run_in(work, "analyze no_such_file.json", scratch);
  EXPECT_EQ(m.status, 2);
  EXPECT_NE(m.err.find("does not exist"), std::string::npos) << m.err;
  EXPECT_TRUE(m.out.empty());
  fs::remove_all(scratch);
}
