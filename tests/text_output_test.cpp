// The text outputs through the built binary: user strings cannot fake or
// hide lines (docs/robustness.md#printable-text), unknown subcommands are
// named (README.md#commands), batch commands go on after a bad case, the
// crosscheck summary's counts, and the report's wording on small cases
// written here (docs/case-format.md#output).
#include "test_support.h"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using wrenchcert::testing_support::CliRun;

namespace {

std::string slurp(const fs::path& p) { return wrenchcert::testing_support::read_file(p.string()); }

bool has_line(const std::string& text, const std::string& prefix) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(prefix, 0) == 0) return true;
  return false;
}

class TextOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wrenchcert_text_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "work");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path work(const std::string& name) const { return dir_ / "work" / name; }
  void write(const std::string& name, const std::string& text) const { std::ofstream(work(name), std::ios::binary) << text; }

  // `shell` runs in work/ under sh; "$W" is the binary.
  CliRun sh(const std::string& shell) const { return wrenchcert::testing_support::run_shell(dir_ / "work", dir_, shell); }
  CliRun cli(const std::string& args) const { return sh("exec \"$W\" " + args); }

  fs::path dir_;
};

// A box on a floor with friction, under gravity: stable.  Names are JSON text.
std::string floor_case(const std::string& name, const std::string& left, const std::string& right) {
  return R"({"name": ")" + name + R"(", "dimension": 2,
    "object": {"center_of_mass": [0, 0], "weight": 1, "gravity_direction": [0, -1]},
    "friction": {"mu": "1/2"},
    "contacts": [{"name": ")" + left + R"(", "kind": "environment", "position": [-1, -1], "normal": [0, 1]},
                 {"name": ")" + right + R"(", "kind": "environment", "position": [1, -1], "normal": [0, 1]}]})";
}

const char* kHostileName = R"(x\n  ok  stable ...\u001b[8m)";

void expect_no_controls(const std::string& text) {
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    EXPECT_FALSE((u < 0x20 && u != '\n') || u == 0x7f) << "control byte " << int(u) << " in:\n" << text;
  }
  EXPECT_EQ(text.find("\xC2\x9B"), std::string::npos);
}

// ---- 1. output that cannot be faked ------------------------------------

TEST_F(TextOutput, AnalyzeEscapesCaseAndContactNames) {
  write("c.json", floor_case(kHostileName, R"(left\u001b[2K)", R"(right\r\u009b)"));
  CliRun r = cli("analyze c.json");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_no_controls(r.out);
  EXPECT_NE(r.out.find(R"(x\n  ok  stable ...\u001b[8m)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"(left\u001b[2K)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(R"(right\r\u009b)"), std::string::npos) << r.out;
  EXPECT_FALSE(has_line(r.out, "  ok  stable ...")) << r.out;
}

TEST_F(TextOutput, CheckEscapesTheCaseNameFromTheCertificate) {
  write("c.json", floor_case(kHostileName, "left", "right"));
  ASSERT_EQ(cli("analyze c.json --certificate cert.json").status, 0);
  CliRun r = cli("check cert.json");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_no_controls(r.out);
  EXPECT_FALSE(has_line(r.out, "  ok  stable ...")) << r.out;
  EXPECT_NE(r.out.find(R"(x\n  ok  stable ...\u001b[8m)"), std::string::npos) << r.out;
}

TEST_F(TextOutput, CrosscheckAndVerifyFixturesEscapePathsAndCells) {
  write("c.json", floor_case("plain", "left", "right"));
  // A file name with a newline and an escape sequence in it.
  ASSERT_EQ(sh("cp c.json \"$(printf 'a\\n  ok  fake\\033[8m.json')\"").status, 0);
  CliRun r = sh("exec \"$W\" crosscheck \"$(printf 'a\\n  ok  fake\\033[8m.json')\"");
  ASSERT_EQ(r.status, 0) << r.err;
  expect_no_controls(r.out);
  EXPECT_NE(r.out.find(R"(a\n  ok  fake\u001b[8m.json)"), std::string::npos) << r.out;
  EXPECT_FALSE(has_line(r.out, "  ok  fake")) << r.out;

  write("f.json", R"({"fixtures": [{"case": "a\n  ok  fake\u001b[8m.json", "quantity": "stability.verdict", "value": "stable"}]})");
  r = cli("verify-fixtures f.json");
  EXPECT_EQ(r.status, 0) << r.err;
  expect_no_controls(r.out);
  EXPECT_NE(r.out.find(R"(PASS /fixtures/0  a\n  ok  fake\u001b[8m.json  stability.verdict)"), std::string::npos) << r.out;
  EXPECT_FALSE(has_line(r.out, "  ok  fake")) << r.out;
}

TEST_F(TextOutput, ErrorMessagesEscapePaths) {
  CliRun r = sh("exec \"$W\" analyze \"$(printf 'missing\\033[8m.json')\"");
  EXPECT_EQ(r.status, 2);
  expect_no_controls(r.err);
  EXPECT_NE(r.err.find(R"(missing\u001b[8m.json)"), std::string::npos) << r.err;
}

// ---- 2. unknown commands are named; option errors in our own words -----

TEST_F(TextOutput, MisspelledCommandGetsASuggestion) {
  CliRun r = cli("analyz x.json");
  EXPECT_EQ(r.status, 64);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("unknown command 'analyz'; did you mean 'analyze'?"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("subcommand"), std::string::npos) << r.err;
  r = cli("chek x.json");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("did you mean 'check'?"), std::string::npos) << r.err;
  r = cli("cert x.json");  // a prefix
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("unknown command 'cert'; did you mean 'certify'?"), std::string::npos) << r.err;
}

TEST_F(TextOutput, UnknownWordListsTheCommands) {
  CliRun r = cli("frobnicate x.json");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  for (const char* c : {"analyze", "check", "crosscheck", "sweep", "certify", "draw", "verify-fixtures", "export"})
    EXPECT_NE(r.err.find(c), std::string::npos) << c << " missing in " << r.err;
  EXPECT_EQ(r.err.find("did you mean"), std::string::npos) << r.err;
  r = cli("");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("no command given"), std::string::npos) << r.err;
}

