// `wrenchcert sweep SPEC [-j N] [--out PREFIX] [--refine-width W] [--map FILE] [--zmap FILE]`
//
// Writes only what it is asked for (docs/sweep.md#outputs): --out PREFIX
// writes PREFIX.json and PREFIX.csv, --map and --zmap the pictures; with none
// of them the JSON goes to standard output.
#include "cli/cli.h"
#include "core/printable.h"
#include "wrenchcert/draw.h"
#include "wrenchcert/sweep.h"

#include <unistd.h>

#include <cstdio>

namespace wrenchcert::cli {
namespace {

struct SweepArgs {
  std::string spec_path, out, width, old_width, map, zmap;
  CLI::Option* old_width_option = nullptr;
  CLI::Option* out_option = nullptr;
  int jobs = 0, digits = 17;
  bool quiet = false;
  Common* common = nullptr;
} args;

int run_sweep_command() {
  // --width is the picture width in pixels in `draw`; one name, one meaning.
  if (args.old_width_option->count() > 0)
    throw UsageError("--width", "sweep has no --width (that is draw's picture width in pixels); the relative boundary "
                                "width is --refine-width W, e.g. --refine-width 1e-9");
  internal::OutputPlan plan;
  // The spec is read here (not by load_sweep_spec) so that its identity
  // joins the plan and "-" works.
  internal::InputBytes in = internal::read_input(args.spec_path, args.common->limits.max_file_bytes);
  plan.add_input(in);
  SweepSpec spec = parse_sweep_spec(in.bytes, in.name);
  const bool files = args.out_option->count() > 0;
  if (files && args.out.empty()) throw UsageError("--out", "an empty prefix (it would write .json and .csv)");
  if (files) {
    plan.add_output("--out", args.out + ".json");
    plan.add_output("--out", args.out + ".csv");
  }
  std::optional<PictureFormat> map_format, zmap_format;
  if (!args.map.empty()) {
    map_format = picture_format_for_path(args.map);
    plan.add_output("--map", args.map);
  }
  if (!args.zmap.empty()) {
    zmap_format = picture_format_for_path(args.zmap);
    plan.add_output("--zmap", args.zmap);
  }
  if (!args.width.empty()) {
    auto w = parse_rational(args.width);
    if (!w || !(*w > 0) || *w > 1) throw UsageError("--refine-width", "expected a relative width in (0, 1], e.g. 1e-9, got \"" + args.width + "\"");
    spec.refine_width = *w;
  }
  plan.validate();
  SweepOptions opt;
  opt.jobs = args.jobs;
  opt.limits = args.common->limits;
  // A progress bar only for a person watching a long sweep.
  if (!args.quiet && isatty(STDERR_FILENO)) {
    opt.progress = [](std::size_t done, std::size_t total) {
      if (total < 200) return;
      if (done % 16 != 0 && done != total) return;
      int width = 40, filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
      std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu analyses", filled, "========================================",
                   width - filled, "", done, total);
      std::fflush(stderr);
    };
  }
  SweepResult r = run_sweep(spec, opt);
  if (opt.progress) std::fprintf(stderr, "\r%70s\r", "");
  // Everything is computed before anything is written.
  std::string json_text = sweep_to_json(r, args.digits).dump(2) + "\n";
  if (!files && !map_format && !zmap_format) {
    internal::write_stdout(json_text);
    return code(ExitCode::ok);
  }
  std::string csv = files ? sweep_to_csv(r, args.digits) : std::string();
  std::string map = map_format ? draw_verdict_map(r, *map_format) : std::string();
  std::string zmap = zmap_format ? draw_z_map(r, *zmap_format) : std::string();
  std::string wrote;
  auto put = [&](const std::string& path, const std::string& bytes) {
    internal::write_file_atomic(path, bytes);
    wrote += (wrote.empty() ? "" : ", ") + internal::printable(path);
  };
  if (files) {
    put(args.out + ".json", json_text);
    put(args.out + ".csv", csv);
  }
  if (map_format) put(args.map, map);
  if (zmap_format) put(args.zmap, zmap);
  internal::write_stdout("sweep: " + std::to_string(r.grid.size()) + " grid points, " + std::to_string(r.boundaries.size()) +
                         " boundary intervals, " + std::to_string(r.analyses) + " analyses; wrote " + wrote + "\n");
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "sweep", 40,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("sweep", "sweep a case template over 1 or 2 parameters, refine verdict boundaries exactly (docs/sweep.md)");
      sub->add_option("SPEC", args.spec_path, "sweep spec (JSON: template, parameters, refine_width; - for standard input)")->required();
      sub->add_option("-j,--jobs", args.jobs, "worker threads (default: hardware concurrency)")->check(integer_in(0, 1024));
      args.out_option = sub->add_option("--out", args.out, "output prefix: writes PREFIX.json and PREFIX.csv (without --out, --map or --zmap the JSON goes to standard output)");
      sub->add_option("--refine-width", args.width, "boundary width relative to the parameter range (overrides refine_width; default 1e-9)");
      // Not shown in --help: refused with a message naming --refine-width.
      args.old_width_option = sub->add_option("--width", args.old_width)->group("");
      sub->add_option("--map", args.map, "also draw the verdict map (.svg or .png)");
      sub->add_option("--zmap", args.zmap, "also draw the heat map of z (.svg or .png)");
      sub->add_option("--digits", args.digits, "significant digits of decimals")->check(integer_in(15, 1000))->capture_default_str();
      sub->add_flag("-q,--quiet", args.quiet, "no progress bar");
      common.add_limit_options(sub);
      return sub;
    },
    run_sweep_command});

}  // namespace
}  // namespace wrenchcert::cli
