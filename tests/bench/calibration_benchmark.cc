// Speed of a calibration (issue 28). Target: 36 joint centres, the platform origin and the
// payload's centre of mass (42 coordinates), the six legs' home zeros and the twelve hinges' axial
// stiffnesses (60 parameters) fitted to 60 six-DOF poses with the payload at three elevations,
// in at most 10 s on one core, from the nominal model (the Jacobian at the start, every
// Levenberg–Marquardt step and the covariance).
#include <cstdio>

#include "common/random.h"
#include "tests/bench/benchmark_targets.h"
#include "tests/sim/calibration/calibration_fixture.h"

namespace hexbench::sim::calibration {
namespace {

void BM_Calibrate60From60Poses(benchmark::State& state) {
  const testing::Fixture f(bench::scenarioFile("hexapod.yaml"));
  std::vector<Parameter> parameters = f.eachOf(
      {"geometry.joints.base_mm[*][*]", "geometry.joints.platform_mm[*][*]", "geometry.joints.platform_origin_mm[*]"}, 0.05);
  for (const Parameter& p : f.eachOf({"payload.center_of_mass_mm[*]"}, 2.0)) parameters.push_back(p);
  for (const Parameter& p : f.eachOf({"legs[*].actuator.length_offset_mm"}, 0.02)) parameters.push_back(p);
  for (const char* side : {"hinge_base", "hinge_platform"})
    for (const Parameter& p : f.eachOf({std::string("legs[*].") + side + ".axial_stiffness_N_per_m"}, 3e7)) parameters.push_back(p);
  const int per_elevation = bench::smokeOr(20, 2);
  std::vector<Measurement> measurements;
  int n = 0;
  for (double elevation : {90.0, 50.0, 10.0})
    for (const kinematics::Pose& pose : testing::Fixture::poses(per_elevation, std::uint64_t(elevation)))
      measurements.push_back(f.at(MeasurementKind::kPose, pose, elevation, "pose " + std::to_string(++n)));
  const Predictor nominal(f.builder(parameters), parameters, measurements);
  // A built hexapod: every parameter one prior σ from its mean, alternating in sign.
  Eigen::VectorXd truth = nominal.priorMean();
  for (Eigen::Index k = 0; k < truth.size(); ++k) truth[k] += (k % 2 ? 1.0 : -1.0) * nominal.priorSigma()[k];
  const Prediction at = nominal.predict(truth, false);
  if (!at.ok()) {
    state.SkipWithError(at.failures.front().c_str());
    return;
  }
  RandomStream rng(28, 0);
  const Predictor data = nominal.withMeasured(withNoise(nominal, at.values, [&] { return rng.normal(); }));
  FitResult r;
  for (auto _ : state) {
    r = fit(data);
    if (!r.converged) state.SkipWithError(r.message.c_str());
  }
  state.counters["parameters"] = double(parameters.size());
  state.counters["measured_numbers"] = double(data.offsets().back());
  state.counters["iterations"] = r.iterations;
  state.counters["identified"] = r.identifiability.identified;
}
BENCHMARK(BM_Calibrate60From60Poses)->Unit(benchmark::kSecond)->Iterations(1)->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hexbench::sim::calibration

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(argc, argv,
                                         {{"BM_Calibrate60From60Poses", 10.0,
                                           "60 parameters from 60 six-DOF poses under load at 3 elevations (issue 28)"}});
}
