// How far a running job is, for a progress line on a terminal.
//
// The runner gives each worker thread a sink for the scenario it runs (ProgressScope), which draws
// nothing when the line is off (output not a terminal, --quiet); a kind's long loop calls
// reportProgress(done, total) as it goes, which costs nothing when no sink is set (a test).
#pragma once

#include <cstddef>

namespace hexbench::sim {

class ProgressSink {
 public:
  virtual ~ProgressSink() = default;
  /// The current job has done `fraction` (0 to 1) of its work.
  virtual void update(double fraction) = 0;
};

/// Makes `sink` this thread's sink while the scope lives (nullptr: none).
class ProgressScope {
 public:
  explicit ProgressScope(ProgressSink* sink);
  ~ProgressScope();
  ProgressScope(const ProgressScope&) = delete;
  ProgressScope& operator=(const ProgressScope&) = delete;

 private:
  ProgressSink* previous_;
};

/// `done` of `total` units of this thread's current job are done.
void reportProgress(std::size_t done, std::size_t total);

/// Whether the program was asked to stop (SIGINT, SIGTERM): a long job's loops may end early, as
/// a job whose results will not be written. The runner sets the check once; none: never.
void setStopCheck(bool (*check)());
bool stopRequested();

}  // namespace hexbench::sim
