// Speed of the compliant model's static solver. Targets: one equilibrium solve with a
// reused Jacobian ≤ 0.5 ms median; from cold (Jacobian rebuilt) ≤ 1.5 ms; the table3 scenario
// ≤ 1 s. Beside them, on the same pose, Simbody's LocalEnergyMinimizer and damped dynamic
// settling, each with the accuracy it reached against the Newton solution (counters
// "error_m" and "error_rad").
#include <cmath>
#include <stdexcept>

#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/model/compliant_model.h"
#include "sim/model/model_comparison.h"
#include "sim/app/runner.h"
#include "sim/kinds/scenario.h"
#include "tests/bench/benchmark_targets.h"

namespace hexbench::sim {
namespace {


// Commands within ±6 mm and ±0.6° of home: component k of command n is home + amplitude·sin(1 + 6n + k),
// a sequence without a random generator, so that tests/bench/python_benchmark.py solves the same
// commands from Python.
std::vector<kinematics::Pose> commands(const kinematics::HexapodGeometry& g, int count) {
  std::vector<kinematics::Pose> poses;
  for (int n = 0; n < count; ++n) {
    kinematics::Pose p = g.homePose();
    for (int k = 0; k < 6; ++k) p[k] += (k < 3 ? 6e-3 : 0.6 * units::kDeg) * std::sin(1.0 + 6.0 * n + k);
    poses.push_back(p);
  }
  return poses;
}

void BM_SolveReusedJacobian(benchmark::State& state) {
  CompliantModel model(loadHexapodConfig(bench::scenarioFile("hexapod.yaml")));
  ModelWorkspace workspace(model);
  const auto poses = commands(model.geometry(), 50);
  std::vector<kinematics::Vector6d> motors;
  for (const auto& p : poses) motors.push_back(model.motorAngles(p, true));
  workspace.solve(motors[0], poses[0]);  // builds the Jacobian once
  std::size_t i = 0;
  int builds = 0, iterations = 0;
  for (auto _ : state) {
    const StaticSolution s = workspace.solve(motors[i], poses[i]);
    if (!s.converged()) state.SkipWithError("a solve did not converge");
    builds += s.jacobian_builds;
    iterations += s.iterations;
    i = (i + 1) % poses.size();
  }
  state.counters["jacobian_builds_per_solve"] = double(builds) / double(state.iterations());
  state.counters["iterations_per_solve"] = double(iterations) / double(state.iterations());
}
BENCHMARK(BM_SolveReusedJacobian)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_SolveCold(benchmark::State& state) {
  CompliantModel model(loadHexapodConfig(bench::scenarioFile("hexapod.yaml")));
  ModelWorkspace workspace(model);
  const auto poses = commands(model.geometry(), 10);
  std::size_t i = 0;
  for (auto _ : state) {
    workspace.forgetJacobian();
    const StaticSolution s = workspace.solve(model.motorAngles(poses[i], true), poses[i]);
    if (!s.converged()) state.SkipWithError("a solve did not converge");
    i = (i + 1) % poses.size();
  }
}
BENCHMARK(BM_SolveCold)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

// The accuracy of another method on the first command, against the Newton solution.
void recordError(benchmark::State& state, const kinematics::Pose& pose, const kinematics::Pose& reference) {
  state.counters["error_m"] = (pose.head<3>() - reference.head<3>()).cwiseAbs().maxCoeff();
  state.counters["error_rad"] = (pose.tail<3>() - reference.tail<3>()).cwiseAbs().maxCoeff();
}

// The default model at the first benchmark command, with its Newton solution as the reference.
struct Comparison {
  CompliantModel model{loadHexapodConfig(bench::scenarioFile("hexapod.yaml"))};
  ModelWorkspace workspace{model};
  kinematics::Pose pose = commands(model.geometry(), 1)[0];
  kinematics::Vector6d motors = model.motorAngles(pose, true);
  kinematics::Pose newton = workspace.solve(motors, pose).pose;
};

void BM_LocalEnergyMinimizer(benchmark::State& state) {
  Comparison c;
  ModelWorkspace& workspace = c.workspace;
  const kinematics::Pose& pose = c.pose;
  const kinematics::Vector6d& motors = c.motors;
  const kinematics::Pose& newton = c.newton;
  kinematics::Pose result;
  const double tolerance = 1.0 / std::pow(10.0, double(state.range(0)));
  bool failed = false;
  for (auto _ : state) {  // one iteration (Iterations(1))
    try {
      result = comparison::minimizeEnergy(workspace, motors, pose, tolerance);
    } catch (const std::runtime_error& e) {
      // The finding this benchmark shows (docs/simbody-traps.md): the minimizer's line search
      // fails at tight tolerances. Said in the label, not a broken benchmark.
      failed = true;
      state.SetLabel(e.what());
    }
  }
  state.counters["failed"] = failed ? 1.0 : 0.0;
  if (!failed) recordError(state, result, newton);
}
// Tolerance 1e-2, 1e-3 and 1e-5.
BENCHMARK(BM_LocalEnergyMinimizer)->Unit(benchmark::kMillisecond)->Iterations(1)->Arg(2)->Arg(3)->Arg(5);

void BM_DampedSettling(benchmark::State& state) {
  Comparison c;
  kinematics::Pose result;
  for (auto _ : state) result = comparison::settle(c.workspace, c.motors, c.pose, 1.0);
  recordError(state, result, c.newton);
}
BENCHMARK(BM_DampedSettling)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Table3Scenario(benchmark::State& state) {
  for (auto _ : state) {
    const Scenario s = loadScenario(bench::scenarioFile("table3.yaml"));
    const ResultSet r = s.job->run();
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Table3Scenario)->Unit(benchmark::kMillisecond)->Repetitions(3)->ReportAggregatesOnly(true);

// The whole default suite, as `hexbench run scenarios --jobs N` runs it (one model per worker).
void suite(benchmark::State& state, int jobs) {
  // A smoke run: the table3 scenario alone.
  const std::vector<std::string> files =
      bench::smokeOr(expandScenarioPaths({bench::scenarioFolder()}), std::vector<std::string>{bench::scenarioFile("table3.yaml")});
  RunOptions options;
  options.jobs = jobs;
  options.out_dir = "/tmp/hexbench_suite_benchmark_" + std::to_string(jobs);
  for (auto _ : state) {
    const std::vector<ScenarioOutcome> outcomes = runScenarios(files, options);
    for (const ScenarioOutcome& o : outcomes)
      if (!o.ok) state.SkipWithError(("scenario failed: " + o.name).c_str());
  }
}
void BM_SuiteOneJob(benchmark::State& state) { suite(state, 1); }
void BM_SuiteTwoJobs(benchmark::State& state) { suite(state, 2); }
BENCHMARK(BM_SuiteOneJob)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_SuiteTwoJobs)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hexbench::sim

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(argc, argv,
                                         {{"BM_SolveReusedJacobian", 0.5e-3, "warm solve"},
                                          {"BM_SolveCold", 1.5e-3, "cold solve (issue 14: 1.5 ms, 3.4 ms before the grouped Jacobian)"},
                                          {"BM_Table3Scenario", 1.0, "the table3 scenario"}},
                                         {{"BM_SuiteOneJob", "BM_SuiteTwoJobs", 1.6, "--jobs 2 on the suite"}});
}
