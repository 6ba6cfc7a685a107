// `wrenchcert analyze CASE [--json] [--certificate FILE] [--quality]`
#include "cli/cli.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/report.h"

#include <unistd.h>

#include <iostream>

namespace wrenchcert::cli {
namespace {

struct AnalyzeArgs {
  std::string case_path, certificate, measures = "all";
  bool json = false;
  bool quality = false;
  int digits = 17;
  Common* common = nullptr;
} args;

int run_analyze() {
  internal::OutputPlan plan;
  AnalyzeOptions options = analyze_options(args.common->limits);
  options.measures = parse_measures(args.measures);
  if (!args.certificate.empty() && !options.measures.is_all())
    throw UsageError("--certificate", "a certificate proves every measure; it cannot be combined with --measures " +
                                          to_string(options.measures));
  Model model = read_case(args.case_path, args.common->limits, plan);
  if (!args.certificate.empty()) plan.add_output("--certificate", args.certificate);
  plan.validate();
  if (isatty(STDERR_FILENO)) {
    // Stage lines on a terminal only, overwritten in place; stdout stays clean.
    options.progress = [](const std::string& s) {
      std::cerr << "\r\033[K[wrenchcert] " << (s == "done" ? std::string() : s) << (s == "done" ? "\r\033[K" : "") << std::flush;
    };
  }
  options.quality = args.quality;
  Analysis a = analyze(model, options);
  ReportOptions ro;
  ro.digits = args.digits;
  // Build all output first: on any error nothing partial is printed.
  std::string out = args.json ? to_json(model, a, ro).dump(2) + "\n" : to_text(model, a, ro);
  if (!args.certificate.empty())
    internal::write_file_atomic(args.certificate, make_certificate(model, a).dump(2) + "\n");
  internal::write_stdout(out);
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "analyze", 10,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("analyze", "analyse a case: polyhedron, stability measure, internal force");
      sub->add_option("CASE", args.case_path, "case file (JSON, docs/case-format.md; - for standard input)")->required();
      sub->add_flag("--json", args.json, "print JSON instead of the readable report");
      sub->add_option("--certificate", args.certificate, "also write a checkable certificate (docs/certificates.md)");
      sub->add_flag("--quality", args.quality,
                    "also compute the grasp and balance measures: force closure, epsilon of GWS_L1 and GWS_Linf, "
                    "volume of GWS_L1, generator margin, support region (docs/theory.md)");
      sub->add_option("--measures", args.measures,
                      "what to compute, a comma-separated list of polyhedron, verdict, z, z1, internal_force (default all); "
                      "without polyhedron and z the verdict-first route runs: exact LPs, no hull (docs/case-format.md)");
      sub->add_option("--digits", args.digits, "significant digits of decimals")->check(integer_in(15, 1000))->capture_default_str();
      common.add_limit_options(sub);
      return sub;
    },
    run_analyze});

}  // namespace
}  // namespace wrenchcert::cli
