// `wrenchcert export CASE --format ext|ine|off --out FILE`
#include "cli/cli.h"
#include "wrenchcert/export.h"


namespace wrenchcert::cli {
namespace {

struct ExportArgs {
  std::string case_path, out;
  std::string format;
  Common* common = nullptr;
} args;

int run_export() {
  internal::OutputPlan plan;
  Model model = read_case(args.case_path, args.common->limits, plan);
  const bool to_stdout = args.out.empty() || args.out == "-";
  if (!to_stdout) plan.add_output("--out", args.out);
  plan.validate();
  Analysis a = analyze(model, analyze_options(args.common->limits));
  const ExportFormat format = args.format == "ine" ? ExportFormat::ine : args.format == "off" ? ExportFormat::off : ExportFormat::ext;
  std::string text = export_polyhedron(model, a, format);
  if (to_stdout) internal::write_stdout(text);
  else internal::write_file_atomic(args.out, text);
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "export", 60,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("export", "export P: cddlib/lrs .ext (V) / .ine (H), or an OFF mesh (planar, box-truncated)");
      sub->add_option("CASE", args.case_path, "case file (JSON; - for standard input)")->required();
      sub->add_option("--format", args.format, "ext, ine or off")->required()->transform(one_of({"ext", "ine", "off"}));
      sub->add_option("--out", args.out, "output file (default or -: standard output)");
      common.add_limit_options(sub);
      return sub;
    },
    run_export});

}  // namespace
}  // namespace wrenchcert::cli
