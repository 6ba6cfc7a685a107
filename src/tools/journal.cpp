#include "tools/journal.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>

namespace wrenchcert::internal {

namespace {

// Result lines are our own output: bounded only to keep a damaged file from
// exhausting memory.
constexpr std::size_t kMaxResultLine = std::size_t(1) << 28;

bool regular_file(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

// A complete line of valid JSON (a killed run may leave a cut-off last line).
bool complete(const LineReader::Line& l) { return l.newline && !l.too_long && nlohmann::json::accept(l.text); }

}  // namespace

Journal::Journal(std::string output, std::string header, bool resume,
                 std::function<bool(const std::string&)> old_output_header)
    : output_(std::move(output)), header_(std::move(header)) {
  if (!resume) return;
  const std::string jpath = journal_path(output_);
  if (regular_file(jpath)) {
    journal_ = std::make_unique<LineReader>(jpath, kMaxResultLine);
    LineReader::Line l;
    if (journal_->next(l) && l.newline && l.text == header_) keep_ = l.end;
    else journal_.reset();  // another run's journal: started afresh
  }
  if (regular_file(output_)) {
    old_ = std::make_unique<LineReader>(output_, kMaxResultLine);
    if (old_output_header) {
      LineReader::Line l;
      if (!old_->next(l) || !l.newline || !old_output_header(l.text)) old_.reset();
    }
  }
}

Journal::~Journal() = default;

void Journal::open_work() {
  journal_.reset();
  work_ = std::make_unique<WorkFile>(output_, journal_path(output_), keep_);
  if (keep_ == 0) work_->append(header_ + "\n");
}

std::optional<std::string> Journal::reuse(const std::function<bool(const std::string&)>& matches) {
  const std::uint64_t p = position_++;
  std::optional<std::string> found;
  if (journal_ && prefix_ == p) {
    LineReader::Line l;
    if (journal_->next(l) && complete(l) && matches(l.text)) {
      ++prefix_;
      keep_ = l.end;
      found = std::move(l.text);
    } else {
      journal_.reset();  // the matched prefix ends here; open_work cuts the rest off
    }
  }
  // The old output is read in step with the items, whatever the journal gave.
  if (old_) {
    LineReader::Line l;
    if (!old_->next(l)) old_.reset();
    else if (!found && complete(l) && matches(l.text)) found = std::move(l.text);
  }
  if (found) ++reused_;
  return found;
}

void Journal::write(const std::string& line) {
  if (written_ < prefix_) {  // reused from the journal: it is there already
    ++written_;
    return;
  }
  if (!work_) open_work();
  work_->append(line);
  work_->append("\n");
  work_->flush();  // a killed run keeps every complete line
  ++written_;
}

void Journal::finish(const std::string& final_header) {
  old_.reset();
  if (!work_) open_work();
  work_->commit(final_header, header_.size() + 1);
  work_.reset();
}

}  // namespace wrenchcert::internal
