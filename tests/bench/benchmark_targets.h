// A Google Benchmark main that checks speed targets.
//
// Every benchmark runs with repetitions; the median real time per iteration of each benchmark
// that has a target is compared with it after the run, and the program exits non-zero when a
// target is missed or a benchmark reports an error. Run the programs from the source tree
// (`build/tests/bench/kinematics_benchmark`, or `./dev.sh bench`).
//
// Options of every benchmark program, besides Google Benchmark's own:
//   --scenarios DIR  the scenario folder the benchmarks read (default: scenarios, in the working
//                    folder), at run time: a benchmark never reads a path fixed when it was built
//   --smoke          every benchmark on a small problem at the shortest timing (the repetitions a
//                    benchmark fixes stay), no timing checked: CTest runs every program so, so
//                    that a benchmark that no longer runs fails CI
#pragma once

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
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
      if (run.error_occurred) errors.push_back(run.run_name.function_name + ": " + run.error_message);
      if (run.run_type == Run::RT_Aggregate && run.aggregate_name == "median") {
        medians[run.run_name.function_name] = seconds;
      } else if (run.run_type == Run::RT_Iteration) {
        // A benchmark run once (too long to repeat) has no aggregates: its one run is its median.
        medians.emplace(run.run_name.function_name, seconds);
      }
    }
  }
  std::map<std::string, double> medians;
  std::vector<std::string> errors;
};

/// Set by --smoke: a benchmark body takes its small problem (smokeOr).
inline bool& smokeRun() {
  static bool smoke = false;
  return smoke;
}
/// `full`, or `small` in a smoke run.
template <typename T>
T smokeOr(T full, T small) {
  return smokeRun() ? small : full;
}
/// The scenario folder (--scenarios).
inline std::string& scenarioFolder() {
  static std::string folder = "scenarios";
  return folder;
}
/// A file of the scenario folder, e.g. scenarioFile("hexapod.yaml").
inline std::string scenarioFile(const std::string& name) { return (std::filesystem::path(scenarioFolder()) / name).string(); }

/// Takes --scenarios DIR (or --scenarios=DIR) and --smoke out of the arguments. False, said,
/// when the scenario folder holds no hexapod.yaml.
inline bool readOwnOptions(int& argc, char** argv) {
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--smoke") {
      smokeRun() = true;
    } else if (a == "--scenarios" && i + 1 < argc) {
      scenarioFolder() = argv[++i];
    } else if (a.rfind("--scenarios=", 0) == 0) {
      scenarioFolder() = a.substr(std::strlen("--scenarios="));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  std::error_code error;
  if (!std::filesystem::is_regular_file(scenarioFile("hexapod.yaml"), error)) {
    std::fprintf(stderr, "benchmark: no hexapod.yaml in the scenario folder '%s': run from the source tree, or give "
                 "--scenarios DIR\n", scenarioFolder().c_str());
    return false;
  }
  return true;
}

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
  if (!readOwnOptions(argc, argv)) return 2;
  // A smoke run: the shortest timing Google Benchmark takes (benchmarks that fix their iterations
  // and repetitions keep them, on their small problem).
  std::vector<char*> args(argv, argv + argc);
  char min_time[] = "--benchmark_min_time=0.000001";
  if (smokeRun()) args.push_back(min_time);
  int count = int(args.size());
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 2;
  MedianRecorder reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  for (const std::string& e : reporter.errors) std::printf("benchmark error: %s\n", e.c_str());
  if (smokeRun()) {
    std::printf("\nsmoke run (small problems): every benchmark ran%s; speed targets not checked\n",
                reporter.errors.empty() ? "" : ", with errors");
    return reporter.errors.empty() ? 0 : 1;
  }
  int missed = int(reporter.errors.size());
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