TEST_F(TextOutput, OptionValueErrorsNameTheRange) {
  write("c.json", floor_case("plain", "left", "right"));
  CliRun r = cli("analyze c.json --digits abc");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find(R"(--digits: expected an integer in [15, 1000], got "abc")"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("not in range"), std::string::npos) << r.err;
  r = cli("export c.json --format xyz");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find(R"(--format: expected ext, ine or off, got "xyz")"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("->"), std::string::npos) << r.err;  // no parser internals
  r = cli("export c.json --format INE");
  EXPECT_EQ(r.status, 0) << r.err;
  r = cli("draw c.json --out p.svg --width 0");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find(R"(--width: expected an integer in [400, 8000], got "0")"), std::string::npos) << r.err;
  write("s.json", "{}");
  r = cli("sweep s.json -j");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("--jobs: a value is missing after it"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("INT:INT"), std::string::npos) << r.err;
  r = cli("crosscheck c.json --tolerance 1e999");
  EXPECT_EQ(r.status, 64);
  EXPECT_EQ(r.err.find("1.79769"), std::string::npos) << r.err;
}

// ---- 3. one option name, one meaning ------------------------------------

// A 5 x 4 sweep (as in tests/cli_io_test.cpp): quick.
const char* kSmallSpec = R"J({"template": {"dimension": 2, "object": {"weight": 1},
  "contacts": [{"kind": "environment", "position": [-1, -1], "normal": [0, 1], "mu": "mu"},
               {"kind": "environment", "position": [1, -1], "normal": [0, 1], "mu": "mu"},
               {"kind": "environment", "position": ["x", 1], "normal": [0, -1], "mu": "mu"}]},
  "parameters": [{"name": "x", "from": -2, "to": 2, "steps": 5}, {"name": "mu", "from": 0, "to": 1, "steps": 4}],
  "refine_width": "1/64"})J";

TEST_F(TextOutput, SweepRefusesWidthAndNamesRefineWidth) {
  write("s.json", kSmallSpec);
  CliRun r = cli("sweep s.json -q --width 1e-3");
  EXPECT_EQ(r.status, 64);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("--refine-width"), std::string::npos) << r.err;
  r = cli("sweep s.json -q --refine-width 1/16");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"refine_width\": \"1/16\""), std::string::npos) << r.out.substr(0, 400);
  r = cli("sweep s.json -q --refine-width 2");
  EXPECT_EQ(r.status, 64);
  EXPECT_NE(r.err.find("--refine-width"), std::string::npos) << r.err;
  r = cli("sweep --help");
  EXPECT_NE(r.out.find("--refine-width"), std::string::npos);
  EXPECT_EQ(r.out.find("--width"), std::string::npos) << r.out;
}

