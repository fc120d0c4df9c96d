#include "sim/report/progress.h"

namespace hexbench::sim {
namespace {

thread_local ProgressSink* current_sink = nullptr;

}  // namespace

ProgressScope::ProgressScope(ProgressSink* sink) : previous_(current_sink) { current_sink = sink; }
ProgressScope::~ProgressScope() { current_sink = previous_; }

void reportProgress(std::size_t done, std::size_t total) {
  if (current_sink == nullptr || total == 0) return;
  current_sink->update(done >= total ? 1.0 : double(done) / double(total));
}

}  // namespace hexbench::sim
