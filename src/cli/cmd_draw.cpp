// `wrenchcert draw CASE --out FILE.svg|.png`
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/draw.h"

namespace wrenchcert::cli {
namespace {

struct DrawArgs {
  std::string case_path, out;
  int width = 960, height = 720;
  Common* common = nullptr;
} args;

int run_draw() {
  internal::OutputPlan plan;
  Model model = read_case(args.case_path, args.common->limits, plan);
  const PictureFormat format = picture_format_for_path(args.out);
  plan.add_output("--out", args.out);
  plan.validate();
  Analysis a = analyze(model, analyze_options(args.common->limits));
  DrawOptions o;
  o.width = args.width;
  o.height = args.height;
  internal::write_file_atomic(args.out, draw_polyhedron(model, a, format, o));
  internal::write_stdout("wrote " + internal::printable(args.out) + "\n");
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "draw", 50,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("draw", "draw a planar case's polyhedron of possible wrenches (SVG or PNG)");
      sub->add_option("CASE", args.case_path, "planar case file (JSON; - for standard input)")->required();
      sub->add_option("--out", args.out, "output picture, .svg or .png")->required();
      sub->add_option("--width", args.width, "picture width")->check(integer_in(400, 8000))->capture_default_str();
      sub->add_option("--height", args.height, "picture height")->check(integer_in(300, 8000))->capture_default_str();
      common.add_limit_options(sub);
      return sub;
    },
    run_draw});

}  // namespace
}  // namespace wrenchcert::cli
