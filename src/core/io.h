// The one place where wrenchcert touches files (docs/robustness.md#outputs):
// bounded reads of inputs (a path or "-" for standard input), atomic checked
// writes of outputs, and the output plan that every command validates before
// it computes anything.  POSIX only.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace wrenchcert::internal {

/// The name standard input goes by in messages and in Model::source.
inline constexpr const char* kStdinName = "<stdin>";

/// Which file was read: (st_dev, st_ino) of the open descriptor, so that
/// symlinks, hard links and different spellings of one path compare equal.
struct FileIdentity {
  dev_t device = 0;
  ino_t inode = 0;
  bool operator==(const FileIdentity& o) const { return device == o.device && inode == o.inode; }
  bool operator!=(const FileIdentity& o) const { return !(*this == o); }
};

struct InputBytes {
  std::string bytes;
  FileIdentity identity;
  std::string name;  ///< the path as given, or kStdinName for "-"
};

/// Read all of `path` ("-": standard input) if it has at most `max_bytes`
/// bytes.  Regular files, FIFOs (pipes, <(...)), character devices and
/// /dev/fd/N all work; from a non-regular input at most max_bytes + 1 bytes
/// are read.  Throws InputError(name, "", reason): "does not exist", "is a
/// directory", the operating system's reason, or "larger than N bytes
/// (<limit_option>)".
InputBytes read_input(const std::string& path, std::size_t max_bytes,
                      const std::string& limit_option = "--max-file-bytes");

/// Replace `path` by `bytes` atomically: a temporary file in the target's
/// directory is written, fsync'ed and closed (every return checked), then
/// renamed over the target, so a reader sees the old file or the new one,
/// never a prefix.  The target's mode is kept; a new file gets
/// 0666 & ~umask.  A symlink is followed (its target is replaced).  An
/// existing non-regular target (a character device such as /dev/null, a
/// FIFO) is written in place instead, as no rename could replace it.  On
/// failure the temporary file is removed and OutputError(path, strerror) is
/// thrown; the old target is untouched.
void write_file_atomic(const std::string& path, std::string_view bytes);

/// The lines of a file or of standard input, read in bounded pieces, for
/// inputs far larger than memory (`batch`'s JSONL corpora,
/// docs/scale-out.md).  Memory is bounded by max_line_bytes plus a 64 KiB
/// buffer, whatever the size of the input.
class LineReader {
 public:
  struct Line {
    std::string text;           ///< without its '\n' (a '\r' before it is kept); empty when too_long
    std::uint64_t number = 0;   ///< 1-based line number
    std::uint64_t length = 0;   ///< bytes of the line without its '\n'
    std::uint64_t end = 0;      ///< byte offset just after the line (and its '\n')
    bool too_long = false;      ///< longer than max_line_bytes: the text was skipped, not kept
    bool newline = false;       ///< ended by '\n' (false only for a last line without one)
  };
  /// Opens `path` ("-": standard input, named kStdinName).  Throws
  /// InputError(name, "", reason) as read_input does.
  LineReader(const std::string& path, std::size_t max_line_bytes);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  /// The next line; false at the end of the input.  Throws InputError when
  /// reading fails.
  bool next(Line& line);
  /// Called with every byte read, in order (e.g. to hash the whole input).
  std::function<void(std::string_view)> on_bytes;
  const std::string& name() const { return name_; }
  const FileIdentity& identity() const { return identity_; }
  /// The size of a regular file (0 for a pipe or a device), and the bytes
  /// read so far: enough for a progress bar.
  std::uint64_t size() const { return size_; }
  std::uint64_t consumed() const { return consumed_; }

 private:
  bool fill();
  int fd_ = -1;
  bool own_fd_ = false, eof_ = false;
  std::size_t max_line_;
  std::string name_, buffer_;
  std::size_t pos_ = 0;
  std::uint64_t size_ = 0, consumed_ = 0, line_number_ = 0;
  FileIdentity identity_;
};

/// An output written in pieces, put in place atomically at the end: the
/// pieces go to `work_path` (a journal that outlives a killed process, so a
/// rerun can resume from it, docs/scale-out.md#resume); commit() writes
/// `header` followed by the work file's bytes after its first `skip` bytes
/// to a temporary file, fsyncs it, renames it over `path` (as
/// write_file_atomic does) and removes the work file.  Until commit() the
/// final `path` is untouched.
class WorkFile {
 public:
  /// Opens `work_path` keeping its first `keep` bytes (the rest is cut off;
  /// keep = 0 starts an empty file).  Throws OutputError.
  WorkFile(std::string path, std::string work_path, std::uint64_t keep = 0);
  ~WorkFile();
  WorkFile(const WorkFile&) = delete;
  WorkFile& operator=(const WorkFile&) = delete;
  /// Buffered; flush() hands the buffer to the operating system (no fsync),
  /// so complete lines survive a killed process.  Throw OutputError.
  void append(std::string_view bytes);
  void flush();
  void commit(std::string_view header, std::uint64_t skip);
  /// Close and remove the work file (a failed run that is not resumable).
  void discard();
  const std::string& work_path() const { return work_path_; }

 private:
  std::string path_, work_path_, buffer_;
  int fd_ = -1;
};

/// Write `bytes` to standard output and flush, checked: OutputError
/// ("standard output", strerror) on failure.  std::cout is flushed first so
/// the order of earlier output is kept.
void write_stdout(std::string_view bytes);

/// Flush std::cout, checked as write_stdout.  main() calls it last.
void flush_stdout();

/// SIGXFSZ (ulimit -f) kills by default; ignored, write() fails with EFBIG
/// instead and the failure is reported.  Idempotent.
void ignore_sigxfsz();

/// The outputs of one run, registered before any computing and validated
/// together (UsageError, exit 64):
///  * an output whose directory does not exist or is not writable, or that
///    is a directory;
///  * two outputs naming the same file;
///  * an output that is the same file as an input of the run (compared by
///    FileIdentity, so symlinks, hard links and "./c.json" vs "c.json" are
///    caught; an output that does not exist yet cannot be an input).
class OutputPlan {
 public:
  /// An input that was read (its identity as read_input returned it).
  void add_input(const InputBytes& input);
  /// An input by path, identified by stat() now (for inputs that are read
  /// later, e.g. the cases a fixtures file names).  A path that cannot be
  /// stat'ed is skipped: reading it later reports the problem.
  void add_input_path(const std::string& path);
  /// An output file; `option` names it in messages ("--certificate").
  void add_output(const std::string& option, const std::string& path);
  /// A directory outputs go into; validate() creates it (and its parents)
  /// when missing.
  void add_output_directory(const std::string& option, const std::string& path);
  /// Throws UsageError on the first problem; creates missing output
  /// directories first.
  void validate() const;

 private:
  struct Output {
    std::string option, path;
  };
  std::vector<std::pair<std::string, FileIdentity>> inputs_;
  std::vector<Output> outputs_, directories_;
};

/// Standard input can be read once: UsageError if "-" appears more than
/// once among `paths`.  Call before reading any of them.
void refuse_stdin_twice(const std::vector<std::string>& paths);

}  // namespace wrenchcert::internal
