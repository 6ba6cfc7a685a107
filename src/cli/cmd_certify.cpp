// `wrenchcert certify CASE... --out DIR` and `wrenchcert verify-fixtures FILE`
// (docs/crosscheck.md): exact reference answers for other projects' fixtures.
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/fixtures.h"

#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

namespace wrenchcert::cli {
namespace {

struct CertifyArgs {
  std::vector<std::string> cases;
  std::string out;
  Common* common = nullptr;
} certify_args;

struct VerifyArgs {
  std::string fixtures;
  bool json = false;
  Common* common = nullptr;
} verify_args;

int run_certify() {
  // Every case is read once and every output path validated (the directory
  // created if missing) before anything is computed; everything is computed
  // before the first file is written.
  internal::refuse_stdin_twice(certify_args.cases);
  internal::OutputPlan plan;
  plan.add_output_directory("--out", certify_args.out);
  std::vector<std::pair<std::string, Model>> todo;  // output path, model
  std::set<std::string> stems;
  // A bad case is reported and skipped; the others are still certified.
  std::size_t bad = 0;
  auto bad_input = [&](const InputError& e) {
    std::cerr << "wrenchcert: error: " << internal::printable(e.what()) << "\n";
    ++bad;
  };
  for (const auto& p : certify_args.cases) {
    Model m;
    try {
      m = read_case(p, certify_args.common->limits, plan);
    } catch (const InputError& e) {
      bad_input(e);
      continue;
    }
    std::string stem = p == "-" ? std::string("stdin") : fs::path(p).stem().string();
    if (!stems.insert(stem).second)
      throw UsageError(p, "case files need distinct names (two cases would write " + stem + ".reference.json)");
    std::string path = (fs::path(certify_args.out) / (stem + ".reference.json")).string();
    plan.add_output("--out", path);
    todo.emplace_back(std::move(path), std::move(m));
  }
  plan.validate();
  std::vector<std::pair<std::string, std::string>> files;  // path, content
  for (const auto& [path, m] : todo) {
    try {
      AnalyzeOptions options;
      options.quality = true;  // a reference file carries the grasp and balance measures too
      files.emplace_back(path, reference_json(m, analyze(m, options), m.source_text).dump(2) + "\n");
    } catch (const InputError& e) {  // validate(Model) inside analyze
      bad_input(e);
    }
  }
  std::string report;
  for (const auto& [path, text] : files) {
    internal::write_file_atomic(path, text);
    report += "wrote " + internal::printable(path) + "\n";
  }
  if (bad) report += std::to_string(files.size()) + " reference file(s) written, " + std::to_string(bad) + " bad input\n";
  internal::write_stdout(report);
  return code(bad ? ExitCode::bad_input : ExitCode::ok);
}

int run_verify() {
  std::vector<Fixture> fixtures = load_fixtures(verify_args.fixtures);
  std::vector<FixtureOutcome> outcomes = verify_fixtures(fixtures, verify_args.common->limits);
  std::size_t failed = 0, bad = 0;
  std::ostringstream o;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : outcomes) {
    failed += !r.pass && !r.bad_input;
    bad += r.bad_input;
    if (verify_args.json) {
      list.push_back(to_json(r));
      continue;
    }
    // Cells of the fixtures file and names from the case: escaped.
    using internal::printable;
    o << (r.bad_input ? "BAD  " : r.pass ? "PASS " : "FAIL ") << printable(r.fixture.where) << "  " << printable(r.fixture.case_text) << "  "
      << to_string(r.fixture.quantity) << ": expected " << printable(r.fixture.value_text);
    if (r.bad_input) {
      o << "  -- bad input: " << printable(r.reason) << "\n";
      continue;
    }
    if (r.fixture.tolerance) o << " +- " << to_string(*r.fixture.tolerance);
    o << ", reference " << printable(r.reference);
    if (!r.reference_decimal.empty() && r.reference_decimal != r.reference) o << " (" << printable(r.reference_decimal) << ")";
    o << "  -- " << printable(r.reason) << "\n";
  }
  if (verify_args.json) {
    nlohmann::json j;
    j["fixtures"] = list;
    j["passed"] = outcomes.size() - failed - bad;
    j["failed"] = failed;
    j["bad_input"] = bad;
    internal::write_stdout(j.dump(2) + "\n");
  } else {
    o << outcomes.size() << " fixture(s): " << outcomes.size() - failed - bad << " passed, " << failed << " failed";
    if (bad) o << ", " << bad << " bad input";
    o << "\n";
    internal::write_stdout(o.str());
  }
  // A mismatch outranks bad inputs; bad inputs alone are exit 2.
  return code(failed ? ExitCode::mismatch : bad ? ExitCode::bad_input : ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "certify", 50,
    [](CLI::App& app, Common& common) {
      certify_args.common = &common;
      CLI::App* sub = app.add_subcommand("certify", "write exact reference answers (DIR/<case>.reference.json)");
      sub->add_option("CASE", certify_args.cases, "case files (JSON, docs/case-format.md; - for standard input)")->required();
      sub->add_option("--out", certify_args.out, "output directory (created if missing)")->required();
      common.add_limit_options(sub);
      return sub;
    },
    run_certify});

WRENCHCERT_COMMAND(Command{
    "verify-fixtures", 51,
    [](CLI::App& app, Common& common) {
      verify_args.common = &common;
      CLI::App* sub = app.add_subcommand("verify-fixtures", "check a test suite's expected answers against the exact analysis");
      sub->add_option("FIXTURES", verify_args.fixtures, "fixtures file (JSON, or CSV case,quantity,value,tolerance; - for JSON on standard input)")->required();
      sub->add_flag("--json", verify_args.json, "print JSON instead of text");
      common.add_limit_options(sub);
      return sub;
    },
    run_verify});

}  // namespace
}  // namespace wrenchcert::cli
