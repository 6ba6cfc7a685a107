// The command line's inputs and outputs (docs/robustness.md#outputs,
// README.md#exit-codes), through the built binary: an output that is an
// input is refused (64) and the input left byte-identical; write failures
// are exit 74 with the OS's reason and keep the previous file; cases come
// from "-", pipes, FIFOs and /dev/fd/N; output paths are checked before any
// computing; bad option values are 64; stdout stays empty on every error.
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using wrenchcert::testing_support::CliRun;

namespace {

const std::string kSeed = std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json";

// A 5 x 4 sweep (as in tests/draw_test.cpp): quick.
const char* kSmallSpec = R"J({"template": {"dimension": 2, "object": {"weight": 1},
  "contacts": [{"kind": "environment", "position": [-1, -1], "normal": [0, 1], "mu": "mu"},
               {"kind": "environment", "position": [1, -1], "normal": [0, 1], "mu": "mu"},
               {"kind": "environment", "position": ["x", 1], "normal": [0, -1], "mu": "mu"}]},
  "parameters": [{"name": "x", "from": -2, "to": 2, "steps": 5}, {"name": "mu", "from": 0, "to": 1, "steps": 4}],
  "refine_width": "1/64"})J";

std::string slurp(const fs::path& p) { return wrenchcert::testing_support::read_file(p.string()); }

class CliIo : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wrenchcert_cli_io_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
    fs::copy_file(kSeed, work("c.json"));
    case_bytes_ = slurp(work("c.json"));
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path work(const std::string& name) const { return dir_ / "work" / name; }

  // `shell` runs in work/ under sh; "$W" is the binary.  Its stdout and
  // stderr go to files outside work/ unless the command redirects them.
  CliRun sh(const std::string& shell) const { return wrenchcert::testing_support::run_shell(dir_ / "work", dir_, shell); }
  CliRun cli(const std::string& args) const { return sh("exec \"$W\" " + args); }
  std::vector<std::string> listing() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_ / "work")) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }

  fs::path dir_;
  std::string case_bytes_;
};

void expect_refused(const CliRun& r, const std::string& needle) {
  EXPECT_EQ(r.status, 64) << r.err;
  EXPECT_EQ(r.out, "") << "stdout must stay empty on an error";
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST_F(CliIo, OutputThatIsAnInputIsRefusedUnderEveryName) {
  fs::create_symlink("c.json", work("link.json"));
  fs::create_hard_link(work("c.json"), work("hard.json"));
  // draw needs a picture name, sweep a PREFIX.json: the same case under those names.
  fs::create_symlink("c.json", work("link.png"));
  std::ofstream(work("spec.json")) << kSmallSpec;
  const std::string spec_bytes = slurp(work("spec.json"));
  fs::create_symlink("spec.json", work("speclink.json"));
  for (const std::string& out : std::vector<std::string>{"c.json", "./c.json", "link.json", "hard.json", (dir_ / "work/c.json").string()}) {
    SCOPED_TRACE(out);
    expect_refused(cli("analyze c.json --certificate " + out), "same file as the input");
    expect_refused(cli("export c.json --format ine --out " + out), "same file as the input");
  }
  expect_refused(cli("draw c.json --out link.png"), "same file as the input");
  expect_refused(cli("sweep spec.json -q --out spec"), "same file as the input");
  expect_refused(cli("sweep ./spec.json -q --out speclink"), "same file as the input");
  EXPECT_EQ(slurp(work("c.json")), case_bytes_);
  EXPECT_EQ(slurp(work("spec.json")), spec_bytes);
}

TEST_F(CliIo, WritingToAFullDeviceFails) {
  CliRun r = sh("exec \"$W\" analyze c.json >/dev/full");
  EXPECT_EQ(r.status, 74) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  r = sh("exec \"$W\" export c.json --format ine >/dev/full");
  EXPECT_EQ(r.status, 74) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  r = cli("export c.json --format ine --out /dev/full");
  EXPECT_EQ(r.status, 74) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  r = cli("analyze c.json --certificate /dev/full");
  EXPECT_EQ(r.status, 74) << r.err;
  EXPECT_EQ(r.out, "");
}

TEST_F(CliIo, FileSizeLimitKeepsThePreviousGoodFile) {
  CliRun good = cli("analyze c.json --certificate cert.json");
  ASSERT_EQ(good.status, 0) << good.err;
  const std::string before = slurp(work("cert.json"));
  ASSERT_GT(before.size(), 2048u);  // larger than the limit below, so the write must fail
  // ulimit -f counts 512-byte blocks in POSIX sh: 2 blocks = 1 KiB.
  CliRun r = sh("ulimit -f 2 && exec \"$W\" analyze c.json --certificate cert.json");
  EXPECT_EQ(r.status, 74) << r.err;
  EXPECT_NE(r.err.find("File too large"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(slurp(work("cert.json")), before);
  EXPECT_EQ(listing(), (std::vector<std::string>{"c.json", "cert.json"})) << "a temporary file was left behind";
}

TEST_F(CliIo, CaseFromStandardInputPipeFifoAndDevFd) {
  CliRun file = cli("analyze c.json --json");
  ASSERT_EQ(file.status, 0) << file.err;
  // The same analysis; only the name of the source differs.
  auto renamed = [](std::string s, const std::string& from, const std::string& to) {
    for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
    return s;
  };
  CliRun r = sh("cat c.json | exec \"$W\" analyze - --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, renamed(file.out, "\"c.json\"", "\"<stdin>\""));
  r = sh("exec \"$W\" analyze - --json < c.json");
  EXPECT_EQ(r.out, renamed(file.out, "\"c.json\"", "\"<stdin>\""));
  r = sh("cat c.json | exec \"$W\" analyze /dev/fd/0 --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, renamed(file.out, "\"c.json\"", "\"/dev/fd/0\""));
  r = sh("exec \"$W\" analyze /dev/fd/3 --json 3<c.json");
  EXPECT_EQ(r.out, renamed(file.out, "\"c.json\"", "\"/dev/fd/3\""));
  ASSERT_EQ(::mkfifo(work("fifo").c_str(), 0600), 0);
  r = sh("cat c.json > fifo & exec \"$W\" analyze fifo --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, renamed(file.out, "\"c.json\"", "\"fifo\""));
}

