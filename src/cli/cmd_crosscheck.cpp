// `wrenchcert crosscheck CASE... [--json] [--tolerance T]`: the exact analysis
// against the planner's floating-point LPs (docs/crosscheck.md).
#include "cli/cli.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/crosscheck.h"

#include <iostream>
#include <sstream>

namespace wrenchcert::cli {
namespace {

struct CrosscheckArgs {
  std::vector<std::string> cases;
  bool json = false;
  double tolerance = 1e-9;
  Common* common = nullptr;
} args;

int run_crosscheck() {
  CrosscheckOptions opt;
  opt.tolerance = args.tolerance;
  // Load every case first: bad input anywhere means exit 2 and no output.
  internal::refuse_stdin_twice(args.cases);
  internal::OutputPlan plan;  // no output files: standard output only
  std::vector<Model> models;
  for (const auto& p : args.cases) models.push_back(read_case(p, args.common->limits, plan));
  std::vector<CrosscheckResult> results;
  for (const auto& m : models) results.push_back(crosscheck(m, analyze(m), opt));
  bool all = true;
  std::string out;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : results) {
    all = all && r.agree();
    if (args.json) list.push_back(to_json(r));
    else out += to_text(r);
  }
  if (args.json) out = list.dump(2) + "\n";
  else {
    std::ostringstream t;
    t << args.tolerance;
    const std::string tol_text = t.str();
    std::size_t borderline = 0, mismatched = 0;
    for (const auto& r : results) {
      borderline += r.borderline();
      mismatched += !r.agree();
    }
    out += std::to_string(results.size()) + " case(s), " + std::to_string(mismatched) + " mismatch(es), " +
           std::to_string(borderline) + " borderline (tolerance " + tol_text + ")\n";
  }
  internal::write_stdout(out);
  return code(all ? ExitCode::ok : ExitCode::mismatch);
}

WRENCHCERT_COMMAND(Command{
    "crosscheck", 40,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("crosscheck", "compare the exact analysis with the floating-point (GLPK) LPs");
      sub->add_option("CASE", args.cases, "case files (JSON, docs/case-format.md; - for standard input)")->required();
      sub->add_flag("--json", args.json, "print a JSON list instead of text");
      sub->add_option("--tolerance", args.tolerance, "agreement / borderline tolerance")
          ->check(finite_non_negative())->capture_default_str();
      common.add_limit_options(sub);
      return sub;
    },
    run_crosscheck});

}  // namespace
}  // namespace wrenchcert::cli
