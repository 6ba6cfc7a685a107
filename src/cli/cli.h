// Command-line plumbing shared by the subcommands (src/cli_*.cpp).  Each
// subcommand file registers itself with WRENCHCERT_COMMAND; main() parses and
// dispatches.  This is CLI glue only: the library has no global state.
#pragma once

#include "wrenchcert/case_io.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace wrenchcert::cli {

/// Process exit codes (documented in README.md#exit-codes).
enum class ExitCode : int {
  ok = 0,              ///< analysis done (any verdict); check / verification passed
  bad_input = 2,       ///< the case, certificate or fixture file is invalid (message on stderr)
  internal_error = 3,  ///< an internal invariant failed: a bug, please report
  check_failed = 4,    ///< `check`: the certificate does not hold
  mismatch = 5,        ///< `crosscheck` / `verify-fixtures`: some result disagrees
  usage = 64,          ///< bad command line
};
inline int code(ExitCode c) { return static_cast<int>(c); }

/// Options every subcommand may expose.
struct Common {
  InputLimits limits;
  /// Adds --max-contacts, --max-edges, --max-generators, --max-digits, --max-file-bytes.
  void add_limit_options(CLI::App* sub);
};

/// A subcommand: `setup` adds it to the app and returns the sub-app; `run`
/// executes it after parsing and returns the exit code.  InputError thrown
/// by run becomes ExitCode::bad_input; any other exception internal_error.
struct Command {
  std::string name;
  int order = 100;  ///< position in --help
  std::function<CLI::App*(CLI::App&, Common&)> setup;
  std::function<int()> run;
};

std::vector<Command>& registry();

struct Registrar {
  explicit Registrar(Command c) { registry().push_back(std::move(c)); }
};

}  // namespace wrenchcert::cli

#define WRENCHCERT_CLI_CONCAT2(a, b) a##b
#define WRENCHCERT_CLI_CONCAT(a, b) WRENCHCERT_CLI_CONCAT2(a, b)
/// Register a subcommand from its own translation unit.
#define WRENCHCERT_COMMAND(...) \
  static ::wrenchcert::cli::Registrar WRENCHCERT_CLI_CONCAT(wrenchcert_cli_registrar_, __LINE__){__VA_ARGS__}
