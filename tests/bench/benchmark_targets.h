// A Google Benchmark main that checks speed targets.
//
// Every benchmark runs with repetitions; the median real time per iteration of each benchmark
// that has a target is compared with it after the run, and the program exits non-zero when a
// target is missed. Benchmarks are built by default and not run by CTest: run the program
// directly (`build/tests/bench/kinematics_benchmark`).
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace hexbench::bench {

struct SpeedTarget {
  std::string benchmark;  // name as registered
  double max_seconds;     // median real time per iteration must not exceed this
  std::string note;       // where the target comes from
};

class MedianRecorder : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      const double seconds = run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit);
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        medians[run.run_name.function_name] = seconds;
      } else if (run.run_type == Run::RT_Iteration) {
        // A benchmark run once (too long to repeat) has no aggregates: its one run is its median.
        medians.emplace(run.run_name.function_name, seconds);
      }
    }
  }
  std::map<std::string, double> medians;
};

/// A required speed-up: the median of `slow` over the median of `fast` must be at least `ratio`.
struct SpeedupTarget {
  std::string slow, fast;
  double ratio;
  std::string note;
};

/// Runs every registered benchmark and checks `targets` and `speedups`. Returns the process
/// exit code.
inline int runWithTargets(int argc, char** argv, const std::vector<SpeedTarget>& targets,
                          const std::vector<SpeedupTarget>& speedups = {}) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  MedianRecorder reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  int missed = 0;
  std::printf("\nspeed targets (median real time per iteration):\n");
  for (const SpeedTarget& t : targets) {
    const auto it = reporter.medians.find(t.benchmark);
    if (it == reporter.medians.end()) {
      std::printf("  %-40s not run\n", t.benchmark.c_str());
      continue;
    }
    const bool met = it->second <= t.max_seconds;
    missed += met ? 0 : 1;
    std::printf("  %-40s %10.3g s  target %8.3g s  %s  (%s)\n", t.benchmark.c_str(), it->second,
                t.max_seconds, met ? "met" : "MISSED", t.note.c_str());
  }
  for (const SpeedupTarget& s : speedups) {
    const auto slow = reporter.medians.find(s.slow), fast = reporter.medians.find(s.fast);
    if (slow == reporter.medians.end() || fast == reporter.medians.end()) {
      std::printf("  %s / %s not run\n", s.slow.c_str(), s.fast.c_str());
      continue;
    }
    const double ratio = slow->second / fast->second;
    const bool met = ratio >= s.ratio;
    missed += met ? 0 : 1;
    std::printf("  %s / %s = %.3g, target at least %.3g  %s  (%s)\n", s.slow.c_str(), s.fast.c_str(), ratio,
                s.ratio, met ? "met" : "MISSED", s.note.c_str());
  }
  return missed == 0 ? 0 : 1;
}

}  // namespace hexbench::bench
