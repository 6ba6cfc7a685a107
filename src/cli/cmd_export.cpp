// `wrenchcert export CASE --format ext|ine|off --out FILE`
#include "cli/cli.h"
#include "wrenchcert/export.h"

#include <fstream>
#include <iostream>
#include <map>

namespace wrenchcert::cli {
namespace {

struct ExportArgs {
  std::string case_path, out;
  ExportFormat format = ExportFormat::ext;
  Common* common = nullptr;
} args;

int run_export() {
  Model model = load_case(args.case_path, args.common->limits);
  Analysis a = analyze(model);
  std::string text = export_polyhedron(model, a, args.format);
  if (args.out.empty() || args.out == "-") {
    std::cout << text;
    return code(ExitCode::ok);
  }
  std::ofstream f(args.out, std::ios::binary);
  if (!f) throw InputError(args.out, "", "cannot open the file for writing");
  f << text;
  if (!f) throw InputError(args.out, "", "cannot write the file");
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "export", 60,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("export", "export P: cddlib/lrs .ext (V) / .ine (H), or an OFF mesh (planar, box-truncated)");
      sub->add_option("CASE", args.case_path, "case file (JSON)")->required();
      std::map<std::string, ExportFormat> formats{{"ext", ExportFormat::ext}, {"ine", ExportFormat::ine}, {"off", ExportFormat::off}};
      sub->add_option("--format", args.format, "ext, ine or off")->required()->transform(CLI::CheckedTransformer(formats, CLI::ignore_case));
      sub->add_option("--out", args.out, "output file (default: standard output)");
      common.add_limit_options(sub);
      return sub;
    },
    run_export});

}  // namespace
}  // namespace wrenchcert::cli
