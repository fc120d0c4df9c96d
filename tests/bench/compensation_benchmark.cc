// Speed of compensated commands (issue 13). Targets: a compensated command ≤ 10 ms per pose from
// cold (a new workspace: the equilibrium Jacobian and the sensitivity built from nothing) and
// ≤ 2 ms warm (successive poses of a trajectory in one workspace).
#include <cmath>

#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/model/compensation.h"
#include "tests/bench/benchmark_targets.h"

namespace hexbench::sim {
namespace {

const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

ModelOptions atThirty() {
  ModelOptions o;
  o.elevation = 30.0 * units::kDeg;
  return o;
}

void BM_CompensateCold(benchmark::State& state) {
  const CompliantModel model(loadHexapodConfig(kHexapod), atThirty());
  kinematics::Pose pose = model.geometry().homePose();
  pose[0] += 3e-3;
  pose[4] += 0.3 * units::kDeg;
  int iterations = 0;
  for (auto _ : state) {
    ModelWorkspace workspace(model);
    const CompensatedCommand c = compensate(workspace, pose);
    if (!c.converged) state.SkipWithError(c.message.c_str());
    iterations = c.iterations;
  }
  state.counters["newton_steps"] = iterations;
}
BENCHMARK(BM_CompensateCold)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// A trajectory: a 6 mm x move in 1 um steps, each pose compensated in the same workspace.
void BM_CompensateWarm(benchmark::State& state) {
  const CompliantModel model(loadHexapodConfig(kHexapod), atThirty());
  ModelWorkspace workspace(model);
  const kinematics::Pose home = model.geometry().homePose();
  int k = 0;
  long steps = 0, poses = 0;
  for (auto _ : state) {
    kinematics::Pose pose = home;
    pose[0] += 1e-6 * (k++ % 6000);
    const CompensatedCommand c = compensate(workspace, pose);
    if (!c.converged) state.SkipWithError(c.message.c_str());
    steps += c.iterations;
    ++poses;
  }
  state.counters["newton_steps_per_pose"] = double(steps) / double(poses);
}
BENCHMARK(BM_CompensateWarm)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hexbench::sim

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(argc, argv,
                                         {{"BM_CompensateCold", 10e-3, "a compensated command from cold"},
                                          {"BM_CompensateWarm", 2e-3, "a compensated command along a trajectory"}});
}
