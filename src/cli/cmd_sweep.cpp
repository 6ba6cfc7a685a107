// `wrenchcert sweep SPEC.json [-j N] [--out PREFIX] [--width W] [--map FILE] [--zmap FILE]`
#include "cli/cli.h"
#include "wrenchcert/draw.h"
#include "wrenchcert/sweep.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>

namespace wrenchcert::cli {
namespace {

struct SweepArgs {
  std::string spec_path, out = "sweep", width, map, zmap;
  int jobs = 0, digits = 17;
  bool quiet = false;
  Common* common = nullptr;
} args;

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  if (!f) throw InputError(path, "", "cannot open the file for writing");
  f << text;
  if (!f) throw InputError(path, "", "cannot write the file");
}

int run_sweep_command() {
  SweepSpec spec = load_sweep_spec(args.spec_path);
  if (!args.width.empty()) {
    auto w = parse_rational(args.width);
    if (!w || !(*w > 0) || *w > 1) throw InputError("--width", "", "expected a relative width in (0, 1], e.g. 1e-9");
    spec.refine_width = *w;
  }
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
  std::string csv = sweep_to_csv(r, args.digits);
  write_file(args.out + ".json", json_text);
  write_file(args.out + ".csv", csv);
  if (!args.map.empty()) draw_verdict_map(r, args.map);
  if (!args.zmap.empty()) draw_z_map(r, args.zmap);
  std::cout << "sweep: " << r.grid.size() << " grid points, " << r.boundaries.size() << " boundary intervals, "
            << r.analyses << " analyses; wrote " << args.out << ".json, " << args.out << ".csv";
  if (!args.map.empty()) std::cout << ", " << args.map;
  if (!args.zmap.empty()) std::cout << ", " << args.zmap;
  std::cout << "\n";
  return code(ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "sweep", 40,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("sweep", "sweep a case template over 1 or 2 parameters, refine verdict boundaries exactly (docs/sweep.md)");
      sub->add_option("SPEC", args.spec_path, "sweep spec (JSON: template, parameters, refine_width)")->required();
      sub->add_option("-j,--jobs", args.jobs, "worker threads (default: hardware concurrency)")->check(CLI::Range(0, 1024));
      sub->add_option("--out", args.out, "output prefix: writes PREFIX.json and PREFIX.csv")->capture_default_str();
      sub->add_option("--width", args.width, "boundary width relative to the parameter range (overrides refine_width; default 1e-9)");
      sub->add_option("--map", args.map, "also draw the verdict map (.svg or .png)");
      sub->add_option("--zmap", args.zmap, "also draw the heat map of z (.svg or .png)");
      sub->add_option("--digits", args.digits, "significant digits of decimals")->check(CLI::Range(15, 1000))->capture_default_str();
      sub->add_flag("-q,--quiet", args.quiet, "no progress bar");
      common.add_limit_options(sub);
      return sub;
    },
    run_sweep_command});

}  // namespace
}  // namespace wrenchcert::cli
