// wrenchcert command line: parse, dispatch to the registered subcommand,
// turn exceptions into documented exit codes (README.md#exit-codes).  No
// analysis logic here.
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/analyze.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <new>

namespace wrenchcert::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

Model read_case(const std::string& path, const InputLimits& limits, internal::OutputPlan& plan) {
  internal::InputBytes in = internal::read_input(path, limits.max_file_bytes);
  plan.add_input(in);
  return parse_case(in.bytes, in.name, limits);
}

CLI::Validator non_negative_integer(unsigned long long max) {
  return CLI::Validator(
      [max](std::string& s) -> std::string {
        const std::string expected = "expected an integer in [0, " + std::to_string(max) + "], got \"" + s + "\"";
        if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return expected;
        unsigned long long v = 0;
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || end != s.data() + s.size() || v > max) return expected;
        return {};
      },
      "INT in [0, " + std::to_string(max) + "]");
}

CLI::Validator finite_non_negative() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        char* end = nullptr;
        errno = 0;
        double v = std::strtod(s.c_str(), &end);
        if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v) || v < 0)
          return "expected a finite number >= 0, got \"" + s + "\"";
        return {};
      },
      "NUMBER >= 0");
}

void Common::add_limit_options(CLI::App* sub) {
  // Plain integers only: CLI11 alone would wrap "-5" into a huge size_t.
  const auto big = static_cast<unsigned long long>(std::numeric_limits<long long>::max());
  const auto edges = static_cast<unsigned long long>(std::numeric_limits<int>::max());
  sub->add_option("--max-contacts", limits.max_contacts, "refuse cases with more contacts")->check(non_negative_integer(big))->capture_default_str();
  sub->add_option("--max-edges", limits.max_edges, "refuse pyramids with more edges")->check(non_negative_integer(edges))->capture_default_str();
  sub->add_option("--max-generators", limits.max_generators, "refuse more W columns in total")->check(non_negative_integer(big))->capture_default_str();
  sub->add_option("--max-digits", limits.max_number_digits, "refuse numbers with more digits")->check(non_negative_integer(big))->capture_default_str();
  sub->add_option("--max-file-bytes", limits.max_file_bytes, "refuse larger files")->check(non_negative_integer(big))->capture_default_str();
  sub->add_option("--max-joints", limits.max_joints, "refuse Jacobians with more joints")->check(non_negative_integer(big))->capture_default_str();
}

namespace {

int report(const char* kind, const std::string& what, ExitCode c) {
  // Messages quote paths and names from the input: escaped.
  std::cerr << "wrenchcert: " << kind << ": " << internal::printable(what) << "\n";
  return code(c);
}

// Runs one command; every exception becomes its documented exit code, and
// nothing reaches std::terminate.
int run_command(const Command& command) {
  try {
    int rc = command.run();
    internal::flush_stdout();
    return rc;
  } catch (const InputError& e) {
    return report("error", e.what(), ExitCode::bad_input);
  } catch (const UsageError& e) {
    return report("error", e.what(), ExitCode::usage);
  } catch (const OutputError& e) {
    return report("error", e.what(), ExitCode::output_error);
  } catch (const std::bad_alloc&) {
    return report("error", "out of memory (the input limits, docs/robustness.md#input-limits, bound the work)",
                  ExitCode::internal_error);
  } catch (const std::exception& e) {
    // InternalError and anything unexpected: wrenchcert's fault, not the user's.
    return report("internal error (a bug in wrenchcert; please report it with the command and its input)", e.what(),
                  ExitCode::internal_error);
  }
}

}  // namespace

}  // namespace wrenchcert::cli

int main(int argc, char** argv) {
  using namespace wrenchcert::cli;
  wrenchcert::internal::ignore_sigxfsz();
  CLI::App app{"wrenchcert: exact stability and internal-force verifier for robotic contact tasks"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("wrenchcert ") + wrenchcert::version());
  Common common;
  auto commands = registry();
  std::stable_sort(commands.begin(), commands.end(), [](const Command& a, const Command& b) { return a.order < b.order; });
  std::vector<CLI::App*> subs;
  for (auto& c : commands) subs.push_back(c.setup(app, common));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print on stdout and exit 0; anything else is a
    // usage error, its message on stderr.
    int rc = app.exit(e);
    if (rc != 0) return code(ExitCode::usage);
    try {
      wrenchcert::internal::flush_stdout();
    } catch (const wrenchcert::OutputError& oe) {
      std::cerr << "wrenchcert: error: " << oe.what() << "\n";
      return code(ExitCode::output_error);
    }
    return code(ExitCode::ok);
  }
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (*subs[i]) return run_command(commands[i]);
  return code(ExitCode::usage);
}
