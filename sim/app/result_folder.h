// The output folder of a run and the result folders in it.
//
// The output folder belongs to the user; hexbench replaces only what it wrote itself. Every
// result folder it writes holds a marker file (kResultMarker); a folder from before the marker is
// recognised by its record.json (hexbench's versions, this scenario's name); anything else at
// <out>/<name> is refused before any computing. The marker lists the files it holds; a result
// folder with anything else in it (a file the user put there) is not replaced either, and it is
// checked again just before the exchange. A run holds an exclusive lock on <out>/.hexbench.lock (flock),
// so runs on one folder wait for each other; the holder of the lock removes what a killed run
// left (staging folders with the marker), recognised by the lock, not by a process id.
//
// One scenario's folder is written into a staging folder beside it (every file flushed to disk,
// every write checked, a PNG complete to its IEND chunk), which then replaces <out>/<name> in one
// atomic exchange (renameat2 RENAME_EXCHANGE): the name is never missing, and a reader sees the
// complete old folder or the complete new one.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/report/report_page.h"
#include "sim/report/results.h"

namespace hexbench::sim {

/// The file that marks a folder as written by hexbench.
inline constexpr const char* kResultMarker = ".hexbench-result";

struct ResultFiles {
  std::string scenario;     // names the folder
  std::string description;  // for report.md
  std::string record_json;  // record.json, complete
  const ResultSet* results = nullptr;
  std::string plot_heading;  // second line of every plot's title: the scenario and the hexapod
  std::string kind = "", hexapod = "";  // for the report's "what was run"
};

/// Thrown when a run that waits for the lock is asked to stop (a signal with `cancelled` true).
struct StoppedWaiting : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class OutputFolder {
 public:
  /// Creates `path` if needed, takes its lock (waiting for another run that holds it, after
  /// saying so on stderr with the holder's pid) and removes the staging folders a killed run
  /// left. Throws ConfigError when `path` cannot be used as a folder or its lock file is not
  /// hexbench's (a symbolic link, not a regular file, foreign text), and StoppedWaiting when a
  /// signal interrupts the wait and `cancelled` says stop. A lock file this run created is removed
  /// when it ends.
  explicit OutputFolder(std::string path, bool (*cancelled)() = nullptr);
  ~OutputFolder();
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;

  /// Refuses, with every problem at once (ConfigError): a result folder name that hexbench
  /// reserves or that is not a plain name, two scenarios that would write the same folder
  /// (`sources[i]` wrote `names[i]`), and an existing <out>/<name> that hexbench did not write.
  void checkNames(const std::vector<std::string>& names, const std::vector<std::string>& sources) const;

  /// Writes <out>/<scenario>/ (CSV per table, report.md, record.json, PNG per plot, the marker)
  /// and returns notes: plots that had nothing to draw (no solve of them converged), an old
  /// folder that could not be removed after the new one took its place.
  /// Throws std::runtime_error when a file cannot be written completely or gnuplot, when
  /// installed, fails to draw a plot; the old folder then stays as it was. Without gnuplot the
  /// tables are written without plots (said once per run). With `cancelled` returning true before the exchange, nothing is
  /// replaced and the staging folder is removed. `page`, when given, receives the page report.md
  /// was made from (for the run's index).
  std::vector<std::string> write(const ResultFiles& files, bool (*cancelled)() = nullptr,
                                 std::shared_ptr<const ScenarioPage>* page = nullptr) const;

  /// Refuses (ConfigError) an <out>/index.html that hexbench did not write: anything but a
  /// regular file whose head holds kIndexGenerator.
  void checkIndex() const;
  /// Writes <out>/index.html atomically, after checking it again as checkIndex does.
  void writeIndex(const std::string& html) const;
  /// The names of the result folders in the output folder (those with hexbench's marker).
  std::vector<std::string> resultFolders() const;

  const std::string& path() const { return path_; }

 private:
  void takeLock(bool (*cancelled)());

  std::string path_;
  int lock_fd_ = -1;
  bool created_lock_ = false;
};

/// The files of a result folder (its marker lists them, and so does its record.json).
std::vector<std::string> resultFileNames(const ResultSet& results);

/// Names hexbench uses itself in an output folder, which no scenario may take (golden,
/// index.html, names starting with '.').
bool isReservedResultName(const std::string& name);
/// The same for a scenario's name, which also may not be one of the folders hexbench makes for a
/// scenario's shards and Slurm scripts (<name>.shard-K-of-N, <name>.slurm, <name>.shards).
bool isReservedScenarioName(const std::string& name);

/// Refuses (ConfigError) an output folder that is, or lies inside, a result or reference folder
/// of hexbench's (which runs replace as a whole). OutputFolder checks it too.
void checkOutputFolderPlace(const std::string& out);

/// Refuses (ConfigError, every one) the scenario names isReservedScenarioName reserves for
/// shards and Slurm scripts; `sources[i]` named `names[i]`.
void checkScenarioNames(const std::vector<std::string>& names, const std::vector<std::string>& sources);

/// OutputFolder::checkNames for an output folder `out` that need not exist, without its lock
/// (hexbench check): reserved names, names or paths too long for the file system, duplicates,
/// and existing folders hexbench did not write. Throws ConfigError with every problem.
void checkResultNames(const std::string& out, const std::vector<std::string>& names,
                      const std::vector<std::string>& sources);

}  // namespace hexbench::sim
