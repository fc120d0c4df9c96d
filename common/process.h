// Running an external program without a shell: the program and its arguments are passed as an
// argument vector (fork and execve, the program found on PATH first), so no character in a path
// or argument is ever interpreted. The program is killed when the calling process dies, even by
// SIGKILL, so that nothing it writes outlives the run that started it.
#pragma once

#include <csignal>
#include <string>
#include <vector>

namespace hexbench {

struct ProgramResult {
  bool started = false;    // false when the program could not be started (not installed, …)
  bool timed_out = false;  // it ran past the time allowed and was sent the timeout signal
  int exit_code = -1;      // the exit status; −1 when a signal ended it or its status is unknown
  int end_signal = 0;      // the signal that ended it; 0 when it exited
  std::string output;      // standard output and standard error, interleaved
  bool succeeded() const { return started && !timed_out && exit_code == 0; }
};

/// Runs argv[0] (looked up on PATH) with the arguments argv[1..] in `working_directory` (empty:
/// the current one), standard input from /dev/null, and waits for it. After `timeout` seconds it
/// is sent `timeout_signal`; a program that handles that signal (SIGINT, SIGTERM) is then given
/// up to `grace` seconds more to stop, with its output still read, before it is killed.
/// `environment` adds variables ("NAME=value") to this process's own, replacing those of the
/// same name (a solver's thread count).
ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& working_directory = "",
                         double timeout = 120.0, int timeout_signal = SIGKILL, double grace = 30.0,
                         const std::vector<std::string>& environment = {});

}  // namespace hexbench