TEST_F(CliIo, EveryReaderTakesStandardInput) {
  CliRun r = sh("cat c.json | exec \"$W\" export - --format ine");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, cli("export c.json --format ine").out);
  r = sh("cat c.json | exec \"$W\" crosscheck - --json");
  EXPECT_NE(r.out.find("<stdin>"), std::string::npos) << r.err;
  r = sh("cat c.json | exec \"$W\" draw - --out p.svg");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(slurp(work("p.svg")).find("<svg"), std::string::npos);
  ASSERT_EQ(cli("analyze c.json --certificate cert.json").status, 0);
  r = sh("cat cert.json | exec \"$W\" check -");
  EXPECT_EQ(r.status, 0) << r.err;
  r = sh("cat c.json | exec \"$W\" certify - --out refs");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(work("refs/stdin.reference.json")));
  // z1 = 67/340 for the seed case (README.md; spec), so z1^2 = 4489/115600.
  r = sh("echo '{\"fixtures\": [{\"case\": \"c.json\", \"quantity\": \"z1_squared\", \"value\": \"4489/115600\"}]}' | "
         "exec \"$W\" verify-fixtures -");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  std::ofstream(work("spec.sweep")) << kSmallSpec;
  r = sh("cat spec.sweep | exec \"$W\" sweep - -q");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("{", 0), 0u) << "no outputs: the JSON on stdout";
  EXPECT_EQ(r.out, cli("sweep spec.sweep -q").out);
  expect_refused(cli("crosscheck - - < c.json"), "standard input");
}

TEST_F(CliIo, ReadErrorsSayWhat) {
  fs::create_directories(work("sub"));
  CliRun r = cli("analyze sub");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("sub: is a directory"), std::string::npos) << r.err;
  r = cli("analyze missing.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("missing.json: does not exist"), std::string::npos) << r.err;
  r = cli("check missing.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

TEST_F(CliIo, OutputPathsAreCheckedBeforeComputing) {
  std::ofstream(work("spec.sweep")) << kSmallSpec;
  expect_refused(cli("sweep spec.sweep -q --out P --map m.jpg"), ".svg or .png");
  EXPECT_FALSE(fs::exists(work("P.json")));
  EXPECT_FALSE(fs::exists(work("P.csv")));
  expect_refused(cli("sweep spec.sweep -q --out nodir/P"), "does not exist");
  expect_refused(cli("sweep spec.sweep -q --out P --zmap nodir/z.png"), "does not exist");
  EXPECT_FALSE(fs::exists(work("P.json")));
  expect_refused(cli("sweep spec.sweep -q --out P --map m.svg --zmap ./m.svg"), "named twice");
  expect_refused(cli("draw c.json --out nodir/p.png"), "does not exist");
  expect_refused(cli("draw c.json --out p.jpg"), ".svg or .png");
  expect_refused(cli("export c.json --format ext --out nodir/x.ext"), "does not exist");
  fs::create_directories(work("d"));
  expect_refused(cli("analyze c.json --certificate d"), "is a directory");
  // certify refuses an output directory that is a file, before analysing.
  std::ofstream(work("plainfile")) << "x";
  expect_refused(cli("certify c.json --out plainfile"), "not a directory");
  // Only what was asked for: --map alone writes the map, no PREFIX files.
  CliRun r = cli("sweep spec.sweep -q --map m.png");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(work("m.png")));
  EXPECT_FALSE(fs::exists(work("sweep.json")));
  EXPECT_FALSE(fs::exists(work("sweep.csv")));
}

TEST_F(CliIo, BadOptionValuesAreUsageErrors) {
  for (const std::string args :
       {"analyze c.json --max-contacts -5", "analyze c.json --max-edges -1", "analyze c.json --digits 5",
        "analyze c.json --max-file-bytes 99999999999999999999999", "analyze c.json --max-digits 1.5",
        "crosscheck c.json --tolerance nan", "crosscheck c.json --tolerance -1", "draw c.json --out p.png --width 10",
        "analyze c.json --no-such-flag", "analyze"}) {
    SCOPED_TRACE(args);
    CliRun r = cli(args);
    EXPECT_EQ(r.status, 64) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(r.err.empty());
  }
  std::ofstream(work("spec.sweep")) << kSmallSpec;
  expect_refused(cli("sweep spec.sweep -q --refine-width 2"), "--refine-width");
  expect_refused(cli("sweep spec.sweep -q --out ''"), "empty prefix");
}

}  // namespace
