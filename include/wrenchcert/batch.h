// Streaming analysis of a JSONL corpus (docs/scale-out.md#batch).
//
// Input: one case per line, either a case object, {"id": ..., "case": {...}}
// or {"id": ..., "path": "..."} (a path relative to the JSONL file's
// directory).  Blank lines (only spaces, tabs, '\r') are skipped but
// counted for line numbers; the items are the other lines, numbered 0, 1,
// ... (the index sharding uses).  Output: one result line per item, in
// input order,
//
//   {"id":ID,"case_hash":H,"analysis":A}     or
//   {"id":ID,"case_hash":H,"error":{"line":L,"message":M,"pointer":P}}
//
// where ID is the given id (a string or an integer) or the 1-based line
// number, H the fnv1a-64 hex of the case's canonical text (case_hash_text)
// or null when the case could not be read, A exactly the object
// `wrenchcert analyze --json` prints for the case (on one line).
#pragma once

#include "wrenchcert/measures.h"

#include "wrenchcert/input_limits.h"
#include "wrenchcert/shard.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace wrenchcert {

/// What the results of a batch depend on besides the lines.
struct BatchContext {
  std::string input_name;  ///< the JSONL's name; an inline case's source is "<input_name>:<line>"
  std::string base_dir;    ///< "path" items are relative to it (the JSONL's directory; "." for stdin)
  InputLimits limits;      ///< parse_case's limits; also analyze's max_generators
  int digits = 17;         ///< significant digits of decimals (analyze --digits)
  Measures measures;       ///< what each analysis computes (analyze --measures; default all)
};

/// One item made ready for analysis: its id and case hash (cheap: the line
/// is parsed, a path's file read, nothing analysed).
struct BatchItem {
  std::uint64_t line = 0;
  std::string id_json;                 ///< the id as JSON text
  std::optional<std::string> case_hash;  ///< fnv1a-64 hex; nullopt if the case could not be read
  std::string source;                  ///< Model::source of the case
  std::string case_text;               ///< the canonical text (parse_case reads it)
  std::string pointer_prefix;          ///< "/case" for a wrapped inline case: errors point into the line
  std::optional<std::string> error;    ///< a finished error line, when the line or the file is bad
  /// The start of its result line, `{"id":ID,"case_hash":H,` (a previous
  /// line of the same item starts so).
  std::string result_prefix() const;
};

/// The canonical text of a case: its JSON value as read exactly
/// (parse_json_exact: integers that fit 64 bits stay integers, every other
/// number becomes the string of its source text), written by
/// nlohmann::json::dump() without indentation: keys sorted by their bytes,
/// no whitespace, strings in UTF-8 with only '"', '\\' and control
/// characters escaped.  The case hash is fnv1a64_hex of these bytes.
std::string canonical_case_text(const std::string& json_text, const std::string& source);

/// Parse one non-blank line (1-based `line`); never throws InputError (a bad
/// line gives an item with `error` set).
BatchItem prepare_batch_item(const std::string& text, std::uint64_t line, const BatchContext& context);

/// The result line of an item (no newline): the analysis, or the error as
/// its line.  A case that is invalid is an error line; an internal error
/// (a bug) is an error line whose message starts "internal error".  Never
/// throws.  `internal` is set for the latter.
std::string batch_result_line(const BatchItem& item, const BatchContext& context, bool* internal = nullptr);

struct BatchProgress {
  std::uint64_t done = 0;         ///< result lines written
  std::uint64_t reused = 0;       ///< of them taken from a previous run (resume)
  std::uint64_t bytes_read = 0, bytes_total = 0;  ///< bytes_total 0: unknown (a pipe)
};

struct BatchOptions {
  int jobs = 0;                   ///< worker threads; 0: hardware concurrency
  std::size_t window = 0;         ///< lines in flight; 0: 4 per thread, at least 16
  Shard shard;                    ///< the items taken
  bool shard_file = false;        ///< write a shard file (header line + the shard's result lines)
  bool resume = false;            ///< reuse a previous run's lines (docs/scale-out.md#resume)
  /// Called on the calling thread after each result line (at most every
  /// few milliseconds' worth of lines; never affects results).
  std::function<void(const BatchProgress&)> progress;
};

struct BatchSummary {
  std::uint64_t lines = 0;     ///< lines read, blank ones included
  std::uint64_t items = 0;     ///< non-blank lines (the whole input's items)
  std::uint64_t written = 0;   ///< result lines written (the shard's items)
  std::uint64_t bad = 0;       ///< error lines for bad input
  std::uint64_t internal = 0;  ///< error lines for internal errors
  std::uint64_t reused = 0;    ///< lines reused by resume
  std::string input_hash;      ///< fnv1a-64 hex of every byte read
  std::uint64_t input_bytes = 0;
};

/// The journal header line of a batch run, and the shard file's header
/// (read_shard_header reads it) once the input is read.
std::string batch_journal_header(const BatchContext& context, const BatchOptions& options);
nlohmann::json batch_shard_options(const BatchContext& context);

/// Run a batch: read `input` (a path, "-": standard input) to its end, write the result lines to
/// `output` ("-": standard output, written as they come; otherwise through
/// the journal OUTPUT.partial and one rename at the end).  Memory is bounded
/// by the window, whatever the input's length.  Throws OutputError; a read
/// failure of the input itself is an InputError (nothing is put in place).
BatchSummary run_batch(const std::string& input, const std::string& output, const BatchContext& context,
                       const BatchOptions& options);

}  // namespace wrenchcert
