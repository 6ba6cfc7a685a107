// The one place where wrenchcert touches files (docs/robustness.md#outputs):
// bounded reads of inputs (a path or "-" for standard input), atomic checked
// writes of outputs, and the output plan that every command validates before
// it computes anything.  POSIX only.
#pragma once

#include <sys/types.h>

#include <cstddef>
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
