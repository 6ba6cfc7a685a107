// `wrenchcert merge SHARD... [--out OUT]` (docs/scale-out.md#merge): the
// shards of one batch, certify or sweep run into the bytes the unsharded
// run writes.  The kind comes from the shard files' headers.
#include "cli/cli.h"
#include "cli/sweep_outputs.h"
#include "core/printable.h"
#include "tools/journal.h"
#include "wrenchcert/merge.h"
#include "wrenchcert/sweep_shard.h"

#include <iostream>

namespace wrenchcert::cli {
namespace {

struct MergeArgs {
  std::vector<std::string> shards;
  std::string out, map, zmap;
  int digits = 17;
  CLI::Option* out_option = nullptr;
  CLI::Option* digits_option = nullptr;
  Common* common = nullptr;
} args;

// Shard files are wrenchcert's own output: bounded generously.
constexpr std::size_t kMaxShardFileBytes = std::size_t(1) << 32;

int exit_for(const MergeSummary& s) {
  return code(s.internal ? ExitCode::internal_error : s.bad ? ExitCode::bad_input : ExitCode::ok);
}

int run_merge() {
  internal::refuse_stdin_twice(args.shards);
  for (const auto& s : args.shards)
    if (s == "-") throw UsageError("-", "merge reads shard files, not standard input");
  std::vector<ShardHeader> headers;
  for (const auto& s : args.shards) headers.push_back(read_shard_file_header(s));
  const std::string kind = headers[0].kind;
  std::size_t grids = 0, refines = 0;
  for (const auto& h : headers) {
    grids += h.kind == "sweep-grid";
    refines += h.kind == "sweep-refine";
  }
  const bool sweep_final = refines > 0;
  const bool out_given = args.out_option->count() > 0;
  if (!sweep_final && (!args.map.empty() || !args.zmap.empty() || args.digits_option->count() > 0))
    throw UsageError(!args.map.empty() ? "--map" : !args.zmap.empty() ? "--zmap" : "--digits",
                     "only the final sweep merge (the grid map with its refine shards) writes pictures and decimals");
  internal::OutputPlan plan;
  for (const auto& s : args.shards) plan.add_input_path(s);

  if (sweep_final) {
    if (grids != 1 || grids + refines != headers.size())
      throw InputError(args.shards[0], "", "the final sweep merge takes one grid map and its refine shards (given: " +
                                               std::to_string(grids) + " grid file(s), " + std::to_string(refines) +
                                               " refine shard(s), " + std::to_string(headers.size() - grids - refines) + " other)");
    SweepOutputs outputs;
    outputs.out = args.out;
    outputs.files = out_given;
    outputs.map = args.map;
    outputs.zmap = args.zmap;
    outputs.digits = args.digits;
    outputs.add_to(plan);
    plan.validate();
    ShardText grid;
    std::vector<ShardText> refine;
    for (std::size_t i = 0; i < headers.size(); ++i) {
      internal::InputBytes in = internal::read_input(args.shards[i], kMaxShardFileBytes, "the 4 GiB limit of shard files");
      (headers[i].kind == "sweep-grid" ? grid : refine.emplace_back()) = ShardText{in.name, std::move(in.bytes)};
    }
    outputs.write(merge_sweep(grid, refine));
    return code(ExitCode::ok);
  }
  if (kind == "sweep-grid") {
    if (!out_given) throw UsageError("--out", "the merged grid map needs --out FILE");
    plan.add_output("--out", args.out);
    plan.validate();
    std::vector<ShardText> shards;
    for (const auto& s : args.shards) {
      internal::InputBytes in = internal::read_input(s, kMaxShardFileBytes, "the 4 GiB limit of shard files");
      shards.push_back(ShardText{in.name, std::move(in.bytes)});
    }
    const std::string text = merge_sweep_grid(shards);
    internal::write_file_atomic(args.out, text);
    internal::write_stdout("merge: grid map of " + std::to_string(headers[0].items) + " points from " +
                           std::to_string(shards.size()) + " shard(s); wrote " + internal::printable(args.out) + "\n");
    return code(ExitCode::ok);
  }
  if (kind == "batch") {
    const std::string out = out_given ? args.out : "-";
    if (out != "-") {
      plan.add_output("--out", out);
      plan.add_output("--out", internal::Journal::journal_path(out));
    }
    plan.validate();
    MergeSummary s = merge_batch(args.shards, out);
    std::string summary = "merge: " + std::to_string(s.items) + " case(s) from " + std::to_string(args.shards.size()) +
                          " shard(s), " + std::to_string(s.bad) + " bad input";
    if (s.internal) summary += ", " + std::to_string(s.internal) + " internal error(s)";
    if (out == "-") std::cerr << "wrenchcert: " << summary << "\n";
    else internal::write_stdout(summary + "; wrote " + internal::printable(out) + "\n");
    return exit_for(s);
  }
  if (kind == "certify") {
    if (!out_given) throw UsageError("--out", "certify shards are merged into --out DIR, the reference files' directory");
    plan.add_output_directory("--out", args.out);
    plan.validate();
    std::string report;
    MergeSummary s = merge_certify(
        args.shards, args.out, [&](const std::string& path) { report += "wrote " + internal::printable(path) + "\n"; },
        [](const std::string& message) { std::cerr << "wrenchcert: error: " << internal::printable(message) << "\n"; });
    if (s.bad)
      report += std::to_string(s.items - s.bad) + " reference file(s) written, " + std::to_string(s.bad) + " bad input\n";
    internal::write_stdout(report);
    return exit_for(s);
  }
  throw InputError(args.shards[0], "/kind", "a batch, certify, sweep-grid or sweep-refine shard");
}

WRENCHCERT_COMMAND(Command{
    "merge", 46,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("merge", "merge the shard files of one batch, certify or sweep run (docs/scale-out.md)");
      sub->add_option("SHARD", args.shards, "shard files (all N of one run; a sweep's final merge: the grid map and the refine shards)")->required();
      args.out_option = sub->add_option("--out", args.out, "batch: OUT.jsonl (- or none: standard output); certify: DIR; sweep grid shards: the grid map FILE; sweep refine shards: PREFIX (PREFIX.json, PREFIX.csv)");
      sub->add_option("--map", args.map, "final sweep merge: also draw the verdict map (.svg or .png)");
      sub->add_option("--zmap", args.zmap, "final sweep merge: also draw the heat map of z (.svg or .png)");
      args.digits_option = sub->add_option("--digits", args.digits, "final sweep merge: significant digits of decimals")->check(integer_in(15, 1000))->capture_default_str();
      return sub;
    },
    run_merge});

}  // namespace
}  // namespace wrenchcert::cli
