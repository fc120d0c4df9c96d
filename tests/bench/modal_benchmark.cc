// Speed of the modal analysis (issue 16). Targets: the modes at one pose, the equilibrium solve
// from cold included, ≤ 20 ms; a frequency response (compliance and transmissibility) at 500
// frequencies after the modes ≤ 50 ms.
#include <cmath>

#include "sim/config/hexapod_reader.h"
#include "sim/model/compliant_model.h"
#include "sim/model/modal.h"
#include "tests/bench/benchmark_targets.h"

namespace hexbench::sim {
namespace {


// A new model and workspace, the cold equilibrium of the home command, the linearization and
// the eigenproblem: what the modes kind does for one pose.
void BM_ModesAtOnePose(benchmark::State& state) {
  const HexapodConfig config = loadHexapodConfig(bench::scenarioFile("hexapod.yaml"));
  const CompliantModel model(config);
  const kinematics::Pose home = model.geometry().homePose();
  const kinematics::Vector6d motors = model.motorAngles(home, true);
  double first = 0.0;
  for (auto _ : state) {
    ModelWorkspace workspace(model);
    if (!workspace.solve(motors, home).converged()) state.SkipWithError("the equilibrium did not converge");
    const ModalAnalysis modal = modalAnalysis(workspace.linearize(), model.geometry().characteristicLength());
    first = modal.modes.front().frequency;
  }
  state.counters["first_mode_Hz"] = first;
}
BENCHMARK(BM_ModesAtOnePose)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_FrequencyResponse500(benchmark::State& state) {
  const CompliantModel model(loadHexapodConfig(bench::scenarioFile("hexapod.yaml")));
  ModelWorkspace workspace(model);
  const kinematics::Pose home = model.geometry().homePose();
  if (!workspace.solve(model.motorAngles(home, true), home).converged()) state.SkipWithError("no equilibrium");
  const ModalAnalysis modal = modalAnalysis(workspace.linearize(), model.geometry().characteristicLength());
  ModalDamping damping;
  damping.ratio = 0.02;
  double sum = 0.0;
  for (auto _ : state) {
    for (int j = 0; j < 500; ++j) {
      const double f = 5.0 * std::pow(200.0, j / 499.0);
      sum += std::abs(complianceAt(modal, damping, f, Eigen::Vector3d(0, 0, 0.3))(0, 0));
      sum += std::abs(transmissibility(modal, damping, f)(0, 0));
    }
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_FrequencyResponse500)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hexbench::sim

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(argc, argv,
                                         {{"BM_ModesAtOnePose", 20e-3, "modes at one pose, equilibrium included"},
                                          {"BM_FrequencyResponse500", 50e-3, "a frequency response at 500 frequencies"}});
}
