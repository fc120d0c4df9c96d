// Speed of the kinematics library. Targets: inverse kinematics with the passive-spiral
// correction ≤ 0.5 µs per pose; forward kinematics from home to a 6 mm / 0.6° pose, converged
// to 1e-12 m, ≤ 10 µs.
#include "kinematics/forward_kinematics.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/jacobian.h"
#include "kinematics/limits.h"
#include "kinematics/stiffness.h"
#include "tests/bench/benchmark_targets.h"
#include "tests/kinematics/reference_geometry.h"

namespace hexbench::kinematics {
namespace {

Pose farPose(const HexapodGeometry& g) {
  Pose pose = g.homePose();
  pose.head<3>() += Eigen::Vector3d(6e-3, 6e-3, 6e-3);
  pose.tail<3>() += Eigen::Vector3d::Constant(0.6 * units::kDeg);
  return pose;
}

void BM_InverseKinematicsWithSpiral(benchmark::State& state) {
  const HexapodGeometry g = testing::referenceGeometry();
  Pose pose = farPose(g);
  for (auto _ : state) {
    benchmark::DoNotOptimize(pose);
    InverseKinematics ik = solveInverseKinematics(g, pose);
    benchmark::DoNotOptimize(ik);
  }
}
BENCHMARK(BM_InverseKinematicsWithSpiral)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_LegLengths(benchmark::State& state) {
  const HexapodGeometry g = testing::referenceGeometry();
  Pose pose = farPose(g);
  for (auto _ : state) {
    benchmark::DoNotOptimize(pose);
    Vector6d lengths = legLengths(g, pose);
    benchmark::DoNotOptimize(lengths);
  }
}
BENCHMARK(BM_LegLengths)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_IkHingeAnglesAndLimits(benchmark::State& state) {
  const HexapodGeometry g = testing::referenceGeometry();
  Pose pose = farPose(g);
  for (auto _ : state) {
    benchmark::DoNotOptimize(pose);
    LimitReport report = checkLimits(g, pose);
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_IkHingeAnglesAndLimits)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_ForwardKinematicsFromHome(benchmark::State& state) {
  const HexapodGeometry g = testing::referenceGeometry();
  const Vector6d lengths = legLengths(g, farPose(g));
  ForwardKinematicsOptions options;
  options.length_tolerance = 1e-13;  // leaves the pose within 1e-12 m (tests/kinematics)
  for (auto _ : state) {
    ForwardKinematicsResult fk = solveForwardKinematics(g, lengths, options);
    if (!fk.converged()) state.SkipWithError("forward kinematics did not converge");
    benchmark::DoNotOptimize(fk);
  }
}
BENCHMARK(BM_ForwardKinematicsFromHome)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_StiffnessAtOrigin(benchmark::State& state) {
  const HexapodGeometry g = testing::referenceGeometry();
  const Vector6d k = Vector6d::Constant(legAxialStiffness(3.15e8));
  for (auto _ : state) {
    StiffnessSummary s = stiffnessAt(g, g.homePose(), k, Eigen::Vector3d::Zero());
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_StiffnessAtOrigin)->Repetitions(5)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace hexbench::kinematics

int main(int argc, char** argv) {
  return hexbench::bench::runWithTargets(
      argc, argv,
      {{"BM_InverseKinematicsWithSpiral", 0.5e-6, "IK; the paper reports < 50 ms"},
       {"BM_ForwardKinematicsFromHome", 10e-6, "FK from home"}});
}
