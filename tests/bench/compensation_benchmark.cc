// Speed of compensated commands (issue 13). Targets: a compensated command ≤ 10 ms per pose from
// cold (a new workspace: the equilibrium Jacobian and the sensitivity built from nothing) and
// ≤ 2 ms warm (successive poses of a trajectory in one workspace).
#include <array>
#include <cmath>
#include <vector>

#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/model/compensation.h"
#include "tests/bench/benchmark_targets.h"

namespace hexbench::sim {
namespace {


ModelOptions atThirty() {
  ModelOptions o;
  o.elevation = 30.0 * units::kDeg;
  return o;
}

void BM_CompensateCold(benchmark::State& state) {
  const CompliantModel model(loadHexapodConfig(bench::scenarioFile("hexapod.yaml")), atThirty());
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
  const CompliantModel model(loadHexapodConfig(bench::scenarioFile("hexapod.yaml")), atThirty());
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

// What a 19-elevation table is: at each elevation a model, the compensated command, its offset
// read through the rigid kinematics; then one polynomial per axis for the orders 1 to 4.
void BM_ElevationTable19(benchmark::State& state) {
  const HexapodConfig config = loadHexapodConfig(bench::scenarioFile("hexapod.yaml"));
  double x0 = 0.0;
  for (auto _ : state) {
    std::vector<double> elevations;
    std::array<std::vector<double>, 6> offsets;
    for (int k = 0; k <= 18; ++k) {
      ModelOptions o;
      o.elevation = 5.0 * k * units::kDeg;
      const CompliantModel model(config, o);
      ModelWorkspace workspace(model);
      const kinematics::Pose home = model.geometry().homePose();
      const CompensatedCommand c = compensate(workspace, home);
      if (!c.converged) state.SkipWithError(c.message.c_str());
      const kinematics::Vector6d offset = rigidPoseOf(model, c.motor_angles, home) - home;
      elevations.push_back(5.0 * k);
      for (int a = 0; a < 6; ++a) offsets[std::size_t(a)].push_back(offset[a]);
    }
    for (int order = 1; order <= 4; ++order)
      for (int a = 0; a < 6; ++a) x0 = fitPolynomial(elevations, offsets[std::size_t(a)], order)[0];
  }
  benchmark::DoNotOptimize(x0);
}
BENCHMARK(BM_ElevationTable19)->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hexbench::sim

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(argc, argv,
                                         {{"BM_CompensateCold", 10e-3, "a compensated command from cold"},
                                          {"BM_CompensateWarm", 2e-3, "a compensated command along a trajectory"},
                                          {"BM_ElevationTable19", 0.5, "a 19-elevation table with its fits"}});
}
