#include "core/io.h"

#include "wrenchcert/error.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <utility>

namespace wrenchcert::internal {

namespace fs = std::filesystem;

namespace {

std::string os_reason(int err) { return std::strerror(err); }

// Closes a descriptor on scope exit unless released (errors of a close on an
// error path do not matter: the operation has failed already).
struct Fd {
  int fd = -1;
  explicit Fd(int f) : fd(f) {}
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int release() { return std::exchange(fd, -1); }
};

[[noreturn]] void read_failed(const std::string& name, int err) {
  if (err == ENOENT) throw InputError(name, "", "does not exist");
  if (err == EISDIR) throw InputError(name, "", "is a directory");
  throw InputError(name, "", "cannot be read: " + os_reason(err));
}

// write(2) until done; false with errno set on failure.
bool write_all(int fd, std::string_view bytes) {
  while (!bytes.empty()) {
    ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

mode_t current_umask() {
  // umask can only be read by setting it; the two calls are back to back and
  // outputs are written after the worker threads of a run have finished.
  mode_t u = ::umask(0);
  ::umask(u);
  return u;
}

std::string parent_directory(const std::string& path) {
  fs::path p = fs::path(path).parent_path();
  return p.empty() ? std::string(".") : p.string();
}

}  // namespace

void ignore_sigxfsz() {
  // A write beyond `ulimit -f` then fails with EFBIG, which is reported
  // (and the temporary file removed) instead of killing the process.
  static const bool done = [] {
    std::signal(SIGXFSZ, SIG_IGN);
    return true;
  }();
  (void)done;
}

InputBytes read_input(const std::string& path, std::size_t max_bytes, const std::string& limit_option) {
  InputBytes in;
  const bool from_stdin = path == "-";
  in.name = from_stdin ? kStdinName : path;
  int raw = STDIN_FILENO;
  if (!from_stdin) {
    do raw = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
    while (raw < 0 && errno == EINTR);
    if (raw < 0) read_failed(in.name, errno);
  }
  Fd fd(from_stdin ? -1 : raw);  // standard input is not ours to close
  struct stat st;
  if (::fstat(raw, &st) != 0) read_failed(in.name, errno);
  if (S_ISDIR(st.st_mode)) read_failed(in.name, EISDIR);
  in.identity = {st.st_dev, st.st_ino};
  const std::string too_large =
      "larger than " + std::to_string(max_bytes) + " bytes (" + limit_option + ")";
  if (S_ISREG(st.st_mode)) {
    if (static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw InputError(in.name, "", "file is " + too_large);
    in.bytes.reserve(static_cast<std::size_t>(st.st_size));
  }
  // Read to the end, but never more than max_bytes + 1 bytes: a pipe or a
  // device may be endless, and a regular file may grow while it is read.
  char buf[1 << 16];
  for (;;) {
    std::size_t room = max_bytes - in.bytes.size();  // in.bytes.size() <= max_bytes here
    std::size_t want = room >= sizeof buf ? sizeof buf : room + 1;
    ssize_t n = ::read(raw, buf, want);
    if (n < 0) {
      if (errno == EINTR) continue;
      read_failed(in.name, errno);
    }
    if (n == 0) break;
    if (static_cast<std::size_t>(n) > room) throw InputError(in.name, "", "input is " + too_large);
    in.bytes.append(buf, static_cast<std::size_t>(n));
  }
  return in;
}

namespace {

// Replace `path` atomically by what `write_content(fd)` writes (false with
// errno set on failure): a temporary file in the target's directory,
// fsync'ed, closed and renamed (docs/robustness.md#outputs).
void replace_atomically(const std::string& path, const std::function<bool(int)>& write_content) {
  ignore_sigxfsz();
  std::string target = path;
  struct stat st;
  const bool exists = ::stat(path.c_str(), &st) == 0;
  if (exists && S_ISDIR(st.st_mode)) throw OutputError(path, os_reason(EISDIR));
  if (exists && !S_ISREG(st.st_mode)) {
    // An existing non-regular target (a device, a FIFO): written in place.
    int raw = ::open(path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
    if (raw < 0) throw OutputError(path, os_reason(errno));
    Fd fd(raw);
    if (!write_content(fd.fd)) throw OutputError(path, os_reason(errno));
    if (::close(fd.release()) != 0) throw OutputError(path, os_reason(errno));
    return;
  }
  if (exists) {
    // Replace the file a symlink points to, not the link itself, as a plain
    // open() would.
    std::unique_ptr<char, decltype(&std::free)> real(::realpath(path.c_str(), nullptr), &std::free);
    if (!real) throw OutputError(path, os_reason(errno));
    target = real.get();
  }
  const fs::path tp(target);
  std::string tmp = (fs::path(parent_directory(target)) / ("." + tp.filename().string() + ".tmp-XXXXXX")).string();
  int raw = ::mkstemp(tmp.data());
  if (raw < 0) throw OutputError(path, os_reason(errno));
  Fd fd(raw);
  auto fail = [&](int err) {
    if (fd.fd >= 0) ::close(fd.release());
    ::unlink(tmp.c_str());
    throw OutputError(path, os_reason(err));
  };
  // mkstemp makes the file 0600; give it the mode the target has or a plain
  // open(O_CREAT, 0666) would have given it.
  const mode_t mode = exists ? (st.st_mode & 0777) : (0666 & ~current_umask());
  if (::fchmod(fd.fd, mode) != 0) fail(errno);
  if (!write_content(fd.fd)) fail(errno);
  if (::fsync(fd.fd) != 0) fail(errno);
  if (::close(fd.release()) != 0) fail(errno);
  if (::rename(tmp.c_str(), target.c_str()) != 0) fail(errno);
  // Make the rename itself durable.  Best effort: the new file is in place
  // whatever this returns, and some file systems refuse fsync on directories.
  int dir = ::open(parent_directory(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    (void)::fsync(dir);
    ::close(dir);
  }
}

}  // namespace

void write_file_atomic(const std::string& path, std::string_view bytes) {
  replace_atomically(path, [&](int fd) { return write_all(fd, bytes); });
}

void flush_stdout() {
  errno = 0;
  std::cout.flush();
  const bool stream_ok = static_cast<bool>(std::cout);
  if (!stream_ok || std::fflush(stdout) != 0) {
    const int err = errno;
    throw OutputError("standard output", err ? os_reason(err) : std::string("the stream reports a write error"));
  }
}

void write_stdout(std::string_view bytes) {
  ignore_sigxfsz();
  flush_stdout();
  if (!write_all(STDOUT_FILENO, bytes)) throw OutputError("standard output", os_reason(errno));
}

void refuse_stdin_twice(const std::vector<std::string>& paths) {
  if (std::count(paths.begin(), paths.end(), std::string("-")) > 1)
    throw UsageError("-", "standard input can be read only once; give \"-\" as one input at most");
}

// ------------------------------------------------------------------ output plan

void OutputPlan::add_input(const InputBytes& input) { inputs_.emplace_back(input.name, input.identity); }

void OutputPlan::add_input_path(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) inputs_.emplace_back(path, FileIdentity{st.st_dev, st.st_ino});
}

void OutputPlan::add_output(const std::string& option, const std::string& path) { outputs_.push_back({option, path}); }

void OutputPlan::add_output_directory(const std::string& option, const std::string& path) {
  directories_.push_back({option, path});
}

namespace {

void require_writable_directory(const std::string& option, const std::string& dir, const std::string& for_path) {
  struct stat st;
  const std::string what = for_path.empty() ? "directory " + dir : "the directory " + dir + " of " + for_path;
  if (::stat(dir.c_str(), &st) != 0) {
    if (errno == ENOENT) throw UsageError(option, what + " does not exist");
    throw UsageError(option, what + " cannot be used: " + os_reason(errno));
  }
  if (!S_ISDIR(st.st_mode)) throw UsageError(option, dir + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) throw UsageError(option, what + " is not writable: " + os_reason(errno));
}

}  // namespace

void OutputPlan::validate() const {
  for (const auto& d : directories_) {
    if (d.path.empty()) throw UsageError(d.option, "an empty directory name");
    std::error_code ec;
    if (!fs::exists(d.path, ec)) {
      fs::create_directories(d.path, ec);
      if (ec) throw UsageError(d.option, "cannot create the directory " + d.path + ": " + ec.message());
    }
    require_writable_directory(d.option, d.path, "");
  }
  struct Seen {
    std::string path, canonical;
    bool exists;
    FileIdentity id;
  };
  std::vector<Seen> seen;
  for (const auto& o : outputs_) {
    if (o.path.empty()) throw UsageError(o.option, "an empty output path");
    struct stat st;
    Seen s{o.path, {}, ::stat(o.path.c_str(), &st) == 0, {}};
    if (s.exists) {
      s.id = {st.st_dev, st.st_ino};
      if (S_ISDIR(st.st_mode)) throw UsageError(o.option, o.path + " is a directory");
      for (const auto& [name, id] : inputs_)
        if (id == s.id)
          throw UsageError(o.option, o.path + " is the same file as the input " + name + "; refusing to overwrite an input");
      if (S_ISREG(st.st_mode)) {
        std::unique_ptr<char, decltype(&std::free)> real(::realpath(o.path.c_str(), nullptr), &std::free);
        if (!real) throw UsageError(o.option, o.path + " cannot be resolved: " + os_reason(errno));
        require_writable_directory(o.option, parent_directory(real.get()), o.path);
      } else if (::access(o.path.c_str(), W_OK) != 0) {
        throw UsageError(o.option, o.path + " is not writable: " + os_reason(errno));
      }
    } else {
      struct stat lst;
      if (::lstat(o.path.c_str(), &lst) == 0 && S_ISLNK(lst.st_mode))
        throw UsageError(o.option, o.path + " is a symbolic link to a file that does not exist");
      require_writable_directory(o.option, parent_directory(o.path), o.path);
    }
    // "./a" and "a", or a path through a symlinked directory: one file.
    std::error_code ec;
    fs::path abs = fs::absolute(o.path, ec);
    if (ec) abs = o.path;
    s.canonical = fs::weakly_canonical(abs, ec).string();
    if (ec) s.canonical = abs.lexically_normal().string();
    for (const auto& e : seen)
      if ((s.exists && e.exists && s.id == e.id) || s.canonical == e.canonical)
        throw UsageError(o.option, o.path + " is named twice as an output (also as " + e.path + ")");
    seen.push_back(std::move(s));
  }
}

// ------------------------------------------------------------------ streams

LineReader::LineReader(const std::string& path, std::size_t max_line_bytes) : max_line_(max_line_bytes) {
  const bool from_stdin = path == "-";
  name_ = from_stdin ? kStdinName : path;
  int raw = STDIN_FILENO;
  if (!from_stdin) {
    do raw = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY);
    while (raw < 0 && errno == EINTR);
    if (raw < 0) read_failed(name_, errno);
  }
  Fd fd(from_stdin ? -1 : raw);  // standard input is not ours to close
  struct stat st;
  if (::fstat(raw, &st) != 0) read_failed(name_, errno);
  if (S_ISDIR(st.st_mode)) read_failed(name_, EISDIR);
  identity_ = {st.st_dev, st.st_ino};
  if (S_ISREG(st.st_mode)) size_ = static_cast<std::uint64_t>(st.st_size);
  own_fd_ = !from_stdin;
  fd_ = own_fd_ ? fd.release() : raw;
}

LineReader::~LineReader() {
  if (own_fd_ && fd_ >= 0) ::close(fd_);
}

// Refill the buffer (its unread part kept); false at the end of the input.
bool LineReader::fill() {
  if (eof_) return false;
  buffer_.erase(0, pos_);
  pos_ = 0;
  char buf[1 << 16];
  for (;;) {
    ssize_t n = ::read(fd_, buf, sizeof buf);
    if (n < 0) {
      if (errno == EINTR) continue;
      read_failed(name_, errno);
    }
    if (n == 0) {
      eof_ = true;
      return false;
    }
    const std::string_view got(buf, static_cast<std::size_t>(n));
    if (on_bytes) on_bytes(got);
    consumed_ += got.size();
    buffer_.append(got);
    return true;
  }
}

bool LineReader::next(Line& line) {
  line = Line{};
  std::uint64_t start = consumed_ - (buffer_.size() - pos_);
  for (;;) {
    std::size_t nl = buffer_.find('\n', pos_);
    if (nl != std::string::npos) {
      const std::size_t n = nl - pos_;
      line.length += n;
      if (!line.too_long && line.length <= max_line_) line.text.append(buffer_, pos_, n);
      else {
        line.too_long = true;
        line.text.clear();
      }
      pos_ = nl + 1;
      line.newline = true;
      break;
    }
    // No newline in the buffer: keep what fits, drop the rest of a long line.
    const std::size_t n = buffer_.size() - pos_;
    line.length += n;
    if (!line.too_long && line.length <= max_line_) line.text.append(buffer_, pos_, n);
    else {
      line.too_long = true;
      line.text.clear();
    }
    pos_ = buffer_.size();
    if (!fill()) {
      if (line.length == 0 && consumed_ == start) return false;
      break;
    }
  }
  line.number = ++line_number_;
  line.end = consumed_ - (buffer_.size() - pos_);
  return true;
}

WorkFile::WorkFile(std::string path, std::string work_path, std::uint64_t keep)
    : path_(std::move(path)), work_path_(std::move(work_path)) {
  ignore_sigxfsz();
  int raw = ::open(work_path_.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC | O_NOCTTY | (keep == 0 ? O_TRUNC : 0), 0666);
  if (raw < 0) throw OutputError(work_path_, os_reason(errno));
  Fd fd(raw);
  if (keep > 0 && (::ftruncate(fd.fd, static_cast<off_t>(keep)) != 0 || ::lseek(fd.fd, 0, SEEK_END) < 0))
    throw OutputError(work_path_, os_reason(errno));
  fd_ = fd.release();
}

WorkFile::~WorkFile() {
  // Not committed: what was written stays in the work file (best effort).
  if (fd_ >= 0) {
    (void)write_all(fd_, buffer_);
    ::close(fd_);
  }
}

void WorkFile::append(std::string_view bytes) {
  buffer_.append(bytes);
  if (buffer_.size() >= (1u << 16)) flush();
}

void WorkFile::flush() {
  if (!write_all(fd_, buffer_)) throw OutputError(work_path_, os_reason(errno));
  buffer_.clear();
}

void WorkFile::discard() {
  if (fd_ >= 0) ::close(std::exchange(fd_, -1));
  buffer_.clear();
  ::unlink(work_path_.c_str());
}

void WorkFile::commit(std::string_view header, std::uint64_t skip) {
  flush();
  if (::close(std::exchange(fd_, -1)) != 0) throw OutputError(work_path_, os_reason(errno));
  int raw = ::open(work_path_.c_str(), O_RDONLY | O_CLOEXEC);
  if (raw < 0) throw OutputError(work_path_, os_reason(errno));
  Fd in(raw);
  if (::lseek(in.fd, static_cast<off_t>(skip), SEEK_SET) < 0) throw OutputError(work_path_, os_reason(errno));
  replace_atomically(path_, [&](int out) {
    if (!write_all(out, header)) return false;
    char buf[1 << 16];
    for (;;) {
      ssize_t n = ::read(in.fd, buf, sizeof buf);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return false;
      if (n == 0) return true;
      if (!write_all(out, std::string_view(buf, static_cast<std::size_t>(n)))) return false;
    }
  });
  ::unlink(work_path_.c_str());
}

}  // namespace wrenchcert::internal
