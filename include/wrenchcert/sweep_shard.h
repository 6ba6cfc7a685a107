// A sweep in two sharded passes (docs/scale-out.md#sweeps):
//
//  1. the grid pass: shard K of N analyses the grid points whose row-major
//     index i (i0 * steps1 + i1) has i mod N = K; `merge` of the N grid
//     shards gives the grid map, the same bytes as the grid pass run as
//     shard 0/1;
//  2. the refine pass over that grid map: its boundary cells (cells with a
//     neighbouring pair of different verdicts, docs/sweep.md#exact-boundaries)
//     are numbered 0, 1, ... in row-major order, and shard K of N bisects
//     every boundary of the cells numbered j with j mod N = K.
//
// `merge` of the grid map and the N refine shards gives a SweepResult
// equal to run_sweep's, so PREFIX.json, PREFIX.csv and the pictures are the
// bytes one `sweep` run writes.  Both shard files are JSONL: the ShardHeader
// line, then one line per point ({"index", "sample"}) or per boundary
// ({"cell_index", "cell", "axis", "kind", "lo", "hi", "lo_sample",
// "hi_sample", "analyses"}); samples hold every field of SweepSample
// exactly (rational strings, verdict and basis names).
#pragma once

#include "wrenchcert/shard.h"
#include "wrenchcert/sweep.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace wrenchcert {

/// A shard file's name and bytes.
struct ShardText {
  std::string name, text;
};

/// The grid pass of shard `shard`: the grid shard file's bytes.  `spec`
/// was parsed from `spec_file.text`.  Throws InputError as run_sweep does.
std::string sweep_grid_shard(const SweepSpec& spec, const ShardText& spec_file, const Shard& shard,
                             const SweepOptions& options = {});

/// The refine pass of shard `shard` over the grid map `grid` (a merged grid
/// file, or the grid pass run as 0/1).  Throws InputError when `grid` is not
/// the complete grid map of this spec computed with the same limits.
std::string sweep_refine_shard(const SweepSpec& spec, const ShardText& spec_file, const ShardText& grid,
                               const Shard& shard, const SweepOptions& options = {});

/// A SweepSample as exact JSON and back (InputError naming `file` and
/// `where` on anything malformed).
nlohmann::json sample_to_json(const SweepSample& s);
SweepSample sample_from_json(const nlohmann::json& j, const std::string& file, const std::string& where);

/// The first line of a shard file as its header (InputError if it is not one).
ShardHeader read_shard_text_header(const ShardText& file);

/// merge of grid shards: the grid map's bytes.  merge of a grid map and
/// its refine shards: the sweep's result.  Both check the set first
/// (check_shard_set) and every line against the item it must be.
std::string merge_sweep_grid(const std::vector<ShardText>& shards);
SweepResult merge_sweep(const ShardText& grid, const std::vector<ShardText>& refine_shards);

}  // namespace wrenchcert
