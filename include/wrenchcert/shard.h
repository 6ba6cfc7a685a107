// Deterministic sharding of batch, certify and sweep runs
// (docs/scale-out.md#sharding).
//
// The items of a run (the non-blank lines of a JSONL corpus, certify's case
// arguments, a sweep's grid points, then its boundary cells) are numbered
// 0, 1, 2, ... in input order; shard K of N takes the items whose index i
// has i mod N = K.  The subset depends on nothing but (i, K, N): not on
// timing, thread counts or the machine.  A shard run writes a shard file
// whose header (ShardHeader) says which run it belongs to and exactly which
// items it covers; `merge` checks a set of them (check_shard_set) before it
// writes the bytes one unsharded run would have written.
#pragma once

#include "wrenchcert/input_limits.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace wrenchcert {

/// Shard k of n (0 <= k < n); the default is the whole input.
struct Shard {
  std::uint64_t k = 0, n = 1;
  bool takes(std::uint64_t index) const { return index % n == k; }
  /// How many of the items 0 .. total-1 this shard takes.
  std::uint64_t count(std::uint64_t total) const { return total > k ? (total - k + n - 1) / n : 0; }
  bool operator==(const Shard& o) const { return k == o.k && n == o.n; }
};

/// The largest N accepted (a cluster of 10^6 tasks is far beyond any use).
inline constexpr std::uint64_t kMaxShards = 1000000;

/// Parse "K/N" (decimal integers, 0 <= K < N <= kMaxShards).  On failure
/// returns nullopt and says why in `why`.
std::optional<Shard> parse_shard(const std::string& text, std::string* why = nullptr);
/// "K/N".
std::string to_string(const Shard& s);

/// The common header of every shard file: which run it belongs to and which
/// items it covers.
struct ShardHeader {
  std::string kind;          ///< "batch", "certify", "sweep-grid" or "sweep-refine"
  std::string tool_version;  ///< version() of the writer
  std::string input_name;    ///< the input as named on the command line (a path, "<stdin>")
  std::string input_hash;    ///< fnv1a-64 hex of the input's bytes (docs/scale-out.md#shard-files)
  std::uint64_t input_bytes = 0;
  std::uint64_t items = 0;   ///< items of the whole input (all shards together)
  Shard shard;
  /// Everything else the results depend on (limits, digits, refine width,
  /// the grid map's hash); shards of one run have equal options.
  nlohmann::json options = nlohmann::json::object();
};

/// The limits as a JSON object (max_file_bytes, ...), for ShardHeader::options.
nlohmann::json limits_json(const InputLimits& limits);

/// {"format": "wrenchcert-shard", "format_version": 1, "kind", "tool_version",
///  "input": {"name", "hash": {"algorithm", "hex", "bytes"}, "items"},
///  "shard": {"k", "n"}, "covers": {"rule", "first", "step", "count"},
///  "options"}.
nlohmann::json to_json(const ShardHeader& h);
/// Reads what to_json wrote; InputError(file, pointer, expected) otherwise
/// (also when "covers" disagrees with items, k and n).
ShardHeader read_shard_header(const nlohmann::json& j, const std::string& file);

/// Check that `headers` (of the files `files`, same order) are the N shards
/// of one run: same kind, tool version, input (name, hash, bytes, items),
/// options and N, and each K in 0 .. N-1 exactly once.  Throws InputError
/// naming the foreign file, the duplicated shard (with both files) or every
/// missing shard.  Returns, for each K, the position of its file in `files`.
std::vector<std::size_t> check_shard_set(const std::vector<ShardHeader>& headers,
                                         const std::vector<std::string>& files);

}  // namespace wrenchcert
