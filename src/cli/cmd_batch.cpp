// `wrenchcert batch IN.jsonl --out OUT.jsonl [-j N] [--shard K/N] [--resume]`
// (docs/scale-out.md#batch): one result line per case line, in order.
#include "cli/cli.h"
#include "core/printable.h"
#include "tools/journal.h"
#include "wrenchcert/batch.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace wrenchcert::cli {
namespace {

struct BatchArgs {
  std::string input, out = "-", shard;
  int jobs = 0, digits = 17;
  std::string measures = "all";
  bool resume = false, quiet = false;
  Common* common = nullptr;
} args;

int run_batch_command() {
  BatchOptions options;
  if (!args.shard.empty()) {
    options.shard = *parse_shard(args.shard);  // checked by the validator
    options.shard_file = true;
  }
  options.resume = args.resume;
  options.jobs = args.jobs;
  if (args.out == "-" && (options.shard_file || options.resume))
    throw UsageError("--out", std::string(options.shard_file ? "--shard" : "--resume") +
                                  " needs --out FILE (the shard file or the output to resume), not standard output");
  internal::OutputPlan plan;
  if (args.input != "-") plan.add_input_path(args.input);
  if (args.out != "-") {
    plan.add_output("--out", args.out);
    plan.add_output("--out", internal::Journal::journal_path(args.out));
  }
  plan.validate();

  BatchContext context;
  context.input_name = args.input == "-" ? internal::kStdinName : args.input;
  const std::string dir = std::filesystem::path(args.input).parent_path().string();
  context.base_dir = args.input == "-" || dir.empty() ? "." : dir;
  context.limits = args.common->limits;
  context.digits = args.digits;
  context.measures = parse_measures(args.measures);

  // A progress bar only for a person watching: at most ten redraws a second.
  const bool bar = !args.quiet && isatty(STDERR_FILENO);
  auto last = std::chrono::steady_clock::now();
  if (bar) {
    options.progress = [&last](const BatchProgress& p) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::milliseconds(100)) return;
      last = now;
      const int width = 30;
      if (p.bytes_total > 0) {
        const int filled = static_cast<int>(width * std::min<std::uint64_t>(p.bytes_read, p.bytes_total) / p.bytes_total);
        std::fprintf(stderr, "\r[%.*s%*s] %3d%% ", filled, "==============================", width - filled, "",
                     static_cast<int>(100 * std::min<std::uint64_t>(p.bytes_read, p.bytes_total) / p.bytes_total));
      } else {
        std::fprintf(stderr, "\r");
      }
      std::fprintf(stderr, "%llu case(s)", static_cast<unsigned long long>(p.done));
      if (p.reused) std::fprintf(stderr, ", %llu reused", static_cast<unsigned long long>(p.reused));
      std::fflush(stderr);
    };
  }
  BatchSummary s = run_batch(args.input, args.out, context, options);
  if (bar) std::fprintf(stderr, "\r%70s\r", "");
  std::string summary = "batch: " + std::to_string(s.written) + " case(s)";
  if (options.shard_file) summary += " of " + std::to_string(s.items) + " (shard " + args.shard + ")";
  summary += ", " + std::to_string(s.bad) + " bad input";
  if (s.internal) summary += ", " + std::to_string(s.internal) + " internal error(s)";
  if (options.resume) summary += ", " + std::to_string(s.reused) + " reused";
  if (args.out == "-") {
    std::fprintf(stderr, "wrenchcert: %s\n", summary.c_str());
  } else {
    internal::write_stdout(summary + "; wrote " + internal::printable(args.out) + "\n");
  }
  return code(s.internal ? ExitCode::internal_error : s.bad ? ExitCode::bad_input : ExitCode::ok);
}

WRENCHCERT_COMMAND(Command{
    "batch", 45,
    [](CLI::App& app, Common& common) {
      args.common = &common;
      CLI::App* sub = app.add_subcommand("batch", "analyse a JSONL corpus, one result line per case line (docs/scale-out.md)");
      sub->add_option("IN", args.input, "JSONL input: one case, {\"id\", \"case\"} or {\"id\", \"path\"} per line; - for standard input")->required();
      sub->add_option("--out", args.out, "JSONL output (- for standard output, the default)")->capture_default_str();
      sub->add_option("-j,--jobs", args.jobs, "worker threads (default: hardware concurrency)")->check(integer_in(0, 1024));
      sub->add_option("--shard", args.shard, "take the lines with index mod N = K and write a shard file (wrenchcert merge)")->check(shard_validator());
      sub->add_flag("--resume", args.resume, "reuse the results of a previous (killed or finished) run with the same case hashes");
      sub->add_option("--measures", args.measures,
                      "what each analysis computes, as analyze --measures (default all); without polyhedron and z "
                      "the verdict-first route runs")->capture_default_str();
      sub->add_option("--digits", args.digits, "significant digits of decimals")->check(integer_in(15, 1000))->capture_default_str();
      sub->add_flag("-q,--quiet", args.quiet, "no progress bar");
      common.add_limit_options(sub);
      return sub;
    },
    run_batch_command});

}  // namespace
}  // namespace wrenchcert::cli
