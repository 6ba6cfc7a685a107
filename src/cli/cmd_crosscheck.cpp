// `wrenchcert crosscheck CASE... [--json] [--tolerance T] [--quality [--qhull MODE]]`:
// the exact analysis against the planner's floating-point LPs and, with
// --quality, against the peers' float grasp and balance measures
// (docs/crosscheck.md).
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/crosscheck.h"

#include <iostream>
#include <sstream>

namespace wrenchcert::cli {
namespace {

struct CrosscheckArgs {
  std::vector<std::string> cases;
  bool json = false;
  bool quality = false;
  std::string qhull = "graspit";
  CLI::Option* qhull_option = nullptr;
  double tolerance = 1e-9;
  Common* common = nullptr;
} args;

int run_crosscheck() {
  CrosscheckOptions opt;
  opt.tolerance = args.tolerance;
  opt.quality = args.quality;
  opt.qhull = args.qhull == "graspit" ? GwsQhull::graspit : GwsQhull::triangulated;
  if (args.qhull_option->count() > 0 && !args.quality)
    throw UsageError("--qhull", "applies to the grasp measures' hull: give --quality too");
  AnalyzeOptions analysis = analyze_options(args.common->limits);
  analysis.quality = args.quality;
  internal::refuse_stdin_twice(args.cases);
  internal::OutputPlan plan;  // no output files: standard output only
  // A bad case is reported (stderr, and in the report) and the others are
  // still checked; the summary counts it and the exit code says so.
  std::vector<CrosscheckResult> results;
  std::vector<std::pair<std::string, std::string>> bad;  // path, InputError message
  std::string out;
  nlohmann::json list = nlohmann::json::array();
  for (const auto& p : args.cases) {
    try {
      Model m = read_case(p, args.common->limits, plan);
      results.push_back(crosscheck(m, analyze(m, analysis), opt));
    } catch (const InputError& e) {
      std::cerr << "wrenchcert: error: " << internal::printable(e.what()) << "\n";
      const std::string name = p == "-" ? std::string(internal::kStdinName) : p;
      bad.emplace_back(name, e.what());
      if (args.json) list.push_back({{"case", name}, {"bad_input", e.what()}, {"agree", false}, {"borderline", false}});
      else out += internal::printable(name) + "  [BAD INPUT]\n  - " + internal::printable(e.what()) + "\n";
      continue;
    }
    if (args.json) list.push_back(to_json(results.back()));
    else out += to_text(results.back());
  }
  bool all = true;
  for (const auto& r : results) all = all && r.agree();
  if (args.json) out = list.dump(2) + "\n";
  else {
    std::ostringstream t;
    t << args.tolerance;
    const std::string tol_text = t.str();
    // What users care about, counted separately: a wrong sign or verdict
    // (even within tolerance), a value outside tolerance, and the flags.
    // "mismatch(es)" (not agree: the exit code 5) stays for scripts.
    std::size_t borderline = 0, mismatched = 0, wrong = 0, outside = 0, quality_outside = 0;
    for (const auto& r : results) {
      borderline += r.borderline();
      mismatched += !r.agree();
      wrong += r.wrong_sign_or_verdict();
      outside += r.z1_outside_tolerance();
      quality_outside += r.quality && r.quality->outside_tolerance();
    }
    out += std::to_string(results.size() + bad.size()) + " case(s), " + std::to_string(mismatched) + " mismatch(es), " +
           std::to_string(borderline) + " borderline, " + std::to_string(wrong) + " wrong float sign or verdict, " +
           std::to_string(outside) + " z1 outside tolerance";
    if (args.quality) out += ", " + std::to_string(quality_outside) + " with a grasp measure outside tolerance";
    if (!bad.empty()) out += ", " + std::to_string(bad.size()) + " bad input";
    out += " (tolerance " + tol_text + ")\n";
  }
  internal::write_stdout(out);
  // A mismatch outranks bad inputs; bad inputs alone are exit 2.
  return code(!all ? ExitCode::mismatch : !bad.empty() ? ExitCode::bad_input : ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "crosscheck", 40,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("crosscheck", "compare the exact analysis with the floating-point (GLPK) LPs");
      sub->add_option("CASE", args.cases, "case files (JSON, docs/case-format.md; - for standard input)")->required();
      sub->add_flag("--json", args.json, "print a JSON list instead of text");
      sub->add_flag("--quality", args.quality,
                    "also judge the peers' float grasp and balance measures (GraspIt!'s qhull epsilon_L1, force closure "
                    "and volume, hpp's generator margin with GLPK) against the exact ones");
      args.qhull_option = sub->add_option("--qhull", args.qhull,
                                          "qhull options of the float GWS_L1: graspit (GraspIt!'s \"Pp n Qx QJ C-0.0001\", "
                                          "joggled) or triangulated (\"Qt\", not joggled)")
                              ->check(CLI::IsMember({"graspit", "triangulated"}))
                              ->capture_default_str();
      sub->add_option("--tolerance", args.tolerance, "agreement / borderline tolerance")
          ->check(finite_non_negative())->capture_default_str();
      common.add_limit_options(sub);
      return sub;
    },
    run_crosscheck});

}  // namespace
}  // namespace wrenchcert::cli