// ---- 4. batch commands report a bad case and go on -----------------------

TEST_F(TextOutput, CrosscheckReportsABadCaseAndGoesOn) {
  write("a.json", floor_case("a", "left", "right"));
  write("bad.json", "{\"name\": ");
  write("c.json", floor_case("c", "left", "right"));
  CliRun r = cli("crosscheck a.json bad.json c.json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has_line(r.out, "a.json")) << r.out;
  EXPECT_TRUE(has_line(r.out, "bad.json  [BAD INPUT]")) << r.out;
  EXPECT_TRUE(has_line(r.out, "c.json")) << r.out;
  EXPECT_NE(r.out.find("3 case(s)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("1 bad input"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("malformed JSON near byte"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;  // no parser internals
  r = cli("crosscheck a.json bad.json --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("\"bad_input\": \"bad.json"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"case\": \"a.json\""), std::string::npos) << r.out;
}

TEST_F(TextOutput, CertifyWritesTheGoodCasesAndCountsTheBad) {
  write("a.json", floor_case("a", "left", "right"));
  write("bad.json", "[]");
  write("c.json", floor_case("c", "left", "right"));
  CliRun r = cli("certify a.json bad.json c.json --out refs");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(fs::exists(work("refs/a.reference.json")));
  EXPECT_TRUE(fs::exists(work("refs/c.reference.json")));
  EXPECT_FALSE(fs::exists(work("refs/bad.reference.json")));
  EXPECT_NE(r.out.find("1 bad input"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("bad.json"), std::string::npos) << r.err;
}

TEST_F(TextOutput, VerifyFixturesCountsBadCasesAndMismatchOutranksThem) {
  write("c.json", floor_case("c", "left", "right"));
  write("f.json", R"({"fixtures": [
    {"case": "missing.json", "quantity": "stability.verdict", "value": "stable"},
    {"case": "c.json", "quantity": "stability.verdict", "value": "stable"}]})");
  CliRun r = cli("verify-fixtures f.json");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_TRUE(has_line(r.out, "BAD  /fixtures/0  missing.json")) << r.out;
  EXPECT_TRUE(has_line(r.out, "PASS /fixtures/1  c.json")) << r.out;
  EXPECT_NE(r.out.find("2 fixture(s): 1 passed, 0 failed, 1 bad input"), std::string::npos) << r.out;
  r = cli("verify-fixtures f.json --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.out.find("\"bad_input\": 1"), std::string::npos) << r.out;

  write("g.json", R"({"fixtures": [
    {"case": "missing.json", "quantity": "stability.verdict", "value": "stable"},
    {"case": "c.json", "quantity": "stability.verdict", "value": "non_equilibrium"}]})");
  r = cli("verify-fixtures g.json");
  EXPECT_EQ(r.status, 5) << r.out;
  EXPECT_NE(r.out.find("0 passed, 1 failed, 1 bad input"), std::string::npos) << r.out;
}

TEST_F(TextOutput, EmptyFixturesFileIsAnError) {
  write("e.json", R"({"fixtures": []})");
  CliRun r = cli("verify-fixtures e.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("at least one fixture"), std::string::npos) << r.err;
  write("e.csv", "case,quantity,value\n# nothing\n");
  r = cli("verify-fixtures e.csv");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("at least one fixture"), std::string::npos) << r.err;
}

// ---- 5. the crosscheck summary counts what users care about --------------

