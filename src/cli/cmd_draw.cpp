// `wrenchcert draw CASE [--out FILE.svg|.png] [--support-region FILE.svg|.png]`:
// the polyhedron of possible wrenches (planar cases) and the support region
// of the centre of mass, each written only when asked for.
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/draw.h"

namespace wrenchcert::cli {
namespace {

struct DrawArgs {
  std::string case_path, out, support_region;
  int width = 960, height = 720;
  Common* common = nullptr;
} args;

int run_draw() {
  if (args.out.empty() && args.support_region.empty())
    throw UsageError("--out", "give --out FILE (the polyhedron picture), --support-region FILE, or both");
  internal::OutputPlan plan;
  Model model = read_case(args.case_path, args.common->limits, plan);
  // Every output is checked before anything is computed.
  PictureFormat out_format = PictureFormat::svg, region_format = PictureFormat::svg;
  if (!args.out.empty()) {
    out_format = picture_format_for_path(args.out);
    plan.add_output("--out", args.out);
  }
  if (!args.support_region.empty()) {
    region_format = picture_format_for_path(args.support_region);
    plan.add_output("--support-region", args.support_region);
  }
  plan.validate();
  const AnalyzeOptions ao = analyze_options(args.common->limits);
  Analysis a = analyze(model, ao);
  DrawOptions o;
  o.width = args.width;
  o.height = args.height;
  o.hull = ao.hull;
  // Both pictures are drawn before either is written: a case one of them
  // refuses (InputError) leaves no file behind.
  std::string polyhedron, region;
  if (!args.out.empty()) polyhedron = draw_polyhedron(model, a, out_format, o);
  if (!args.support_region.empty()) region = draw_support_region(model, a, region_format, o);
  std::string said;
  if (!args.out.empty()) {
    internal::write_file_atomic(args.out, polyhedron);
    said += "wrote " + internal::printable(args.out) + "\n";
  }
  if (!args.support_region.empty()) {
    internal::write_file_atomic(args.support_region, region);
    said += "wrote " + internal::printable(args.support_region) + "\n";
  }
  internal::write_stdout(said);
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "draw", 50,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand(
          "draw", "draw a planar case's polyhedron of possible wrenches, or a case's support region (SVG or PNG)");
      sub->add_option("CASE", args.case_path, "case file (JSON; - for standard input)")->required();
      sub->add_option("--out", args.out, "polyhedron picture of a planar case, .svg or .png");
      sub->add_option("--support-region", args.support_region,
                      "picture of the support region of the centre of mass, .svg or .png (docs/theory.md#support-region)");
      sub->add_option("--width", args.width, "picture width")->check(integer_in(400, 8000))->capture_default_str();
      sub->add_option("--height", args.height, "picture height")->check(integer_in(300, 8000))->capture_default_str();
      common.add_limit_options(sub);
      return sub;
    },
    run_draw});

}  // namespace
}  // namespace wrenchcert::cli
