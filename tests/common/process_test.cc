#include "common/process.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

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
