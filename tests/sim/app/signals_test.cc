// Signals and pipes around a run: a run waiting for its output folder's lock stops at once on
// SIGINT, SIGTERM or SIGHUP and names the lock's holder; a closed stdout pipe ends a run quietly;
// the lock file is hexbench's or refused, and a run removes the lock file it made.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/sim/app/run_command.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using hexbench::testing::CommandRun;

const fs::path kSource = HEXBENCH_SOURCE_DIR;

// A hexbench started in the background with stdout and stderr into one pipe.
class Background {
 public:
  Background(const std::vector<std::string>& arguments, const fs::path& folder) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    std::vector<std::string> argv{HEXBENCH_BINARY};
    argv.insert(argv.end(), arguments.begin(), arguments.end());
    std::vector<char*> args;
    for (std::string& a : argv) args.push_back(a.data());
    args.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], 1);
      dup2(fds[1], 2);
      close(fds[0]);
      if (chdir(folder.c_str()) != 0) _exit(127);
      execv(args[0], args.data());
      _exit(127);
    }
    close(fds[1]);
    out_ = fds[0];
  }
  ~Background() {
    if (pid_ > 0 && !reaped_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(out_);
  }
  // Reads output until it holds `text` or `seconds` pass; says whether it came.
  bool waitFor(const std::string& text, double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    while (output_.find(text) == std::string::npos && std::chrono::steady_clock::now() < end) read(100);
    return output_.find(text) != std::string::npos;
  }
  // The exit status after at most `seconds`; -1 when it is still running.
  int exitWithin(double seconds) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    int status = 0;
    while (std::chrono::steady_clock::now() < end) {
      read(20);
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        reaped_ = true;
        while (read(20)) {
        }
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
    }
    return -1;
  }
  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

 private:
  bool read(int milliseconds) {
    pollfd p{out_, POLLIN, 0};
    if (poll(&p, 1, milliseconds) <= 0) return false;
    char buffer[4096];
    const ssize_t n = ::read(out_, buffer, sizeof buffer);
    if (n <= 0) return false;
    output_.append(buffer, std::size_t(n));
    return true;
  }
  pid_t pid_ = -1;
  int out_ = -1;
  bool reaped_ = false;
  std::string output_;
};

class Signals : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexbench_signals_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "out");
  }
  void TearDown() override { fs::remove_all(dir_); }
  CommandRun run(const std::vector<std::string>& arguments) { return hexbench::testing::runHexbench(arguments, dir_.string()); }
  fs::path dir_;
};

// The lock held by this test (as another run would hold it, its pid in the file): a run that
// waits for it stops at once on each stop signal, with 128 + the signal, and names the holder.
TEST_F(Signals, ARunWaitingForTheLockStopsAtOnceAndNamesTheHolder) {
  const std::string lock = (dir_ / "out" / ".hexbench.lock").string();
  const int fd = open(lock.c_str(), O_RDWR | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(flock(fd, LOCK_EX), 0);
  const std::string holder = "pid " + std::to_string(getpid()) + "\n";
  ASSERT_EQ(write(fd, holder.data(), holder.size()), ssize_t(holder.size()));
  const std::string scenario = (kSource / "scenarios" / "stiffness.yaml").string();
  for (const int signal_number : {SIGINT, SIGTERM, SIGHUP}) {
    Background waiting({"run", scenario, "--out", "out"}, dir_);
    ASSERT_TRUE(waiting.waitFor("waiting for it to finish", 60.0)) << waiting.output();
    EXPECT_THAT(waiting.output(), HasSubstr("another run (pid " + std::to_string(getpid()) + ") is writing to out"));
    const auto sent = std::chrono::steady_clock::now();
    kill(waiting.pid(), signal_number);
    // At once: well under the 30 s it could otherwise wait (it took 0.01 s when measured).
    EXPECT_EQ(waiting.exitWithin(30.0), 128 + signal_number) << waiting.output();
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count(), 5.0);
    EXPECT_THAT(waiting.output(), HasSubstr("stopped while waiting for the run lock")) << signal_number;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "stiffness"));
  }
  EXPECT_EQ(std::ifstream(lock).get(), 'p');  // the holder's lock file is left as it is
  close(fd);
}

// A run whose output nobody reads any more (`| head`) ends quietly, whether the caller left
// SIGPIPE at its default or ignored it (Python's subprocess does): no message, 128 + SIGPIPE;
// check with SIGPIPE ignored, --help with it at its default.
TEST_F(Signals, AClosedStdoutPipeEndsARunQuietly) {
  for (const bool ignored : {false, true}) {
    int out[2], err[2];
    ASSERT_EQ(pipe(out), 0);
    ASSERT_EQ(pipe(err), 0);
    const std::string binary = HEXBENCH_BINARY, scenarios = (kSource / "scenarios").string();
    const pid_t pid = fork();
    if (pid == 0) {
      signal(SIGPIPE, ignored ? SIG_IGN : SIG_DFL);
      dup2(out[1], 1);
      dup2(err[1], 2);
      close(out[0]);  // nobody reads stdout
      close(out[1]);
      close(err[0]);
      if (ignored) execl(binary.c_str(), binary.c_str(), "check", scenarios.c_str(), static_cast<char*>(nullptr));
      execl(binary.c_str(), binary.c_str(), "run", "--help", static_cast<char*>(nullptr));  // --help too
      _exit(127);
    }
    close(out[0]);
    close(out[1]);
    close(err[1]);
    std::string errors;
    char buffer[512];
    for (ssize_t n; (n = read(err[0], buffer, sizeof buffer)) > 0;) errors.append(buffer, std::size_t(n));
    close(err[0]);
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    EXPECT_EQ(code, 128 + SIGPIPE) << ignored;
    EXPECT_EQ(errors, "") << ignored;
  }
}

TEST_F(Signals, TheLockFileIsHexbenchsOrRefusedAndARunRemovesTheOneItMade) {
  const std::string scenario = (kSource / "scenarios" / "stiffness.yaml").string();
  // A symbolic link is refused (it would lock, and write a pid into, whatever it points to).
  std::ofstream(dir_ / "target") << "precious";
  fs::create_symlink(dir_ / "target", dir_ / "out" / ".hexbench.lock");
  CommandRun r = run({"run", scenario, "--out", "out"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr(".hexbench.lock: is a symbolic link, not hexbench's run lock; remove it"));
  fs::remove(dir_ / "out" / ".hexbench.lock");
  // A file of the user's named so: refused, kept as it is.
  std::ofstream(dir_ / "out" / ".hexbench.lock") << "my notes\n";
  r = run({"run", scenario, "--out", "out"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("holds text hexbench did not write, so it is not hexbench's run lock"));
  EXPECT_EQ(std::ifstream(dir_ / "out" / ".hexbench.lock").get(), 'm');
  EXPECT_EQ(std::ifstream(dir_ / "target").get(), 'p');
  fs::remove(dir_ / "out" / ".hexbench.lock");
  // A refused run (a reserved name) leaves no lock file that it made (the folder it made stays:
  // another run may be about to use it).
  fs::copy_file(scenario, dir_ / "golden.yaml");
  r = run({"run", "golden.yaml", "--out", "fresh"});
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "fresh" / ".hexbench.lock")) << "left the lock file it made";
  r = run({"run", "golden.yaml", "--out", "out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "out" / ".hexbench.lock"));
  EXPECT_TRUE(fs::exists(dir_ / "out"));  // not made by the run
  // A run that succeeds removes the lock file it made too.
  r = run({"run", scenario, "--out", "out"});
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "out" / ".hexbench.lock"));
}

}  // namespace
