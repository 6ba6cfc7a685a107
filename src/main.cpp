// wrenchcert command line: a thin layer over the library.
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/report.h"

#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>

namespace {

/// Process exit codes (documented in README.md and docs/case-format.md).
enum class ExitCode : int {
  ok = 0,              ///< analysis done (any verdict), check passed
  bad_input = 2,       ///< the case or certificate file is invalid
  internal_error = 3,  ///< an internal invariant failed: a bug, please report
  check_failed = 4,    ///< `check`: the certificate does not hold
  mismatch = 5,        ///< `crosscheck` / `verify-fixtures`: some result disagrees
  usage = 64,          ///< bad command line
};

int code(ExitCode c) { return static_cast<int>(c); }

}  // namespace

int main(int argc, char** argv) {
  using namespace wrenchcert;
  CLI::App app{"wrenchcert: exact stability and internal-force verifier for robotic contact tasks"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("wrenchcert ") + version());

  InputLimits limits;
  auto add_limits = [&](CLI::App* sub) {
    sub->add_option("--max-contacts", limits.max_contacts, "refuse cases with more contacts")->capture_default_str();
    sub->add_option("--max-edges", limits.max_edges, "refuse pyramids with more edges")->capture_default_str();
    sub->add_option("--max-generators", limits.max_generators, "refuse more W columns in total")->capture_default_str();
    sub->add_option("--max-digits", limits.max_number_digits, "refuse numbers with more digits")->capture_default_str();
    sub->add_option("--max-file-bytes", limits.max_file_bytes, "refuse larger files")->capture_default_str();
  };

  std::string case_path, cert_out;
  bool as_json = false;
  int digits = 17;
  CLI::App* analyze_cmd = app.add_subcommand("analyze", "analyse a case: polyhedron, stability measure, internal force");
  analyze_cmd->add_option("CASE", case_path, "case file (JSON, docs/case-format.md)")->required();
  analyze_cmd->add_flag("--json", as_json, "print JSON instead of the readable report");
  analyze_cmd->add_option("--certificate", cert_out, "also write a checkable certificate to this file");
  analyze_cmd->add_option("--digits", digits, "significant digits of decimals")->check(CLI::Range(15, 1000))->capture_default_str();
  add_limits(analyze_cmd);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    int rc = app.exit(e);
    return rc == 0 ? 0 : code(ExitCode::usage);
  }

  try {
    if (*analyze_cmd) {
      Model model = load_case(case_path, limits);
      Analysis a = analyze(model);
      ReportOptions ro;
      ro.digits = digits;
      std::string out = as_json ? to_json(model, a, ro).dump(2) + "\n" : to_text(model, a, ro);
      std::cout << out;
      return code(ExitCode::ok);
    }
  } catch (const InputError& e) {
    std::cerr << "wrenchcert: error: " << e.what() << "\n";
    return code(ExitCode::bad_input);
  } catch (const std::exception& e) {
    std::cerr << "wrenchcert: internal error: " << e.what() << "\n";
    return code(ExitCode::internal_error);
  }
  return code(ExitCode::usage);
}
