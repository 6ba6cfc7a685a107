// Merging batch and certify shards (docs/scale-out.md#merge).
#include "wrenchcert/merge.h"

#include "core/io.h"
#include "tools/journal.h"
#include "wrenchcert/certify.h"
#include "wrenchcert/error.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <memory>
#include <set>

namespace fs = std::filesystem;

namespace wrenchcert {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxLine = std::size_t(1) << 28;  // our own result lines

struct OpenShard {
  std::unique_ptr<internal::LineReader> reader;
  ShardHeader header;
};

OpenShard open_shard(const std::string& path) {
  OpenShard s;
  s.reader = std::make_unique<internal::LineReader>(path, kMaxLine);
  internal::LineReader::Line l;
  json j;
  if (!s.reader->next(l) || !l.newline || l.too_long || !json::accept(l.text))
    throw InputError(s.reader->name(), "line 1", "a wrenchcert shard file (its first line is the JSON header)");
  s.header = read_shard_header(json::parse(l.text), s.reader->name());
  return s;
}

// The shards in K order, checked as a set and of kind `kind`.
std::vector<OpenShard> open_set(const std::vector<std::string>& files, const std::string& kind) {
  std::vector<OpenShard> shards;
  std::vector<ShardHeader> headers;
  for (const auto& f : files) {
    shards.push_back(open_shard(f));
    headers.push_back(shards.back().header);
    if (headers.back().kind != kind)
      throw InputError(f, "/kind", "a " + kind + " shard (like " + files[0] + "), not a " + headers.back().kind + " shard");
  }
  const auto by_k = check_shard_set(headers, files);
  std::vector<OpenShard> ordered;
  for (auto i : by_k) ordered.push_back(std::move(shards[i]));
  return ordered;
}

// The next result line of shard `s` (item `index`), complete.
std::string next_line(OpenShard& s, std::uint64_t index) {
  internal::LineReader::Line l;
  if (!s.reader->next(l) || !l.newline || l.too_long)
    throw InputError(s.reader->name(), "line " + std::to_string(l.number ? l.number : 1),
                     "the complete result line of item " + std::to_string(index) + " (shard " + to_string(s.header.shard) +
                         " covers " + std::to_string(s.header.shard.count(s.header.items)) + " items)");
  return std::move(l.text);
}

void expect_end(OpenShard& s) {
  internal::LineReader::Line l;
  if (s.reader->next(l))
    throw InputError(s.reader->name(), "line " + std::to_string(l.number),
                     "no more lines (shard " + to_string(s.header.shard) + " covers " +
                         std::to_string(s.header.shard.count(s.header.items)) + " items)");
}

}  // namespace

ShardHeader read_shard_file_header(const std::string& path) { return open_shard(path).header; }

MergeSummary merge_batch(const std::vector<std::string>& files, const std::string& output) {
  auto shards = open_set(files, "batch");
  const std::uint64_t n = shards[0].header.shard.n, items = shards[0].header.items;
  MergeSummary sum;
  std::unique_ptr<internal::WorkFile> work;
  if (output != "-") work = std::make_unique<internal::WorkFile>(output, internal::Journal::journal_path(output));
  std::string buffer;
  try {
    for (std::uint64_t i = 0; i < items; ++i) {
      OpenShard& s = shards[static_cast<std::size_t>(i % n)];
      std::string line = next_line(s, i);
      // {"id":ID,"case_hash":H,"analysis"|"error":...}: ids are strings or
      // integers, so the first ,"case_hash": (quotes unescaped) is the key.
      const auto h = line.find(",\"case_hash\":");
      const auto rest = h == std::string::npos ? h : line.find(',', h + 13);
      if (line.rfind("{\"id\":", 0) != 0 || rest == std::string::npos || line.back() != '}')
        throw InputError(s.reader->name(), "", "batch result lines ({\"id\", \"case_hash\", \"analysis\" | \"error\"})");
      if (line.compare(rest, 9, ",\"error\":") == 0) {
        const auto m = line.find(",\"message\":\"", rest);
        if (m != std::string::npos && line.compare(m + 12, 14, "internal error") == 0) ++sum.internal;
        else ++sum.bad;
      }
      ++sum.items;
      line += '\n';
      if (work) {
        work->append(line);
      } else {
        buffer += line;
        if (buffer.size() >= (1u << 16)) {
          internal::write_stdout(buffer);
          buffer.clear();
        }
      }
    }
    for (auto& s : shards) expect_end(s);
    if (work) work->commit("", 0);
    else internal::write_stdout(buffer);
  } catch (...) {
    if (work) work->discard();
    throw;
  }
  return sum;
}

MergeSummary merge_certify(const std::vector<std::string>& files, const std::string& out_dir,
                           const std::function<void(const std::string&)>& on_written,
                           const std::function<void(const std::string&)>& on_bad) {
  auto shards = open_set(files, "certify");
  const std::uint64_t n = shards[0].header.shard.n, items = shards[0].header.items;
  MergeSummary sum;
  std::set<std::string> stems;
  for (std::uint64_t i = 0; i < items; ++i) {
    OpenShard& s = shards[static_cast<std::size_t>(i % n)];
    const std::string line = next_line(s, i);
    json j;
    try {
      j = json::parse(line);
    } catch (const json::exception&) {
      throw InputError(s.reader->name(), "", "complete JSON lines (item " + std::to_string(i) + ")");
    }
    if (!j.is_object() || j.value("index", json()) != i || !j.contains("case") || !j["case"].is_string())
      throw InputError(s.reader->name(), "", "the line of item " + std::to_string(i) + " ({\"index\": " + std::to_string(i) + ", \"case\", ...})");
    ++sum.items;
    if (j.contains("error")) {
      ++sum.bad;
      if (on_bad) on_bad(j["error"].value("message", std::string("bad case")));
      continue;
    }
    if (!j.contains("reference")) throw InputError(s.reader->name(), "", "a reference or an error for item " + std::to_string(i));
    const std::string stem = certify_stem(j["case"].get<std::string>());
    if (!stems.insert(stem).second)
      throw UsageError(j["case"].get<std::string>(), "case files need distinct names (two cases would write " + stem + ".reference.json)");
    const std::string path = (fs::path(out_dir) / (stem + ".reference.json")).string();
    // The unsharded run writes reference_json(...).dump(2); the parsed
    // compact line gives back the same JSON value, so the same bytes.
    internal::write_file_atomic(path, j["reference"].dump(2) + "\n");
    if (on_written) on_written(path);
  }
  for (auto& s : shards) expect_end(s);
  return sum;
}

}  // namespace wrenchcert
