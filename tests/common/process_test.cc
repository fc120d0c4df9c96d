#include "common/process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <csignal>
#include <sys/wait.h>
#include <thread>
#include <filesystem>
#include <fstream>
#include <string>

namespace hexbench {
namespace {

TEST(Process, ArgumentsReachTheProgramLiterallyWithoutAShell) {
  // Quotes, $(…), backticks, a semicolon and a newline: a shell would run `touch` here.
  const std::string marker = std::filesystem::temp_directory_path() / ("hexbench_process_test_" + std::to_string(::getpid()));
  const std::string hostile = "a'b\"c $(touch " + marker + ") `touch " + marker + "`; touch " + marker + "\nz";
  const ProgramResult r = runProgram({"printf", "%s|", hostile, "second"});
  ASSERT_TRUE(r.succeeded()) << r.output;
  EXPECT_EQ(r.output, hostile + "|second|");
  EXPECT_FALSE(std::filesystem::exists(marker));
}

TEST(Process, ExitStatusWorkingDirectoryAndAMissingProgram) {
  EXPECT_EQ(runProgram({"false"}).exit_code, 1);
  EXPECT_TRUE(runProgram({"false"}).started);
  const ProgramResult pwd = runProgram({"pwd"}, "/tmp");
  EXPECT_EQ(pwd.output, "/tmp\n");
  const ProgramResult missing = runProgram({"hexbench-no-such-program"});
  EXPECT_FALSE(missing.started);
  EXPECT_FALSE(missing.succeeded());
}

// Variables given to the program replace this process's of the same name and add new ones; the
// rest of the environment reaches it as it is.
TEST(Process, TheProgramGetsTheEnvironmentWithTheVariablesGiven) {
  ::setenv("HEXBENCH_PROCESS_TEST_KEPT", "kept", 1);
  ::setenv("HEXBENCH_PROCESS_TEST_REPLACED", "old", 1);
  const ProgramResult r = runProgram({"env"}, "", 30.0, SIGKILL, 30.0,
                                     {"HEXBENCH_PROCESS_TEST_REPLACED=new", "HEXBENCH_PROCESS_TEST_ADDED=a b"});
  ASSERT_TRUE(r.succeeded()) << r.output;
  EXPECT_NE(r.output.find("HEXBENCH_PROCESS_TEST_KEPT=kept\n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("HEXBENCH_PROCESS_TEST_REPLACED=new\n"), std::string::npos);
  EXPECT_EQ(r.output.find("HEXBENCH_PROCESS_TEST_REPLACED=old"), std::string::npos);
  EXPECT_NE(r.output.find("HEXBENCH_PROCESS_TEST_ADDED=a b\n"), std::string::npos);
  ::unsetenv("HEXBENCH_PROCESS_TEST_KEPT");
  ::unsetenv("HEXBENCH_PROCESS_TEST_REPLACED");
}

TEST(Process, AProgramThatHangsIsKilledAtItsTimeout) {
  const auto start = std::chrono::steady_clock::now();
  const ProgramResult r = runProgram({"sleep", "30"}, "", 0.3);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(r.started);
  EXPECT_TRUE(r.timed_out);
  EXPECT_FALSE(r.succeeded());
  EXPECT_LT(seconds, 10.0);  // not the 30 s it asked for
  EXPECT_EQ(r.end_signal, SIGKILL);
  EXPECT_EQ(r.exit_code, -1);
}

TEST(Process, TheProgramDiesWithItsCaller) {
  // A child process runs `sleep 30` through runProgram and is killed with SIGKILL: the sleep goes
  // with it (PR_SET_PDEATHSIG), instead of running on as an orphan.
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    (void)runProgram({"sleep", "30"}, "", 60.0);  // the parent finds the sleep in /proc
    _exit(0);
  }
  close(fds[1]);
  close(fds[0]);
  // Wait until the child's sleep is running, then kill the child.
  pid_t sleeper = 0;
  for (int attempt = 0; attempt < 200 && sleeper == 0; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream children("/proc/" + std::to_string(child) + "/task/" + std::to_string(child) + "/children");
    children >> sleeper;
  }
  ASSERT_GT(sleeper, 0) << "the sleep did not start";
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
  bool gone = false;
  for (int attempt = 0; attempt < 200 && !gone; ++attempt) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::ifstream status("/proc/" + std::to_string(sleeper) + "/status");
    std::string line;
    gone = !status;
    while (!gone && std::getline(status, line))
      if (line.rfind("State:", 0) == 0) gone = line.find('Z') != std::string::npos;  // a zombie is dead
  }
  EXPECT_TRUE(gone) << "sleep " << sleeper << " outlived its caller";
  if (!gone) kill(sleeper, SIGKILL);
}

TEST(Process, TheTimeoutSignalCanBeOneTheProgramMayHandle) {
  // sleep does not handle SIGINT, so it ends by it, well before the grace period is over.
  const auto start = std::chrono::steady_clock::now();
  const ProgramResult r = runProgram({"sleep", "30"}, "", 0.2, SIGINT, 20.0);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(r.timed_out);
  EXPECT_EQ(r.end_signal, SIGINT);
  EXPECT_LT(seconds, 10.0);
}

}  // namespace
}  // namespace hexbench
