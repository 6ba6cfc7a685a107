// `wrenchcert analyze CASE [--json] [--certificate FILE] [--quality] [--bracket [--bracket-edges N]]`
#include "cli/cli.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/bracket.h"
#include "wrenchcert/certificate.h"
#include "wrenchcert/report.h"

#include <unistd.h>

#include <iostream>
#include <limits>
#include <optional>

namespace wrenchcert::cli {
namespace {

struct AnalyzeArgs {
  std::string case_path, certificate, measures = "all";
  bool json = false;
  bool quality = false;
  bool bracket = false;
  int bracket_edges = 0;  ///< 0: each contact's own edge count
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
  if (args.bracket && !options.measures.is_all())
    throw UsageError("--bracket", "the bracket compares complete analyses; it cannot be combined with --measures " +
                                      to_string(options.measures));
  if (args.bracket_edges > args.common->limits.max_edges)
    throw UsageError("--bracket-edges", std::to_string(args.bracket_edges) + " edges exceed the limit of " +
                                            std::to_string(args.common->limits.max_edges) + " edges per pyramid (--max-edges)");
  Model model = read_case(args.case_path, args.common->limits, plan);
  if (args.bracket && bracket_edge_total(model, args.bracket_edges) > args.common->limits.max_generators)
    throw UsageError("--bracket-edges", "with " + std::to_string(args.bracket_edges) + " edges per bracketed pyramid the case has " +
                                            std::to_string(bracket_edge_total(model, args.bracket_edges)) +
                                            " pyramid edges in total, more than the limit of " +
                                            std::to_string(args.common->limits.max_generators) + " (--max-generators)");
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
  // The bracket reuses this analysis for a side whose pyramids are the case's own.
  std::optional<BracketResult> bracketed;
  if (args.bracket) {
    BracketOptions bo;
    bo.edges = args.bracket_edges;
    bo.analyze = options;
    bracketed = bracket(model, bo, &a);
  }
  ReportOptions ro;
  ro.digits = args.digits;
  // Build all output first: on any error nothing partial is printed.
  std::string out;
  if (args.json) {
    nlohmann::json j = to_json(model, a, ro);
    if (bracketed) j["bracket"] = bracket_json(model, *bracketed, ro.digits);
    out = j.dump(2) + "\n";
  } else {
    out = to_text(model, a, ro);
    if (bracketed) out += "\n" + bracket_text(model, *bracketed, ro.digits);
  }
  // --certificate certifies the case as given (its own pyramids), with or
  // without --bracket: the bracket is not part of the certificate.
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
      CLI::Option* bracket =
          sub->add_flag("--bracket", args.bracket,
                        "also analyse the inscribed and the circumscribed pyramid of every spatial friction cone and "
                        "report each measure of the true Coulomb cone as an exact interval (docs/theory.md)");
      sub->add_option("--bracket-edges", args.bracket_edges,
                      "edges of both bracketing pyramids (default: each contact's own); at least 3, at most --max-edges")
          ->check(integer_in(3, std::numeric_limits<int>::max()))
          ->needs(bracket);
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
