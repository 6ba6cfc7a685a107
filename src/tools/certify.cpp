// Reference files at scale: current-reference checks and sharded certify runs
// (docs/scale-out.md#certify).
#include "wrenchcert/certify.h"

#include "core/io.h"
#include "tools/journal.h"
#include "wrenchcert/analyze.h"
#include "wrenchcert/fixtures.h"

#include <sys/stat.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace wrenchcert {

using nlohmann::json;

std::string reference_text(const Model& model, const AnalyzeOptions& options) {
  AnalyzeOptions with_quality = options;
  with_quality.quality = true;  // a reference file carries the grasp and balance measures too
  return reference_json(model, analyze(model, with_quality), model.source_text).dump(2) + "\n";
}

std::string certify_stem(const std::string& case_argument) {
  return case_argument == "-" ? std::string("stdin") : fs::path(case_argument).stem().string();
}

bool reference_is_current(const std::string& path, const std::string& case_bytes) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  try {
    // Our own output: read as plain JSON, bounded by a generous limit.
    json j = json::parse(internal::read_input(path, std::size_t(1) << 30).bytes);
    return j.at("format") == "wrenchcert-reference" && j.at("tool_version") == version() &&
           j.at("case_hash").at("hex") == fnv1a64_hex(case_bytes) &&
           j.at("case_hash").at("bytes") == case_bytes.size();
  } catch (const std::exception&) {
    return false;
  }
}

std::string certify_input_hash(const std::vector<std::string>& cases, std::uint64_t* bytes) {
  std::uint64_t h = fnv1a64("");
  std::uint64_t n = 0;
  for (const auto& c : cases) {
    h = fnv1a64_continue(fnv1a64_continue(h, c), "\n");
    n += c.size() + 1;
  }
  if (bytes) *bytes = n;
  return hex64(h);
}

CertifySummary run_certify_shard(const std::vector<std::string>& cases, const std::string& output,
                                 const CertifyShardOptions& options, const std::function<void(const std::string&)>& on_bad) {
  ShardHeader h;
  h.kind = "certify";
  h.tool_version = version();
  h.input_name = std::to_string(cases.size()) + " case argument(s)";
  h.input_hash = certify_input_hash(cases, &h.input_bytes);
  h.items = cases.size();
  h.shard = options.shard;
  h.options = {{"limits", limits_json(options.limits)}};
  const json header = to_json(h);
  json jh = {{"format", "wrenchcert-journal"}, {"format_version", 1}, {"kind", "certify"}, {"shard", header}};
  auto same_run = [&](const std::string& first_line) {
    try {
      return json::parse(first_line) == header;
    } catch (const std::exception&) {
      return false;
    }
  };
  internal::Journal journal(output, jh.dump(), options.resume, same_run);
  CertifySummary sum;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (!options.shard.takes(i)) continue;
    const std::string& path = cases[i];
    std::string prefix = "{\"index\":" + std::to_string(i) + ",\"case\":" + json(path).dump() + ",\"case_hash\":";
    internal::InputBytes in;
    std::optional<std::string> read_error;
    try {
      in = internal::read_input(path, options.limits.max_file_bytes);
      prefix += json{{"hex", fnv1a64_hex(in.bytes)}, {"bytes", in.bytes.size()}}.dump() + ",";
    } catch (const InputError& e) {
      read_error = e.what();
      prefix += "null,";
    }
    std::string line;
    bool bad = false;
    if (options.resume) {
      if (auto old = journal.reuse([&](const std::string& l) { return l.compare(0, prefix.size(), prefix) == 0; })) {
        line = std::move(*old);
        bad = line.compare(prefix.size(), 8, "\"error\":") == 0;
        ++sum.reused;
      }
    }
    if (line.empty()) {
      auto error = [&](const std::string& message, const std::string& pointer) {
        bad = true;
        return prefix + "\"error\":" + json{{"message", message}, {"pointer", pointer}}.dump() + "}";
      };
      if (read_error) {
        line = error(*read_error, "");
      } else {
        try {
          Model m = parse_case(in.bytes, in.name, options.limits);
          line = prefix + "\"reference\":" + reference_json(m, analyze(m, [&] {
            AnalyzeOptions o = analyze_options(options.limits);
            o.quality = true;  // as reference_text: sharded and single runs write the same bytes
            return o;
          }()), m.source_text).dump() + "}";
        } catch (const InputError& e) {
          line = error(e.what(), e.json_path());
        }
      }
    }
    if (bad) {
      ++sum.bad;
      if (on_bad) on_bad(json::parse(line).at("error").at("message").get<std::string>());
    } else {
      ++sum.written;
    }
    journal.write(line);
  }
  journal.finish(header.dump() + "\n");
  return sum;
}

}  // namespace wrenchcert
