// `wrenchcert sweep SPEC [-j N] [--out PREFIX] [--refine-width W] [--map FILE] [--zmap FILE]`
// `wrenchcert sweep SPEC [--refine GRID] --shard K/N --out FILE` (docs/scale-out.md#sweeps)
//
// Writes only what it is asked for (docs/sweep.md#outputs): --out PREFIX
// writes PREFIX.json and PREFIX.csv, --map and --zmap the pictures; with none
// of them the JSON goes to standard output.
#include "cli/cli.h"
#include "cli/sweep_outputs.h"
#include "core/printable.h"
#include "wrenchcert/sweep_shard.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

namespace wrenchcert::cli {
namespace {

struct SweepArgs {
  std::string spec_path, out, width, old_width, map, zmap, shard, refine;
  CLI::Option* old_width_option = nullptr;
  CLI::Option* out_option = nullptr;
  CLI::Option* digits_option = nullptr;
  int jobs = 0, digits = 17;
  bool quiet = false;
  Common* common = nullptr;
} args;

// Progress bar for a person watching a long sweep.
void progress_bar(std::size_t done, std::size_t total) {
  if (total < 200) return;
  if (done % 16 != 0 && done != total) return;
  int width = 40, filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
  std::fprintf(stderr, "\r[%.*s%*s] %zu/%zu analyses", filled, "========================================",
               width - filled, "", done, total);
  std::fflush(stderr);
}

// Shard files are wrenchcert's own output: bounded generously.
constexpr std::size_t kMaxShardFileBytes = std::size_t(1) << 32;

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
  const bool sharded = !args.shard.empty(), refine = !args.refine.empty();
  SweepOutputs outputs;
  outputs.out = args.out;
  outputs.files = args.out_option->count() > 0;
  outputs.map = args.map;
  outputs.zmap = args.zmap;
  outputs.digits = args.digits;
  internal::InputBytes grid;
  if (refine && !sharded)
    throw UsageError("--refine", "the refine pass runs as shards: add --shard K/N (--shard 0/1 on one machine), then "
                                 "merge the grid map with the refine shards (docs/scale-out.md#sweeps)");
  if (sharded) {
    // A shard writes its shard file only; merge writes the sweep's outputs.
    if (!args.map.empty() || !args.zmap.empty())
      throw UsageError(args.map.empty() ? "--zmap" : "--map", "a shard run writes its shard file only; merge draws the pictures");
    if (args.digits_option->count() > 0) throw UsageError("--digits", "shard files are exact; give --digits to merge");
    if (!outputs.files || args.out.empty()) throw UsageError("--out", "--shard needs --out FILE, the shard file to write");
    if (!args.width.empty() && !refine)
      throw UsageError("--refine-width", "applies to the refine pass (--refine GRID --shard K/N), not to the grid pass");
    plan.add_output("--out", args.out);
    if (refine) {
      grid = internal::read_input(args.refine, kMaxShardFileBytes, "the 4 GiB limit of shard files");
      plan.add_input(grid);
    }
  } else {
    outputs.add_to(plan);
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
  if (!args.quiet && isatty(STDERR_FILENO)) opt.progress = progress_bar;
  if (sharded) {
    const Shard shard = *parse_shard(args.shard);
    const ShardText spec_file{in.name, in.bytes};
    const std::string text = refine ? sweep_refine_shard(spec, spec_file, ShardText{grid.name, grid.bytes}, shard, opt)
                                    : sweep_grid_shard(spec, spec_file, shard, opt);
    if (opt.progress) std::fprintf(stderr, "\r%70s\r", "");
    internal::write_file_atomic(args.out, text);
    const ShardHeader h = read_shard_text_header(ShardText{args.out, text});
    internal::write_stdout("sweep: " + std::string(refine ? "refine" : "grid") + " shard " + args.shard + ", " +
                           std::to_string(h.shard.count(h.items)) + " of " + std::to_string(h.items) +
                           (refine ? " boundary cells" : " grid points") + "; wrote " + internal::printable(args.out) + "\n");
    return code(ExitCode::ok);
  }
  SweepResult r = run_sweep(spec, opt);
  if (opt.progress) std::fprintf(stderr, "\r%70s\r", "");
  outputs.write(r);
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
      args.digits_option = sub->add_option("--digits", args.digits, "significant digits of decimals")->check(integer_in(15, 1000))->capture_default_str();
      sub->add_option("--shard", args.shard, "compute shard K of N only and write it to --out FILE (docs/scale-out.md#sweeps)")->check(shard_validator());
      sub->add_option("--refine", args.refine, "with --shard: refine the boundary cells of this merged grid map");
      sub->add_flag("-q,--quiet", args.quiet, "no progress bar");
      common.add_limit_options(sub);
      return sub;
    },
    run_sweep_command});

}  // namespace
}  // namespace wrenchcert::cli
