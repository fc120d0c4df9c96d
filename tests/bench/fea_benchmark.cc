// Speed of the hinge FEA (issue 27): gmsh and ccx run as programs, two cores. Targets: a two-axis
// hinge at the default level ≤ 60 s, a single notch ≤ 20 s, held both for the one level and for
// the result as hexbench hands it out, the convergence study (levels 2 to 5 at the default level 5).
// Beside them, one ccx process of two threads against two single-threaded ones (measured
// 2026-12-21: 11.4 s against 7.95 s for the notch's level 5).
#include "hinge_model/fea_hinge.h"

#include "common/units.h"
#include "tests/bench/benchmark_targets.h"
#include "tests/hinge_model/test_geometries.h"

namespace hexbench::hinge {
namespace {

// The level, or level 1 in a smoke run.
int level() { return bench::smokeOr(kDefaultFeaLevel, 1); }

void solveOneLevel(benchmark::State& state, const HingeGeometry& geometry, int processes) {
  FeaSettings settings;
  settings.processes = processes;
  FeaLevelResult result;
  try {
    for (auto _ : state) result = solveLevel(geometry, material17_4PH(), level(), settings);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["nodes"] = result.nodes;
  state.counters["mesh_s"] = result.mesh_seconds;
  state.counters["solve_s"] = result.solve_seconds;
  state.counters["bending_Nm_per_rad"] = 1.0 / result.compliance(kBendX, kBendX);
}

void BM_SingleNotchOneLevel(benchmark::State& state) { solveOneLevel(state, testing::defaultNotch(), 2); }
BENCHMARK(BM_SingleNotchOneLevel)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_TwoAxisRodOneLevel(benchmark::State& state) { solveOneLevel(state, testing::twoAxisRod(), 2); }
BENCHMARK(BM_TwoAxisRodOneLevel)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The same level with one ccx process at a time, each of two threads (CCX_NPROC_*=2).
void BM_SingleNotchOneLevelOneProcess(benchmark::State& state) { solveOneLevel(state, testing::defaultNotch(), 1); }
BENCHMARK(BM_SingleNotchOneLevelOneProcess)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

// The whole result without a cache: every level of the convergence study.
void studyOf(benchmark::State& state, const HingeGeometry& geometry) {
  FeaSettings settings;
  settings.level = bench::smokeOr(kDefaultFeaLevel, 3);
  FeaHingeResult result;
  try {
    for (auto _ : state) result = analyseHinge(geometry, material17_4PH(), 2.5 * units::kDeg, settings);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  state.counters["levels"] = double(result.levels.size());
  state.counters["bending_error_pct"] = 100.0 * result.convergence.front().error;
}

void BM_SingleNotchStudy(benchmark::State& state) { studyOf(state, testing::defaultNotch()); }
BENCHMARK(BM_SingleNotchStudy)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_TwoAxisRodStudy(benchmark::State& state) { studyOf(state, testing::twoAxisRod()); }
BENCHMARK(BM_TwoAxisRodStudy)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

}  // namespace
}  // namespace hexbench::hinge

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(
      argc, argv,
      {{"BM_SingleNotchOneLevel", 20.0, "a single notch at the default level, mesh and six load cases"},
       {"BM_TwoAxisRodOneLevel", 60.0, "a two-axis hinge at the default level, mesh and six load cases"},
       {"BM_SingleNotchStudy", 20.0, "a single notch's result: the levels of its convergence study"},
       {"BM_TwoAxisRodStudy", 60.0, "a two-axis hinge's result: the levels of its convergence study"}});
}
