// Runs the `hexbench` program as a user would, for the tests that check its output and exit
// codes. No shell: the arguments reach the program as an argument vector (common/process.h).
#pragma once

#include <sstream>
#include <string>
#include <vector>

#include "common/process.h"

namespace hexbench::testing {

struct CommandRun {
  bool exited = false;  // false when the program died of a signal
  int exit_code = -1;
  std::string output;   // stdout and stderr together
};

/// Runs HEXBENCH_BINARY with `arguments` in `working_directory` (empty: the current one).
inline CommandRun runHexbench(std::vector<std::string> arguments, const std::string& working_directory = "") {
  arguments.insert(arguments.begin(), HEXBENCH_BINARY);
  const ProgramResult r = runProgram(arguments, working_directory, 600.0);
  return {r.started && r.end_signal == 0 && !r.timed_out, r.exit_code, r.output};
}

/// The same with the arguments written as one line, split at spaces (no quoting: give a path
/// with a space in the vector form).
inline CommandRun runHexbench(const std::string& arguments, const std::string& working_directory = "") {
  std::vector<std::string> words;
  std::istringstream in(arguments);
  for (std::string word; in >> word;) words.push_back(word);
  return runHexbench(words, working_directory);
}

}  // namespace hexbench::testing
