// Running scenarios and writing their results.
//
// Before anything is computed the run takes the output folder (result_folder.h: its lock, the
// leftovers of killed runs) and checks every result folder name it will write. Each scenario is
// then loaded, run and written on its own, into a staging folder swapped in whole, so an
// interrupted or failed scenario never leaves half-written results and a failure in one scenario
// does not touch the results of the others. Jobs run on worker threads, one scenario (with its
// own model) per worker at a time. After requestStop() no new scenario starts and no folder is
// replaced.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "sim/kinds/scenario.h"
#include "sim/report/record.h"
#include "sim/report/report_page.h"

namespace hexbench::sim {

struct ScenarioOutcome {
  std::string file;
  std::string name;
  bool ok = false;
  bool user_error = false;  // the scenario file is bad (exit code 2), not hexbench
  bool fea_failed = false;  // a hinge given by its geometry could not be solved by FEA (exit code 4)
  std::string summary;      // one line: what came out, or what went wrong
  int solves = 0, failed_solves = 0;  // static equilibria asked for, and those that did not converge
  bool interrupted = false;  // not run, or not written, because the run was stopped
  double seconds = 0.0;
  std::vector<std::string> golden_changes;  // with RunOptions::golden_dir: what changed there
  std::vector<std::string> warnings;        // plots with nothing to draw (no solve of them converged)
  std::shared_ptr<const ScenarioPage> page;  // what its report.md shows; null when nothing was written
};

struct RunOptions {
  std::string out_dir = "results";
  int jobs = 1;
  bool progress = false;  // a progress line on stderr
  std::string hexapod;  // when set, this hexapod file replaces every scenario's own (run --hexapod)
  bool update_golden = false;  // each scenario's tables become its new references in golden_dir
  std::string golden_dir;
  std::vector<std::string> command_line;  // argv, for the records
  /// run --shard K/N (shards > 0): only shard K's samples, written to <scenario>.shard-K-of-N.
  int shard = 0, shards = 0;
};

/// The "format" of a shard.json.
inline constexpr const char* kShardFormat = "hexbench shard 1";

/// record.json: what the scenario ran (Scenario::record), how hexbench was run and which build it
/// was, every table, the summary, and `extra`'s keys.
std::string recordJson(const Scenario& scenario, const ResultSet& results, const std::vector<std::string>& command_line,
                       const Json& extra = Json::object());
/// The report's description: the scenario's, and which point of the platform the poses are of.
std::string reportDescription(const Scenario& scenario);
/// The second line of every plot title: the scenario and the hexapod.
std::string plotHeading(const Scenario& scenario);
/// <scenario>.shard-K-of-N.
std::string shardFolderName(const std::string& scenario, int shard, int shards);
/// The samples [begin, end) of shard K (1..N) of N: consecutive blocks, sizes within one.
std::pair<std::size_t, std::size_t> shardRange(int shard, int shards, std::size_t samples);
/// The build a shard was computed by: versionsJson() without gnuplot (the merge draws the plots).
Json buildIdentity();
/// A checksum of a shard's rows (FNV-1a, 64 bits, of their JSON text, as 16 hex digits): the merge
/// recomputes it, so that a shard whose rows were edited after it was written is refused. It
/// detects edits, it is no signature.
std::string rowsChecksum(const Json& rows);

/// Refuses (ConfigError) a golden folder for --update-golden that is empty, a file, the output
/// folder itself, or inside one of the result folders `names` of that output folder.
void checkGoldenFolder(const std::string& golden_dir, const std::string& out_dir, const std::vector<std::string>& names);

/// Scenario files named by `arguments`: files as given, folders expanded to the scenario files
/// they hold (sorted; hexapod descriptions skipped). Throws ConfigError for a path that does
/// not exist.
std::vector<std::string> expandScenarioPaths(const std::vector<std::string>& arguments);

/// Throws ConfigError, before computing anything, for a result folder name that is reserved, taken
/// twice, or held by something hexbench did not write, and for an <out>/index.html hexbench did not
/// write. After the scenarios (unless the run is of shards) writes <out>/index.html: a row per
/// scenario of the run and each one's page (report_page.h).

std::vector<ScenarioOutcome> runScenarios(const std::vector<std::string>& files, const RunOptions& options);

/// The row of the run index for `o`: its status and the exit code it alone would give.
IndexRow indexRow(const ScenarioOutcome& o);

/// Asks a running batch to stop (async-signal-safe: for SIGINT and SIGTERM handlers).
void requestStop(int signal_number);
/// The signal that asked the run to stop, or 0.
int stopSignal();

}  // namespace hexbench::sim
