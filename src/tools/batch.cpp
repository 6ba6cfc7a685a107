// Streaming batch analysis of a JSONL corpus (docs/scale-out.md#batch).
#include "wrenchcert/batch.h"

#include "core/io.h"
#include "tools/journal.h"
#include "tools/parallel.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/fixtures.h"
#include "wrenchcert/report.h"

#include <filesystem>
#include <new>

namespace fs = std::filesystem;

namespace wrenchcert {

using nlohmann::json;

namespace {

constexpr std::uint64_t kFnvBasis = 0xcbf29ce484222325ull;
constexpr const char* kInternal = "internal error (a bug in wrenchcert; please report it with the line): ";

bool blank(const std::string& s) { return s.find_first_not_of(" \t\r") == std::string::npos; }

std::string error_line(const BatchItem& item, const std::string& message, const std::string& pointer) {
  json e = {{"line", item.line}, {"message", message}, {"pointer", pointer}};
  return item.result_prefix() + "\"error\":" + e.dump() + "}";
}

// The message of `e` as it would read with the pointer moved below `prefix`.
InputError below(const InputError& e, const std::string& prefix) {
  if (prefix.empty()) return e;
  return InputError(e.file(), prefix + (e.json_path() == "/" ? std::string() : e.json_path()), e.expected());
}

}  // namespace

std::string BatchItem::result_prefix() const {
  return "{\"id\":" + id_json + ",\"case_hash\":" + (case_hash ? "\"" + *case_hash + "\"" : std::string("null")) + ",";
}

std::string canonical_case_text(const std::string& json_text, const std::string& source) {
  return parse_json_exact(json_text, source).dump();
}

BatchItem prepare_batch_item(const std::string& raw, std::uint64_t line, const BatchContext& context) {
  BatchItem item;
  item.line = line;
  item.id_json = std::to_string(line);
  std::string text = raw;
  if (!text.empty() && text.back() == '\r') text.pop_back();
  const std::string where = context.input_name + ":" + std::to_string(line);
  auto fail = [&](const InputError& e) {
    item.error = error_line(item, e.what(), e.json_path());
    return item;
  };
  json doc;
  try {
    doc = parse_json_exact(text, where);
  } catch (const InputError& e) {
    item.case_hash = fnv1a64_hex(text);  // no JSON value: the line's bytes
    return fail(e);
  }
  const bool wrapper = doc.is_object() && (doc.contains("id") || doc.contains("case") || doc.contains("path"));
  if (!wrapper) {
    item.case_text = doc.dump();
    item.case_hash = fnv1a64_hex(item.case_text);
    item.source = where;
    if (!doc.is_object())
      return fail(InputError(where, "/", "a case object, {\"id\": ..., \"case\": {...}} or {\"id\": ..., \"path\": \"...\"}, got " +
                                             describe_json(doc)));
    return item;
  }
  if (doc.contains("id")) {
    const json& id = doc["id"];
    if (!id.is_string() && !id.is_number_integer() && !id.is_number_unsigned())
      return fail(InputError(where, "/id", "a string or an integer, got " + describe_json(id)));
    item.id_json = id.dump();
  }
  for (auto it = doc.begin(); it != doc.end(); ++it)
    if (it.key() != "id" && it.key() != "case" && it.key() != "path")
      return fail(InputError(where, "/" + it.key(), "unknown field \"" + it.key() + "\" (allowed in a line with an id: id, case, path)"));
  if (doc.contains("case") == doc.contains("path"))
    return fail(InputError(where, doc.contains("case") ? "/path" : "/case",
                           doc.contains("case") ? "either \"case\" or \"path\", not both"
                                                : "the case: \"case\": {...} or \"path\": \"file.json\""));
  if (doc.contains("case")) {
    item.case_text = doc["case"].dump();
    item.case_hash = fnv1a64_hex(item.case_text);
    item.source = where;
    item.pointer_prefix = "/case";
    return item;
  }
  const json& p = doc["path"];
  if (!p.is_string() || p.get<std::string>().empty())
    return fail(InputError(where, "/path", "a case file path (a non-empty string, relative to the JSONL file's directory)"));
  fs::path path(p.get<std::string>());
  item.source = path.is_absolute() ? path.string() : (fs::path(context.base_dir) / path).lexically_normal().string();
  internal::InputBytes in;
  try {
    in = internal::read_input(item.source, context.limits.max_file_bytes);
  } catch (const InputError& e) {
    item.error = error_line(item, e.what(), "/path");  // case_hash null: nothing was read
    return item;
  }
  try {
    item.case_text = canonical_case_text(in.bytes, item.source);
  } catch (const InputError& e) {
    item.case_hash = fnv1a64_hex(in.bytes);  // not JSON: the file's bytes
    return fail(e);
  }
  item.case_hash = fnv1a64_hex(item.case_text);
  return item;
}

std::string batch_result_line(const BatchItem& item, const BatchContext& context, bool* internal) {
  if (internal) *internal = false;
  if (item.error) return *item.error;
  try {
    Model m = parse_case(item.case_text, item.source, context.limits);
    AnalyzeOptions options = analyze_options(context.limits);
    options.measures = context.measures;
    Analysis a = analyze(m, options);
    ReportOptions ro;
    ro.digits = context.digits;
    return item.result_prefix() + "\"analysis\":" + to_json(m, a, ro).dump() + "}";
  } catch (const InputError& e) {
    const InputError moved = below(e, item.pointer_prefix);
    return error_line(item, moved.what(), moved.json_path());
  } catch (const std::bad_alloc&) {
    if (internal) *internal = true;
    return error_line(item, std::string(kInternal) + "out of memory", "");
  } catch (const std::exception& e) {
    if (internal) *internal = true;
    return error_line(item, std::string(kInternal) + e.what(), "");
  }
}

nlohmann::json batch_shard_options(const BatchContext& context) {
  return {{"digits", context.digits}, {"limits", limits_json(context.limits)}, {"measures", to_string(context.measures)}};
}

std::string batch_journal_header(const BatchContext& context, const BatchOptions& options) {
  json j;
  j["format"] = "wrenchcert-journal";
  j["format_version"] = 1;
  j["kind"] = "batch";
  j["tool_version"] = version();
  j["input"] = context.input_name;
  j["shard"] = options.shard_file ? json{{"k", options.shard.k}, {"n", options.shard.n}} : json(nullptr);
  j["options"] = batch_shard_options(context);
  return j.dump();
}

BatchSummary run_batch(const std::string& input, const std::string& output, const BatchContext& context,
                       const BatchOptions& options) {
  const bool to_stdout = output == "-";
  if (to_stdout && (options.shard_file || options.resume))
    throw UsageError("--out", "a shard file or a resumed run needs an output file, not standard output");
  internal::LineReader in(input, context.limits.max_file_bytes);
  std::uint64_t hash = kFnvBasis;
  in.on_bytes = [&](std::string_view b) { hash = fnv1a64_continue(hash, b); };

  const int jobs = internal::resolve_jobs(options.jobs);
  const std::size_t window = options.window ? options.window : std::max<std::size_t>(16, 4 * static_cast<std::size_t>(jobs));
  const json shard_options = batch_shard_options(context);
  // A previous shard file may be reused only if it is one of this run.
  auto same_run = [&](const std::string& first_line) {
    try {
      ShardHeader h = read_shard_header(json::parse(first_line), output);
      return h.kind == "batch" && h.tool_version == version() && h.input_name == context.input_name &&
             h.shard == options.shard && h.options == shard_options;
    } catch (const std::exception&) {
      return false;
    }
  };
  std::optional<internal::Journal> journal;
  if (!to_stdout)
    journal.emplace(output, batch_journal_header(context, options), options.resume,
                    options.shard_file ? std::function<bool(const std::string&)>(same_run) : nullptr);

  BatchSummary sum;
  BatchProgress progress;
  progress.bytes_total = in.size();
  std::string stdout_buffer;
  internal::LineReader::Line line;
  // Tags on the results, removed in emit: 'a' analysis, 'b' bad input, 'i' internal error.
  auto next = [&]() -> std::optional<internal::OrderedJob> {
    while (in.next(line)) {
      ++sum.lines;
      if (!line.too_long && blank(line.text)) continue;
      const std::uint64_t index = sum.items++;
      if (!options.shard.takes(index)) continue;
      BatchItem item;
      if (line.too_long) {
        item.line = line.number;
        item.id_json = std::to_string(line.number);
        item.error = error_line(item,
                                context.input_name + ":" + std::to_string(line.number) + ": line is longer than " +
                                    std::to_string(context.limits.max_file_bytes) + " bytes (--max-file-bytes)",
                                "");
      } else {
        item = prepare_batch_item(line.text, line.number, context);
      }
      if (journal && options.resume) {
        const std::string prefix = item.result_prefix();
        bool bad = false;
        auto matches = [&](const std::string& old) {
          if (old.compare(0, prefix.size(), prefix) != 0) return false;
          bad = old.compare(prefix.size(), 8, "\"error\":") == 0;
          if (!bad) return true;
          // An internal error is a bug, perhaps fixed since: analysed again.
          try {
            return json::parse(old).at("error").at("message").get<std::string>().rfind("internal error", 0) != 0;
          } catch (const std::exception&) {
            return false;
          }
        };
        if (auto old = journal->reuse(matches)) {
          internal::OrderedJob job;
          job.done = std::string(bad ? "b" : "a") + *old;
          ++progress.reused;
          return job;
        }
      }
      internal::OrderedJob job;
      job.work = [item = std::move(item), &context]() {
        bool internal = false;
        std::string r = batch_result_line(item, context, &internal);
        const char tag = internal ? 'i' : item.error || r.compare(item.result_prefix().size(), 8, "\"error\":") == 0 ? 'b' : 'a';
        return tag + r;
      };
      return job;
    }
    return std::nullopt;
  };
  auto emit = [&](std::string&& tagged) {
    sum.bad += tagged[0] == 'b';
    sum.internal += tagged[0] == 'i';
    const std::string_view result = std::string_view(tagged).substr(1);
    if (journal) {
      journal->write(std::string(result));
    } else {
      stdout_buffer.append(result);
      stdout_buffer += '\n';
      if (stdout_buffer.size() >= (1u << 16)) {
        internal::write_stdout(stdout_buffer);
        stdout_buffer.clear();
      }
    }
    ++sum.written;
    if (options.progress) {
      progress.done = sum.written;
      progress.bytes_read = in.consumed();
      options.progress(progress);
    }
  };
  internal::ordered_map(jobs, window, next, emit);
  sum.input_hash = hex64(hash);
  sum.input_bytes = in.consumed();
  sum.reused = progress.reused;
  if (to_stdout) {
    internal::write_stdout(stdout_buffer);
  } else {
    std::string header;
    if (options.shard_file) {
      ShardHeader h;
      h.kind = "batch";
      h.tool_version = version();
      h.input_name = context.input_name;
      h.input_hash = sum.input_hash;
      h.input_bytes = sum.input_bytes;
      h.items = sum.items;
      h.shard = options.shard;
      h.options = shard_options;
      header = to_json(h).dump() + "\n";
    }
    journal->finish(header);
  }
  return sum;
}

}  // namespace wrenchcert
