// Shard selection and shard file headers (docs/scale-out.md#sharding).
#include "wrenchcert/shard.h"

#include "wrenchcert/error.h"

#include <charconv>

namespace wrenchcert {

using nlohmann::json;

std::optional<Shard> parse_shard(const std::string& text, std::string* why) {
  auto fail = [&](const std::string& w) -> std::optional<Shard> {
    if (why) *why = w;
    return std::nullopt;
  };
  const std::string expected = "expected K/N with integers 0 <= K < N <= " + std::to_string(kMaxShards) +
                               " (e.g. 3/8), got \"" + text + "\"";
  const auto slash = text.find('/');
  if (slash == std::string::npos) return fail(expected);
  auto number = [](const std::string& s, std::uint64_t& v) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) return false;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    return ec == std::errc() && end == s.data() + s.size();
  };
  Shard s;
  if (!number(text.substr(0, slash), s.k) || !number(text.substr(slash + 1), s.n) || s.n == 0 || s.n > kMaxShards ||
      s.k >= s.n)
    return fail(expected);
  return s;
}

json limits_json(const InputLimits& l) {
  return {{"max_file_bytes", l.max_file_bytes}, {"max_number_digits", l.max_number_digits},
          {"max_contacts", l.max_contacts},     {"max_edges", l.max_edges},
          {"max_generators", l.max_generators}, {"max_joints", l.max_joints},
          {"max_facets", l.max_facets},         {"max_number_work", l.max_number_work}};
}

std::string to_string(const Shard& s) { return std::to_string(s.k) + "/" + std::to_string(s.n); }

json to_json(const ShardHeader& h) {
  json j;
  j["format"] = "wrenchcert-shard";
  j["format_version"] = 1;
  j["kind"] = h.kind;
  j["tool_version"] = h.tool_version;
  j["input"] = {{"name", h.input_name},
                {"hash", {{"algorithm", "fnv1a-64"}, {"hex", h.input_hash}, {"bytes", h.input_bytes}}},
                {"items", h.items}};
  j["shard"] = {{"k", h.shard.k}, {"n", h.shard.n}};
  j["covers"] = {{"rule", "index mod n = k"}, {"first", h.shard.k}, {"step", h.shard.n}, {"count", h.shard.count(h.items)}};
  j["options"] = h.options;
  return j;
}

namespace {

const json& field(const json& j, const std::string& key, const std::string& file, const std::string& at) {
  if (!j.is_object() || !j.contains(key)) throw InputError(file, at + "/" + key, "required field is missing (not a wrenchcert shard file?)");
  return j.at(key);
}

std::string text_field(const json& j, const std::string& key, const std::string& file, const std::string& at) {
  const json& v = field(j, key, file, at);
  if (!v.is_string()) throw InputError(file, at + "/" + key, "expected a string");
  return v.get<std::string>();
}

std::uint64_t count_field(const json& j, const std::string& key, const std::string& file, const std::string& at) {
  const json& v = field(j, key, file, at);
  if (!v.is_number_unsigned() && !(v.is_number_integer() && v.get<long long>() >= 0))
    throw InputError(file, at + "/" + key, "expected an integer >= 0");
  return v.get<std::uint64_t>();
}

}  // namespace

ShardHeader read_shard_header(const json& j, const std::string& file) {
  if (!j.is_object() || !j.contains("format") || j["format"] != "wrenchcert-shard")
    throw InputError(file, "/format", "a wrenchcert shard file (\"format\": \"wrenchcert-shard\")");
  if (j.value("format_version", json()) != 1) throw InputError(file, "/format_version", "format_version 1");
  ShardHeader h;
  h.kind = text_field(j, "kind", file, "");
  h.tool_version = text_field(j, "tool_version", file, "");
  const json& in = field(j, "input", file, "");
  h.input_name = text_field(in, "name", file, "/input");
  const json& hash = field(in, "hash", file, "/input");
  h.input_hash = text_field(hash, "hex", file, "/input/hash");
  h.input_bytes = count_field(hash, "bytes", file, "/input/hash");
  h.items = count_field(in, "items", file, "/input");
  const json& sh = field(j, "shard", file, "");
  h.shard.k = count_field(sh, "k", file, "/shard");
  h.shard.n = count_field(sh, "n", file, "/shard");
  if (h.shard.n == 0 || h.shard.k >= h.shard.n) throw InputError(file, "/shard", "0 <= k < n");
  const json& cov = field(j, "covers", file, "");
  if (count_field(cov, "first", file, "/covers") != h.shard.k || count_field(cov, "step", file, "/covers") != h.shard.n ||
      count_field(cov, "count", file, "/covers") != h.shard.count(h.items))
    throw InputError(file, "/covers", "the items index mod n = k of the input's items (first k, step n)");
  h.options = field(j, "options", file, "");
  return h;
}

std::vector<std::size_t> check_shard_set(const std::vector<ShardHeader>& headers, const std::vector<std::string>& files) {
  if (headers.empty()) throw InputError("merge", "", "at least one shard file");
  const ShardHeader& a = headers[0];
  for (std::size_t i = 1; i < headers.size(); ++i) {
    const ShardHeader& b = headers[i];
    auto foreign = [&](const std::string& what) {
      throw InputError(files[i], "", "is not a shard of the same run as " + files[0] + ": " + what);
    };
    if (b.kind != a.kind) foreign("it is a " + b.kind + " shard, " + files[0] + " a " + a.kind + " shard");
    if (b.input_hash != a.input_hash || b.input_bytes != a.input_bytes || b.items != a.items)
      foreign("it belongs to another input (input hash " + b.input_hash + ", " + std::to_string(b.input_bytes) +
              " bytes, " + std::to_string(b.items) + " items; " + files[0] + ": " + a.input_hash + ", " +
              std::to_string(a.input_bytes) + " bytes, " + std::to_string(a.items) + " items)");
    if (b.input_name != a.input_name)
      foreign("it read its input as " + b.input_name + ", " + files[0] + " as " + a.input_name);
    if (b.tool_version != a.tool_version)
      foreign("written by wrenchcert " + b.tool_version + ", " + files[0] + " by " + a.tool_version);
    if (b.options != a.options) foreign("run with other options (" + b.options.dump() + " vs " + a.options.dump() + ")");
    if (b.shard.n != a.shard.n)
      foreign("it is shard " + to_string(b.shard) + ", " + files[0] + " is shard " + to_string(a.shard));
  }
  const std::uint64_t n = a.shard.n;
  std::vector<std::size_t> by_k(static_cast<std::size_t>(n), files.size());
  for (std::size_t i = 0; i < headers.size(); ++i) {
    std::size_t& slot = by_k[static_cast<std::size_t>(headers[i].shard.k)];
    if (slot != files.size())
      throw InputError(files[i], "", "shard " + to_string(headers[i].shard) + " is given twice: " + files[slot] + " and " + files[i]);
    slot = i;
  }
  std::string missing;
  std::size_t count = 0;
  for (std::uint64_t k = 0; k < n; ++k)
    if (by_k[static_cast<std::size_t>(k)] == files.size()) {
      if (count < 20) missing += (missing.empty() ? "" : ", ") + to_string(Shard{k, n});
      ++count;
    }
  if (count > 0)
    throw InputError(files[0], "", (count == 1 ? "shard " + missing + " is missing" : std::to_string(count) + " shards are missing: " + missing + (count > 20 ? ", ..." : "")) +
                                       " (every K of 0 .. " + std::to_string(n - 1) + " is needed once)");
  return by_k;
}

}  // namespace wrenchcert
