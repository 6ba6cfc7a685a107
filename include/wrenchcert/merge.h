// `wrenchcert merge`: the shards of one batch or certify run put together
// into the bytes the unsharded run writes (docs/scale-out.md#merge).  The
// sweep merges are in sweep_shard.h.
//
// Every merge first checks the set (check_shard_set: same input, options,
// version and N, each K once; the missing, duplicated or foreign shard is
// named) and then every shard's lines against the items they must be, so a
// wrong set never produces output.
#pragma once

#include "wrenchcert/shard.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace wrenchcert {

/// The header line of the shard file at `path`; InputError when the file
/// cannot be read or its first line is not a shard header.
ShardHeader read_shard_file_header(const std::string& path);

struct MergeSummary {
  std::uint64_t items = 0;     ///< result lines / reference files (with bad cases)
  std::uint64_t bad = 0;       ///< error lines for bad input
  std::uint64_t internal = 0;  ///< error lines for internal errors (batch)
};

/// Batch shards: the result lines of item 0, 1, 2, ... (from shard i mod N)
/// to `output` ("-": standard output; a file is written through
/// OUTPUT.partial and renamed at the end).  Streams: memory is bounded by
/// one line per shard.
MergeSummary merge_batch(const std::vector<std::string>& files, const std::string& output);

/// Certify shards: DIR/<stem>.reference.json for every case that was
/// certified, in item order, each written atomically (`on_written` gets its
/// path); `on_bad` gets the message of every bad case.
MergeSummary merge_certify(const std::vector<std::string>& files, const std::string& out_dir,
                           const std::function<void(const std::string&)>& on_written,
                           const std::function<void(const std::string&)>& on_bad);

}  // namespace wrenchcert
