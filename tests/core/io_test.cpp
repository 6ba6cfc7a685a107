// The I/O layer (src/core/io.h, docs/robustness.md#outputs): bounded reads
// of files, FIFOs and standard input; atomic writes that keep the old file
// on failure and leave no temporary file; the output plan's refusals.
#include "core/io.h"
#include "wrenchcert/error.h"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using namespace wrenchcert;
using namespace wrenchcert::internal;

namespace {

class IoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wrenchcert_io_test_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  void put(const std::string& name, const std::string& text) const { std::ofstream(path(name), std::ios::binary) << text; }
  std::string get(const std::string& name) const {
    std::ifstream in(path(name), std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::string message_of(const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      return e.what();
    }
    return "(no exception)";
  }
  fs::path dir_;
};

TEST_F(IoTest, ReadsARegularFileWithItsIdentity) {
  put("a.json", "{\"x\": 1}");
  InputBytes in = read_input(path("a.json"), 100);
  EXPECT_EQ(in.bytes, "{\"x\": 1}");
  EXPECT_EQ(in.name, path("a.json"));
  struct stat st;
  ASSERT_EQ(::stat(path("a.json").c_str(), &st), 0);
  EXPECT_EQ(in.identity, (FileIdentity{st.st_dev, st.st_ino}));
}

TEST_F(IoTest, LimitIsExactAndNamed) {
  put("ten", std::string(10, 'x'));
  EXPECT_EQ(read_input(path("ten"), 10).bytes.size(), 10u);  // exactly at the limit: accepted
  std::string m = message_of([&] { read_input(path("ten"), 9); });
  EXPECT_NE(m.find("larger than 9 bytes (--max-file-bytes)"), std::string::npos) << m;
}

TEST_F(IoTest, MessagesNameTheProblem) {
  EXPECT_NE(message_of([&] { read_input(path("missing.json"), 100); }).find("does not exist"), std::string::npos);
  EXPECT_NE(message_of([&] { read_input(dir_.string(), 100); }).find("is a directory"), std::string::npos);
  EXPECT_THROW(read_input(path("missing.json"), 100), InputError);
  if (::geteuid() != 0) {  // root reads anything
    put("secret", "x");
    fs::permissions(path("secret"), fs::perms::none);
    EXPECT_NE(message_of([&] { read_input(path("secret"), 100); }).find("Permission denied"), std::string::npos);
  }
}

TEST_F(IoTest, ReadsAFifoAndStopsAfterLimitPlusOne) {
  ASSERT_EQ(::mkfifo(path("fifo").c_str(), 0600), 0);
  std::thread writer([&] {
    std::ofstream out(path("fifo"), std::ios::binary);
    out << "hello";
  });
  InputBytes in = read_input(path("fifo"), 100);
  writer.join();
  EXPECT_EQ(in.bytes, "hello");
  // An endless character device: refused after limit + 1 bytes, not hung.
  std::string m = message_of([&] { read_input("/dev/zero", 1000); });
  EXPECT_NE(m.find("larger than 1000 bytes"), std::string::npos) << m;
}

TEST_F(IoTest, ReadsDevFdN) {
  put("a", "abc");
  int fd = ::open(path("a").c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  EXPECT_EQ(read_input("/dev/fd/" + std::to_string(fd), 100).bytes, "abc");
  ::close(fd);
}

TEST_F(IoTest, AtomicWriteCreatesWithUmaskModeAndKeepsAnExistingMode) {
  mode_t old = ::umask(022);
  write_file_atomic(path("new.txt"), "one");
  ::umask(old);
  EXPECT_EQ(get("new.txt"), "one");
  struct stat st;
  ASSERT_EQ(::stat(path("new.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);  // 0666 & ~022, as open(O_CREAT, 0666) gives
  ::chmod(path("new.txt").c_str(), 0640);
  write_file_atomic(path("new.txt"), "two");
  ASSERT_EQ(::stat(path("new.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
  EXPECT_EQ(get("new.txt"), "two");
  EXPECT_EQ(names(), std::vector<std::string>{"new.txt"});  // no temporary file left
}

TEST_F(IoTest, AtomicWriteFollowsASymlink) {
  put("target", "old");
  fs::create_symlink("target", path("link"));
  write_file_atomic(path("link"), "new");
  EXPECT_TRUE(fs::is_symlink(path("link")));
  EXPECT_EQ(get("target"), "new");
}

TEST_F(IoTest, FileSizeLimitKeepsTheOldFileAndRemovesTheTemporary) {
  put("out", "good");
  // In a child: SIGXFSZ would kill it without the layer's handling, and the
  // limit must not bind the test process.
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    struct rlimit rl{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &rl);
    try {
      write_file_atomic(path("out"), std::string(100000, 'x'));
    } catch (const OutputError& e) {
      _exit(std::string(e.what()).find("File too large") != std::string::npos ? 7 : 8);
    }
    _exit(9);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 7);
  EXPECT_EQ(get("out"), "good");
  EXPECT_EQ(names(), std::vector<std::string>{"out"});
}

TEST_F(IoTest, FullDeviceIsReported) {
  std::string m = message_of([&] { write_file_atomic("/dev/full", "x"); });
  EXPECT_NE(m.find("No space left on device"), std::string::npos) << m;
  write_file_atomic("/dev/null", "x");  // a device is written in place, never renamed over
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(IoTest, MissingDirectoryIsAnOutputError) {
  EXPECT_THROW(write_file_atomic(path("no/such/dir/x"), "x"), OutputError);
}

// ------------------------------------------------------------------ plan

TEST_F(IoTest, PlanRefusesAnOutputThatIsAnInputUnderAnyName) {
  put("c.json", "{}");
  fs::create_symlink("c.json", path("sym.json"));
  fs::create_hard_link(path("c.json"), path("hard.json"));
  const std::string cwd = fs::current_path().string();
  fs::current_path(dir_);
  InputBytes in = read_input("c.json", 100);
  for (const std::string& out : std::vector<std::string>{"c.json", "./c.json", "sym.json", "hard.json", (dir_ / "c.json").string()}) {
    OutputPlan plan;
    plan.add_input(in);
    plan.add_output("--out", out);
    std::string m = message_of([&] { plan.validate(); });
    EXPECT_NE(m.find("same file as the input c.json"), std::string::npos) << out << ": " << m;
    EXPECT_THROW(plan.validate(), UsageError);
  }
  OutputPlan ok;
  ok.add_input(in);
  ok.add_output("--out", "other.json");  // does not exist: cannot be the input
  EXPECT_NO_THROW(ok.validate());
  fs::current_path(cwd);
  EXPECT_EQ(get("c.json"), "{}");
}

TEST_F(IoTest, PlanRefusesBadOutputPaths) {
  auto refused = [&](std::vector<std::string> outs, const std::string& needle) {
    OutputPlan plan;
    for (const auto& o : outs) plan.add_output("--out", o);
    std::string m = message_of([&] { plan.validate(); });
    EXPECT_NE(m.find(needle), std::string::npos) << m;
  };
  refused({path("missing/x.json")}, "does not exist");
  refused({dir_.string()}, "is a directory");
  refused({path("a.json"), path("./a.json")}, "named twice");
  refused({path("")}, "is a directory");
  put("file", "x");
  refused({path("file/x.json")}, "is not a directory");
  fs::create_symlink("nowhere", path("dangling"));
  refused({path("dangling")}, "symbolic link");
  if (::geteuid() != 0) {
    fs::create_directories(path("ro"));
    fs::permissions(path("ro"), fs::perms::owner_read | fs::perms::owner_exec);
    refused({path("ro/x.json")}, "not writable");
  }
}

TEST_F(IoTest, PlanCreatesOutputDirectories) {
  OutputPlan plan;
  plan.add_output_directory("--out", path("a/b"));
  plan.add_output("--out", path("a/b/x.json"));
  EXPECT_NO_THROW(plan.validate());
  EXPECT_TRUE(fs::is_directory(path("a/b")));
  put("plain", "x");
  OutputPlan bad;
  bad.add_output_directory("--out", path("plain"));
  EXPECT_THROW(bad.validate(), UsageError);
}

TEST(Io, StdinOnlyOnce) {
  EXPECT_NO_THROW(refuse_stdin_twice({"-", "a.json"}));
  EXPECT_THROW(refuse_stdin_twice({"-", "a.json", "-"}), UsageError);
}

}  // namespace
