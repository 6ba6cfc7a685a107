// The resumable output of a run over many items (batch, certify shards;
// docs/scale-out.md#resume).
//
// Result lines (one per item, in item order) are appended to a journal,
// OUTPUT.partial, whose first line identifies the run; the final OUTPUT
// appears only at the end, by one atomic rename (write_file_atomic's
// temporary file), holding a final header line (or none) and the journal's
// result lines.  A killed run therefore leaves the old OUTPUT (or none) and
// a journal of complete lines (plus perhaps one cut-off last line).
//
// With resume, the next run with the same journal header reuses, item by
// item in order, the journal's result lines while `matches` accepts them
// (the longest such prefix; the rest of the journal is cut off), and then
// the lines of an existing OUTPUT at the same item positions that `matches`
// accepts.  Nothing else is trusted: a line is reused only if it is
// complete JSON and `matches` (same id and case hash) says so.
#pragma once

#include "core/io.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace wrenchcert::internal {

class Journal {
 public:
  /// `header`: the journal's first line (no newline), equal for runs whose
  /// results may be reused.  `old_output_header`: for an existing OUTPUT,
  /// whether its first line is a header that allows reuse (a shard file); an
  /// empty function means OUTPUT has no header line (its line p is item p).
  Journal(std::string output, std::string header, bool resume,
          std::function<bool(const std::string&)> old_output_header = {});
  ~Journal();

  /// The journal's path (OUTPUT.partial), for the output plan.
  static std::string journal_path(const std::string& output) { return output + ".partial"; }

  /// Call once per item, in item order: the reusable result line of this
  /// item, if a previous run left one that `matches` accepts.
  std::optional<std::string> reuse(const std::function<bool(const std::string&)>& matches);
  /// The result line of the next item (in item order; no newline).
  void write(const std::string& line);
  /// Put OUTPUT in place: `final_header` (a line with its newline, or "")
  /// followed by the result lines.
  void finish(const std::string& final_header);
  std::uint64_t reused() const { return reused_; }

 private:
  void open_work();
  std::string output_, header_;
  std::unique_ptr<LineReader> journal_, old_;
  std::unique_ptr<WorkFile> work_;
  std::uint64_t keep_ = 0;       // bytes of the journal kept (header + matched prefix)
  std::uint64_t prefix_ = 0;     // items whose lines are in the journal already
  std::uint64_t position_ = 0;   // items offered to reuse() so far
  std::uint64_t written_ = 0;    // items passed to write() so far
  std::uint64_t reused_ = 0;
};

}  // namespace wrenchcert::internal
