// wrenchcert command line: parse, dispatch to the registered subcommand,
// turn exceptions into documented exit codes (README.md#exit-codes).  No
// analysis logic here.
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/shard.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <new>
#include <optional>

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

CLI::Validator integer_in(long long min, long long max) {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  return CLI::Validator(
      [min, max, range](std::string& s) -> std::string {
        long long v = 0;
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (s.empty() || ec != std::errc() || end != s.data() + s.size() || v < min || v > max)
          return "expected an integer in " + range + ", got \"" + s + "\"";
        return {};
      },
      "INT in " + range);
}

CLI::Validator one_of(std::vector<std::string> words) {
  std::string list;
  for (std::size_t i = 0; i < words.size(); ++i) list += (i ? (i + 1 == words.size() ? " or " : ", ") : "") + words[i];
  return CLI::Validator(
      [words, list](std::string& s) -> std::string {
        std::string lower = s;
        for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        for (const auto& w : words)
          if (lower == w) {
            s = w;
            return {};
          }
        return "expected " + list + ", got \"" + s + "\"";
      },
      list);
}

CLI::Validator shard_validator() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        std::string why;
        return parse_shard(s, &why) ? std::string() : why;
      },
      "K/N");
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
  sub->add_option("--max-facets", limits.max_facets, "stop the exact hull past this many facets of P")->check(non_negative_integer(big))->capture_default_str();
  sub->add_option("--max-number-work", limits.max_number_work, "stop reading a case whose long numbers would cost more exact work")->check(non_negative_integer(big))->capture_default_str();
  sub->add_option("--max-joints", limits.max_joints, "refuse Jacobians with more joints")->check(non_negative_integer(big))->capture_default_str();
}

namespace {

// Levenshtein distance, for "did you mean".
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] != b[j - 1])});
      diag = up;
    }
  }
  return row[b.size()];
}

// The first word that is not an option is the command (the top level has
// flags only).  CLI11 would call an unknown one an extra argument and say
// "A subcommand is required"; name it instead, with the near commands.
std::optional<std::string> command_problem(int argc, char** argv, const std::vector<Command>& commands) {
  std::vector<std::string> names;
  for (const auto& c : commands) names.push_back(c.name);
  std::string word;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--") break;
    if (a == "-" || a.empty() || a[0] != '-') {
      word = a;
      break;
    }
    if (a == "-h" || a == "--help" || a == "--version") return std::nullopt;  // CLI11 answers these
    return "unknown option '" + internal::printable(a) + "' before the command (wrenchcert --help)";
  }
  if (std::find(names.begin(), names.end(), word) != names.end()) return std::nullopt;
  std::string all;
  for (std::size_t i = 0; i < names.size(); ++i) all += (i ? ", " : "") + names[i];
  if (word.empty()) return "no command given; the commands are " + all + " (wrenchcert --help)";
  std::vector<std::string> near;
  for (const auto& n : names)
    if (edit_distance(word, n) <= 2 || n.rfind(word, 0) == 0) near.push_back(n);
  std::string msg = "unknown command '" + internal::printable(word) + "'";
  if (!near.empty()) {
    msg += "; did you mean ";
    for (std::size_t i = 0; i < near.size(); ++i) msg += (i ? " or '" : "'") + near[i] + "'";
    return msg + "?";
  }
  return msg + "; the commands are " + all + " (wrenchcert --help)";
}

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
  if (auto problem = command_problem(argc, argv, commands)) {
    std::cerr << "wrenchcert: error: " << *problem << "\n";
    return code(ExitCode::usage);
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print on stdout and exit 0; anything else is a
    // usage error, its message on stderr in wrenchcert's own form.
    if (e.get_exit_code() != 0) {
      std::string where;
      for (std::size_t i = 0; i < commands.size(); ++i)
        if (*subs[i]) where = " " + commands[i].name;
      std::string what = e.what();
      // "--jobs: 1 required INT:INT in [0, 1024] missing" names CLI11's
      // type strings; say what is missing in words.
      const auto colon = what.find(": ");
      if (dynamic_cast<const CLI::ArgumentMismatch*>(&e) && colon != std::string::npos &&
          what.size() >= 8 && what.compare(what.size() - 8, 8, " missing") == 0)
        what = what.substr(0, colon) + ": a value is missing after it";
      std::cerr << "wrenchcert: error: " << wrenchcert::internal::printable(what) << " (wrenchcert" << where
                << " --help)\n";
      return code(ExitCode::usage);
    }
    app.exit(e);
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
