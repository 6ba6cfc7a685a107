// wrenchcert command line: parse, dispatch to the registered subcommand,
// turn exceptions into documented exit codes.  No analysis logic here.
#include "cli/cli.h"
#include "wrenchcert/analyze.h"

#include <algorithm>
#include <iostream>

namespace wrenchcert::cli {

std::vector<Command>& registry() {
  static std::vector<Command> commands;
  return commands;
}

void Common::add_limit_options(CLI::App* sub) {
  sub->add_option("--max-contacts", limits.max_contacts, "refuse cases with more contacts")->capture_default_str();
  sub->add_option("--max-edges", limits.max_edges, "refuse pyramids with more edges")->capture_default_str();
  sub->add_option("--max-generators", limits.max_generators, "refuse more W columns in total")->capture_default_str();
  sub->add_option("--max-digits", limits.max_number_digits, "refuse numbers with more digits")->capture_default_str();
  sub->add_option("--max-file-bytes", limits.max_file_bytes, "refuse larger files")->capture_default_str();
  sub->add_option("--max-joints", limits.max_joints, "refuse Jacobians with more joints")->capture_default_str();
}

}  // namespace wrenchcert::cli

int main(int argc, char** argv) {
  using namespace wrenchcert::cli;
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
    int rc = app.exit(e);
    return rc == 0 ? 0 : code(ExitCode::usage);
  }
  for (std::size_t i = 0; i < commands.size(); ++i) {
    if (!*subs[i]) continue;
    try {
      return commands[i].run();
    } catch (const wrenchcert::InputError& e) {
      std::cerr << "wrenchcert: error: " << e.what() << "\n";
      return code(ExitCode::bad_input);
    } catch (const std::exception& e) {
      std::cerr << "wrenchcert: internal error: " << e.what() << "\n";
      return code(ExitCode::internal_error);
    }
  }
  return code(ExitCode::usage);
}