TEST_F(TextOutput, CrosscheckSummaryCountsWrongSignsSeparately) {
  // docs/crosscheck.md: on the nine shipped borderline cases GLPK has a wrong
  // sign or verdict on five; two of them (internal force) are mismatches.
  CliRun r = sh("exec \"$W\" crosscheck \"" + std::string(WRENCHCERT_SOURCE_DIR) + "\"/cases/borderline/*.json");
  EXPECT_EQ(r.status, 5) << r.err;
  EXPECT_NE(r.out.find("9 case(s), 2 mismatch(es), 9 borderline, 5 wrong float sign or verdict, 0 z1 outside tolerance"),
            std::string::npos)
      << r.out;
  r = sh("exec \"$W\" crosscheck --json \"" + std::string(WRENCHCERT_SOURCE_DIR) + "\"/cases/borderline/*.json");
  std::size_t wrong = 0;
  for (std::size_t at = 0; (at = r.out.find("\"wrong_sign_or_verdict\": true", at)) != std::string::npos; ++at) ++wrong;
  EXPECT_EQ(wrong, 5u);
  EXPECT_EQ(r.out.find("\"outside_tolerance\": true"), std::string::npos);
  // With tolerance 0 the tiny float errors are outside tolerance.
  r = sh("exec \"$W\" crosscheck --tolerance 0 \"" + std::string(WRENCHCERT_SOURCE_DIR) + "\"/cases/borderline/*.json");
  EXPECT_EQ(r.status, 5);
  EXPECT_EQ(r.out.find(" 0 z1 outside tolerance"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" z1 outside tolerance"), std::string::npos) << r.out;
}

// ---- 6. words that say exactly what was proved ----------------------------

// Two opposite fingers with friction, planar: force closure.  `weight` "0"
// makes it weightless.
std::string pinch_case(const std::string& weight) {
  return R"({"name": "pinch", "dimension": 2,
    "object": {"center_of_mass": [0, 0], "weight": )" + weight + R"(, "gravity_direction": [0, -1]},
    "friction": {"mu": 1},
    "contacts": [{"name": "left", "kind": "position_controlled", "position": [-1, 0], "normal": [1, 0]},
                 {"name": "right", "kind": "position_controlled", "position": [1, 0], "normal": [-1, 0]}]})";
}

// A spatial box on a floor (gravity) and a force-controlled press pushing
// sideways harder than mu allows: infeasible.
std::string press_case(int edges, const std::string& fit) {
  return R"({"name": "press", "dimension": 3,
    "object": {"center_of_mass": [0, 0, 0], "weight": 1, "gravity_direction": [0, 0, -1]},
    "friction": {"mu": "1/2", "edges": )" + std::to_string(edges) + R"(, "pyramid": ")" + fit + R"("},
    "contacts": [{"name": "floor", "kind": "environment", "position": [0, 0, -1], "normal": [0, 0, 1]},
                 {"name": "press", "kind": "force_controlled", "position": [0, 0, 1], "normal": [0, 0, -1],
                  "force": [1, 0, -1]}]})";
}

TEST_F(TextOutput, WeightlessGraspIsForceClosureNotGravityClosure) {
  write("w.json", pinch_case("0"));
  CliRun r = cli("analyze w.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: stable"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("force closure"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("gravity closure"), std::string::npos) << r.out;
}

TEST_F(TextOutput, ObjectRestingUnderGravityIsGravityClosure) {
  write("g.json", floor_case("box", "left", "right"));
  CliRun r = cli("analyze g.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: stable (the origin is interior to P: gravity closure)"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("force closure"), std::string::npos) << r.out;
}

TEST_F(TextOutput, InfeasibleSaysForWhichPyramid) {
  write("i.json", press_case(4, "inscribed"));
  CliRun r = cli("analyze i.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("verdict: infeasible"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("inscribed friction pyramid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("infeasible for that pyramid, not necessarily for the larger friction cone"), std::string::npos)
      << r.out;
  write("c.json", press_case(4, "circumscribed"));
  r = cli("analyze c.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("circumscribed friction pyramid"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("and so for the friction cone inside it"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not necessarily"), std::string::npos) << r.out;
}

TEST_F(TextOutput, ApproximateDirectionsOnlyWhereTheyAreApproximate) {
  write("four.json", press_case(4, "inscribed"));
  CliRun r = cli("analyze four.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.find("1e-4"), std::string::npos) << r.out;  // 4 edges: exact at multiples of 90 degrees
  EXPECT_NE(r.out.find("exactly"), std::string::npos) << r.out;
  write("five.json", press_case(5, "inscribed"));
  r = cli("analyze five.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("within about 1e-4 rad"), std::string::npos) << r.out;
}

TEST_F(TextOutput, NoContactExplainsTheInternalForceVerdict) {
  write("z.json", R"({"name": "nothing", "dimension": 2,
    "object": {"center_of_mass": [0, 0], "weight": 0, "gravity_direction": [0, -1]}, "contacts": []})");
  CliRun r = cli("analyze z.json");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("no contact: no internal force can be generated"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("y = [0, 0, 0]"), std::string::npos) << r.out;
}

}  // namespace
