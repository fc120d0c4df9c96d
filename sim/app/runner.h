// Running scenarios and writing their results.
//
// Each scenario is loaded, run and written on its own: its files are first written into a
// staging folder beside the output folder and the folder is then renamed into place, so an
// interrupted or failed scenario never leaves half-written results, and a failure in one
// scenario does not touch the results of the others. Jobs run on worker threads, one scenario
// (with its own model) per worker at a time.
#pragma once

#include <string>
#include <vector>

namespace hexbench::sim {

struct ScenarioOutcome {
  std::string file;
  std::string name;
  bool ok = false;
  bool user_error = false;  // the scenario file is bad (exit code 2), not hexbench
  std::string summary;      // one line: what came out, or what went wrong
  int solves = 0, failed_solves = 0;  // static equilibria asked for, and those that did not converge
  double seconds = 0.0;
  std::vector<std::string> golden_changes;  // with RunOptions::golden_dir: what changed there
  std::vector<std::string> warnings;        // plots that could not be drawn (tables were written)
};

struct RunOptions {
  std::string out_dir = "results";
  int jobs = 1;
  bool progress = false;  // a progress line on stderr
  std::string golden_dir;  // when set, each scenario's tables become its new references there
};

/// Scenario files named by `arguments`: files as given, folders expanded to the scenario files
/// they hold (sorted; hexapod descriptions skipped). Throws ConfigError for a path that does
/// not exist.
std::vector<std::string> expandScenarioPaths(const std::vector<std::string>& arguments);

std::vector<ScenarioOutcome> runScenarios(const std::vector<std::string>& files, const RunOptions& options);

}  // namespace hexbench::sim
