// Tests: tests/sim/app/runner_test.cc (the progress line is the runner's).
#include "sim/report/progress.h"

#include <atomic>

namespace hexbench::sim {
namespace {

thread_local ProgressSink* current_sink = nullptr;
std::atomic<bool (*)()> stop_check{nullptr};

}  // namespace

ProgressScope::ProgressScope(ProgressSink* sink) : previous_(current_sink) { current_sink = sink; }
ProgressScope::~ProgressScope() { current_sink = previous_; }

void reportProgress(std::size_t done, std::size_t total) {
  if (current_sink == nullptr || total == 0) return;
  current_sink->update(done >= total ? 1.0 : double(done) / double(total));
}

void setStopCheck(bool (*check)()) { stop_check.store(check); }

bool stopRequested() {
  bool (*check)() = stop_check.load();
  return check != nullptr && check();
}

}  // namespace hexbench::sim
