// Running an external program without a shell: the program and its arguments are passed as an
// argument vector (posix_spawnp), so no character in a path or argument is ever interpreted.
#pragma once

#include <string>
#include <vector>

namespace hexbench {

struct ProgramResult {
  bool started = false;    // false when the program could not be started (not installed, …)
  bool timed_out = false;  // it ran past the time allowed and was killed
  int exit_code = -1;      // the exit status; −1 when it was killed or its status is unknown
  std::string output;      // standard output and standard error, interleaved
  bool succeeded() const { return started && exit_code == 0; }
};

/// Runs argv[0] (looked up on PATH) with the arguments argv[1..] in `working_directory` (empty:
/// the current one), standard input from /dev/null, and waits for it, at most `timeout` seconds
/// (then it is killed).
ProgramResult runProgram(const std::vector<std::string>& argv, const std::string& working_directory = "",
                         double timeout = 120.0);

}  // namespace hexbench
