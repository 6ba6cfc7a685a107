// `certify` at scale (docs/crosscheck.md#reference-files,
// docs/scale-out.md#certify): the reference file of a case, whether an
// existing one is current (resume), and a sharded run that writes a shard
// file instead of the reference files (wrenchcert merge writes those).
#pragma once

#include "wrenchcert/analyze.h"
#include "wrenchcert/case_io.h"
#include "wrenchcert/shard.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace wrenchcert {

/// The bytes of DIR/<stem>.reference.json for a case read from its file
/// (model.source_text are the file's bytes): reference_json(...) written
/// with two-space indentation and a final newline.  Throws InputError
/// (validate) as analyze does.
std::string reference_text(const Model& model, const AnalyzeOptions& options = {});

/// The file stem certify names a case's reference after ("stdin" for "-").
std::string certify_stem(const std::string& case_argument);

/// Whether the reference file at `path` exists and was written by this
/// version of wrenchcert for exactly `case_bytes` (format, tool_version,
/// case_hash hex and byte count equal).  A missing or unreadable file, or
/// one that is not JSON, is not current.
bool reference_is_current(const std::string& path, const std::string& case_bytes);

/// The input hash of a certify run (its items are its case arguments):
/// fnv1a-64 over each argument followed by '\n'; `bytes` gets their length.
std::string certify_input_hash(const std::vector<std::string>& cases, std::uint64_t* bytes = nullptr);

struct CertifyShardOptions {
  Shard shard;
  bool resume = false;
  InputLimits limits;
};

struct CertifySummary {
  std::uint64_t written = 0;  ///< references computed or reused
  std::uint64_t bad = 0;      ///< cases that could not be read or are invalid
  std::uint64_t reused = 0;   ///< lines reused by resume
};

/// Certify the cases of `shard` among `cases` into the shard file `output`
/// (JSONL: the ShardHeader, then per case of the shard, in order,
/// {"index", "case", "case_hash": {"hex", "bytes"} | null, "reference": {...}}
/// or {..., "error": {"message", "pointer"}}), through the journal
/// OUTPUT.partial (resumable as batch's).  `on_bad` gets the message of
/// each bad case.  Throws OutputError.
CertifySummary run_certify_shard(const std::vector<std::string>& cases, const std::string& output,
                                 const CertifyShardOptions& options,
                                 const std::function<void(const std::string&)>& on_bad = {});

}  // namespace wrenchcert
