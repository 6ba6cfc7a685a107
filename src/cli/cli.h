// Command-line plumbing shared by the subcommands (src/cli/cmd_*.cpp).  Each
// subcommand file registers itself with WRENCHCERT_COMMAND; main() parses and
// dispatches.  This is CLI glue only: the library has no global state.
//
// Every command reads its inputs and writes its outputs through the I/O
// layer (src/core/io.h): inputs read once, bounded, "-" for standard input;
// every output path registered in an OutputPlan and validated before any
// computing; files written atomically; standard output written checked.
#pragma once

#include "core/io.h"
#include "wrenchcert/case_io.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace wrenchcert::cli {

/// Process exit codes (documented in README.md#exit-codes).
/// Each error kind of wrenchcert/error.h has its code.
enum class ExitCode : int {
  ok = 0,              ///< analysis done (any verdict); check / verification passed
  bad_input = 2,       ///< InputError: a case, certificate, spec or fixture file is invalid or unreadable
  internal_error = 3,  ///< InternalError or any other exception: a bug, please report
  check_failed = 4,    ///< `check`: the certificate does not hold
  mismatch = 5,        ///< `crosscheck` / `verify-fixtures`: some result disagrees
  usage = 64,          ///< UsageError, CLI11 parse errors: bad command line, unusable output path, output = input
  output_error = 74,   ///< OutputError: writing an output failed (the OS's reason on stderr)
};
inline int code(ExitCode c) { return static_cast<int>(c); }

/// Options every subcommand may expose.
struct Common {
  InputLimits limits;
  /// Adds --max-contacts, --max-edges, --max-generators, --max-digits, --max-file-bytes.
  void add_limit_options(CLI::App* sub);
};

/// A subcommand: `setup` adds it to the app and returns the sub-app; `run`
/// executes it after parsing and returns the exit code.  main() maps the
/// exceptions run throws to exit codes (ExitCode) and flushes standard
/// output, checked, after run returns.
struct Command {
  std::string name;
  int order = 100;  ///< position in --help
  std::function<CLI::App*(CLI::App&, Common&)> setup;
  std::function<int()> run;
};

std::vector<Command>& registry();

/// Read a case ("-": standard input) once, with the limits, and register it
/// as an input of `plan`; the Model keeps its text (Model::source_text).
Model read_case(const std::string& path, const InputLimits& limits, internal::OutputPlan& plan);

/// Validators for option values (a bad value is exit 64, before any work).
/// A non-negative decimal integer that fits `long long` and is at most `max`.
CLI::Validator non_negative_integer(unsigned long long max);
/// A finite number >= 0.
CLI::Validator finite_non_negative();
/// A decimal integer in [min, max] (CLI::Range would call "abc" out of range).
CLI::Validator integer_in(long long min, long long max);
/// One of `words`, ignoring case; the value is lowered to the listed word.
CLI::Validator one_of(std::vector<std::string> words);
/// A shard "K/N", 0 <= K < N (parse_shard, docs/scale-out.md#sharding).
CLI::Validator shard_validator();

struct Registrar {
  explicit Registrar(Command c) { registry().push_back(std::move(c)); }
};

}  // namespace wrenchcert::cli

#define WRENCHCERT_CLI_CONCAT2(a, b) a##b
#define WRENCHCERT_CLI_CONCAT(a, b) WRENCHCERT_CLI_CONCAT2(a, b)
/// Register a subcommand from its own translation unit.
#define WRENCHCERT_COMMAND(...) \
  static ::wrenchcert::cli::Registrar WRENCHCERT_CLI_CONCAT(wrenchcert_cli_registrar_, __LINE__){__VA_ARGS__}
