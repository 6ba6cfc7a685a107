// `wrenchcert check CERT [--case FILE]`: a certificate is bound to a case
// file on disk only when asked, and the report says which it checked.
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using wrenchcert::testing_support::read_file;

namespace {

struct CliRun {
  int status = -1;
  std::string out, err;
};

CliRun run(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "out.txt", err = dir / "err.txt";
  std::string cmd = "cd \"" WRENCHCERT_SOURCE_DIR "\" && \"" WRENCHCERT_CLI "\" " + args + " >\"" + out.string() +
                    "\" 2>\"" + err.string() + "\"";
  int rc = std::system(cmd.c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, read_file(out.string()), read_file(err.string())};
}

}  // namespace

TEST(CheckCli, CaseBinding) {
  fs::path dir = fs::temp_directory_path() / ("wrenchcert_check_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cert = (dir / "seed.cert.json").string();
  ASSERT_EQ(run("analyze cases/seed/seed_force_controlled.json --certificate " + cert, dir).status, 0);

  CliRun plain = run("check " + cert, dir);
  EXPECT_EQ(plain.status, 0);
  EXPECT_NE(plain.out.find("about the case embedded in the certificate"), std::string::npos) << plain.out;

  CliRun bound = run("check " + cert + " --case cases/seed/seed_force_controlled.json", dir);
  EXPECT_EQ(bound.status, 0) << bound.err;
  EXPECT_NE(bound.out.find("bound to the case file cases/seed/seed_force_controlled.json"), std::string::npos);

  // Another case file: the certificate is not about it (exit 4, the claim /case).
  CliRun other = run("check " + cert + " --case cases/seed/seed_position_controlled.json", dir);
  EXPECT_EQ(other.status, 4);
  EXPECT_NE(other.err.find("failed claim: /case"), std::string::npos) << other.err;
  EXPECT_TRUE(other.out.empty());

  // The same bytes plus a trailing newline: another SHA-256, refused.
  const std::string edited = (dir / "edited.json").string();
  {
    std::ofstream f(edited, std::ios::binary);
    f << read_file(std::string(WRENCHCERT_SOURCE_DIR) + "/cases/seed/seed_force_controlled.json") << "\n";
  }
  EXPECT_EQ(run("check " + cert + " --case " + edited, dir).status, 4);

  // Standard input cannot be both.
  EXPECT_EQ(run("check - --case - < " + cert, dir).status, 64);
  fs::remove_all(dir);
}
