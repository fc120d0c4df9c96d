// Speed of the Monte Carlo study (issue 14), each figure printed beside its target:
//  - one sample with the Table 3 metrics (a new hexapod read from its YAML, two compliant models,
//    12 equilibria) <= 10 ms per core;
//  - the same with every metric (compensated commands, lateral pushes, sag, modes), no target;
//  - a cold equilibrium (Jacobian rebuilt) <= 1.5 ms: compliant_benchmark's BM_SolveCold;
//  - 10,000 samples of the Table 3 metrics on two threads (--jobs 2) <= 2 minutes.
// The study is the default one (scenarios/monte_carlo.yaml): joints sigma 20 um, hinge axial and
// bending stiffness +-10 %, payload centre of mass +-10 mm.
#include <fstream>
#include <sstream>
#include <string>

#include "sim/kinds/scenario.h"
#include "tests/bench/benchmark_targets.h"

namespace hexbench::sim {
namespace {

// The default study with `samples` samples and the metrics `metrics` (the push only with the
// lateral stiffness, which alone reads it).
Scenario study(int samples, const std::string& metrics) {
  const std::string file = bench::scenarioFile("monte_carlo.yaml");
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto replace = [&](const std::string& from, const std::string& to) { s.replace(s.find(from), from.size(), to); };
  replace("samples: 200", "samples: " + std::to_string(samples));
  replace("metrics: [table3, table3_compensated, lateral_stiffness, payload_sag, safety, first_mode]", "metrics: " + metrics);
  if (metrics.find("lateral_stiffness") == std::string::npos) replace("push_N: 1000", "");
  return parseScenario(s, file);
}

void sample(benchmark::State& state, const std::string& metrics) {
  const Scenario s = study(100000, metrics);
  const auto& job = dynamic_cast<const SampledJob&>(*s.job);
  std::size_t i = 0;
  for (auto _ : state) {
    const Json row = job.sampleRows(i, i + 1, 1);
    if (row[0]["status"] != "ok") state.SkipWithError("a sample failed");
    ++i;
  }
}
void BM_MonteCarloSampleTable3(benchmark::State& state) { sample(state, "[table3]"); }
void BM_MonteCarloSampleEveryMetric(benchmark::State& state) {
  sample(state, "[table3, table3_compensated, lateral_stiffness, payload_sag, safety, first_mode]");
}
BENCHMARK(BM_MonteCarloSampleTable3)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_MonteCarloSampleEveryMetric)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

void BM_TenThousandSamplesTwoThreads(benchmark::State& state) {
  const int samples = bench::smokeOr(10000, 20);
  const Scenario s = study(samples, "[table3]");
  const auto& job = dynamic_cast<const SampledJob&>(*s.job);
  for (auto _ : state) {
    const Json rows = job.sampleRows(0, std::size_t(samples), 2);
    benchmark::DoNotOptimize(rows);
  }
}
BENCHMARK(BM_TenThousandSamplesTwoThreads)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1)->Repetitions(1);

}  // namespace
}  // namespace hexbench::sim

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(
      argc, argv,
      {{"BM_MonteCarloSampleTable3", 10e-3, "one sample, Table 3 metrics: model build plus 12 equilibria"},
       {"BM_TenThousandSamplesTwoThreads", 120.0, "10,000 samples, Table 3 metrics, 2 threads"}});
}
