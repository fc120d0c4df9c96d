#include "sim/rig/positioning_rig.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "kinematics/inverse_kinematics.h"
#include "common/units.h"
#include "sim/rig/reading_statistics.h"
#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

// Seven one-step segments along x, as the resolution scenario runs them; returns st'.
StepEstimate stepTest(const ErrorSources& sources, double step, std::uint64_t seed = 1) {
  PositioningRig rig(loadHexapodConfig(kHexapod), sources, SensorParameters{}, seed);
  const Pose home = rig.geometry().homePose();
  Pose start = home;
  start[0] -= 20 * step;
  rig.command(start, 1.0);
  const double baseline = mean(rig.read(rig.command(home, 1.0), 0, 1.0));
  std::vector<std::vector<double>> segments;
  std::vector<double> theoretical;
  for (int j = 1; j <= 7; ++j) {
    Pose target = home;
    target[0] += j * step;
    std::vector<double> r = rig.read(rig.command(target, 1.0), 0, 2.0);
    for (double& v : r) v -= baseline;
    segments.push_back(r);
    theoretical.push_back(j * step);
  }
  return estimateStep(segments, theoretical, step);
}

TEST(PositioningRig, EachLegHasItsOwnDrive) {
  // Leg 5's encoder with 50 counts per motor turn (0.2 um of leg per count), the others the
  // shared 10000; only quantisation on. The pose the rig reaches is the compliant model's for
  // each leg's screw angle rounded to that leg's own count, computed here from the drive
  // parameters (not by a DriveTrain).
  HexapodConfig config = loadHexapodConfig(kHexapod);
  DriveTrainParameters coarse = config.drive;
  coarse.encoder_counts_per_rev = 50;
  config.legs[4].drive = coarse;
  ErrorSources sources = ErrorSources::none();
  sources.quantisation = true;
  PositioningRig rig(config, sources, SensorParameters{}, 1);
  Pose target = rig.geometry().homePose();
  target[0] += 3.3e-6;
  target[5] += 2e-6;
  const Pose reached = rig.command(target, 0.0);
  const CompliantModel model(config);
  ModelWorkspace workspace(model);
  kinematics::Vector6d screws = model.motorAngles(target, true);
  const double unrounded = screws[4];
  for (int i = 0; i < 6; ++i) {
    const DriveTrainParameters& d = config.legDrive(i);
    const double per_count = 2.0 * units::kPi / d.encoder_counts_per_rev;
    screws[i] = std::round(d.harmonic_ratio * screws[i] / per_count) * per_count / d.harmonic_ratio;
  }
  const StaticSolution expected = workspace.solve(screws, target);
  ASSERT_TRUE(expected.converged()) << expected.message;
  // Measured 0 (the same solve from the same angles); 1e-15 m or rad allows a different path.
  EXPECT_LT((reached - expected.pose).cwiseAbs().maxCoeff(), 1e-15);
  // Against the same rig with every leg's encoder fine, leg 5's rounding to its 0.2 um count
  // moves the platform by the same order (the sag under the payload is the same in both):
  // measured 4.4e-8 m of leg and 2.6e-8 m of platform.
  const double leg_error = std::abs(screws[4] - unrounded) * kinematics::signedPitch(rig.geometry().actuator(4));
  PositioningRig fine(loadHexapodConfig(kHexapod), sources, SensorParameters{}, 1);
  const double moved = (reached - fine.command(target, 0.0)).head<3>().cwiseAbs().maxCoeff();
  EXPECT_GT(leg_error, 2e-8);
  EXPECT_GT(moved, 0.1 * leg_error);
  std::printf("own drive: reached vs rounded by hand %.3g; leg 5 rounded by %.3g m, the platform moved %.3g m\n",
              (reached - expected.pose).cwiseAbs().maxCoeff(), leg_error, moved);
}

TEST(PositioningRig, EverySourceOffResolvesTheStepWithinTheSensorResolution) {
  const StepEstimate e = stepTest(ErrorSources::none(), 0.3e-6);
  // Left: the sensor's 0.03 um quantisation and the compliant model's own small error.
  EXPECT_NEAR(e.step, 0.3e-6, 0.03e-6);  // a stated bound; measured 5e-23
  EXPECT_EQ(e.rejected, 0);
}

TEST(PositioningRig, QuantisationAloneHidesStepsBelowOneCount) {
  // 1 nm of leg per count; the platform's own position is compared (no sensor in between).
  ErrorSources only = ErrorSources::none();
  only.quantisation = true;
  auto reached = [&](double step) {
    PositioningRig rig(loadHexapodConfig(kHexapod), only, SensorParameters{}, 1);
    const Pose home = rig.geometry().homePose();
    std::vector<double> x;
    for (int j = 1; j <= 7; ++j) {
      Pose target = home;
      target[0] += j * step;
      x.push_back(rig.command(target, 0.0)[0] - home[0]);
    }
    return x;
  };
  // 0.2 nm steps move each leg by about 0.1 nm: most steps change no encoder target, and the
  // platform stays where it was.
  const std::vector<double> sub = reached(0.2e-9);
  int unchanged = 0;
  // "Unchanged" to the solver's tolerance: the same screw angles solved from different guesses.
  for (std::size_t j = 1; j < sub.size(); ++j) unchanged += std::abs(sub[j] - sub[j - 1]) < 1e-13 ? 1 : 0;
  EXPECT_GE(unchanged, 4);
  // 50 nm steps (about 27 counts on each leg) all come through, each within a couple of counts.
  const std::vector<double> several = reached(50e-9);
  // a stated bound; measured 6.2e-10
  for (std::size_t j = 0; j < several.size(); ++j) EXPECT_NEAR(several[j], 50e-9 * double(j + 1), 2e-9) << j;
}

TEST(PositioningRig, RepeatabilityGrowsWithLostMotionAndThermalDrift) {
  auto spreadAtZero = [](const HexapodConfig& config, const ErrorSources& sources, const SensorParameters& sensors) {
    PositioningRig rig(config, sources, sensors, 3);
    const Pose home = rig.geometry().homePose();
    std::vector<double> zero;
    for (int c = 0; c < 4; ++c) {
      for (const double offset : {-0.5e-3, 0.0, 0.5e-3, 0.0}) {
        Pose target = home;
        target[0] += offset;
        const double r = mean(rig.read(rig.command(target, 5.0), 0, 1.0));
        if (offset == 0.0) zero.push_back(r);
      }
    }
    const auto [lo, hi] = std::minmax_element(zero.begin(), zero.end());
    return 0.5 * (*hi - *lo);
  };
  HexapodConfig config = loadHexapodConfig(kHexapod);
  ErrorSources lost = ErrorSources::none();
  lost.lost_motion = true;
  SensorParameters sensors;
  sensors.resolution = 0.0;  // read nanometres exactly
  config.drive.lost_motion = 20 * units::kArcsec;
  const double small = spreadAtZero(config, lost, sensors);
  config.drive.lost_motion = 200 * units::kArcsec;
  const double large = spreadAtZero(config, lost, sensors);
  EXPECT_GT(small, 0.0);
  // the spread is linear in the lost motion; measured 7.0e-9 (rounding), about a tenth of the
  // tolerance
  EXPECT_NEAR(large / small, 10.0, 1e-7);
  ErrorSources thermal = ErrorSources::none();
  thermal.thermal_drift = true;
  SensorParameters slow = sensors, fast = sensors;
  slow.thermal_drift_rate = 1e-5;
  fast.thermal_drift_rate = 1e-4;
  const double drift_slow = spreadAtZero(config, thermal, slow);
  const double drift_fast = spreadAtZero(config, thermal, fast);
  EXPECT_GT(drift_fast, 5.0 * drift_slow);
}

TEST(PositioningRig, MagneticScaleReadsLegsAndTightensHoming) {
  HexapodConfig config = loadHexapodConfig(kHexapod);
  ErrorSources homing_only = ErrorSources::none();
  homing_only.homing = true;
  // Where home is reached with the homing error, against where it is reached without (the
  // difference removes the sag under gravity).
  auto homeError = [&](const HexapodConfig& c) {
    PositioningRig rig(c, homing_only, SensorParameters{}, 5), ideal(c, ErrorSources::none(), SensorParameters{}, 5);
    const Pose home = rig.geometry().homePose();
    return (rig.command(home, 0.0) - ideal.command(home, 0.0)).head<3>().cwiseAbs().maxCoeff();
  };
  const double without_scale = homeError(config);
  config.magnetic_scale_resolution = 0.1e-6;
  const double with_scale = homeError(config);
  EXPECT_GT(without_scale, 0.1e-6);  // 1 um (1 sigma) hall switch
  EXPECT_LT(with_scale, 0.2e-6);     // within the scale's 0.1 um on every leg; a stated bound; measured 4.0e-8
  PositioningRig rig(config, homing_only, SensorParameters{}, 5);
  Pose pose = rig.geometry().homePose();
  pose[2] += 1e-3;
  const std::vector<double> legs = rig.readScales(pose);
  ASSERT_EQ(legs.size(), 6u);
  const kinematics::Vector6d exact = kinematics::legLengths(rig.geometry(), pose);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(legs[std::size_t(i)], exact[i] - rig.geometry().homeLength(i), 0.05e-6 + 1e-15);  // half a step
    EXPECT_NEAR(std::remainder(legs[std::size_t(i)], 0.1e-6), 0.0, 1e-15);  // on the scale's grid
  }
}

TEST(PositioningRig, ReadingsBeyondHalfTheSensorRangeAreCounted) {
  SensorParameters sensors;
  sensors.range = 2e-3;   // ±1 mm about the home reading
  sensors.lever = 0.3;    // rotations read as H = R·tan(angle)
  PositioningRig rig(loadHexapodConfig(kHexapod), ErrorSources::none(), sensors, 1);
  Pose pose = rig.geometry().homePose();
  pose[0] += 0.9e-3;
  rig.read(pose, 0, 0.1);  // 10 readings at 100 Hz, inside
  EXPECT_EQ(rig.outOfRangeReadings(), 0);
  pose[0] += 0.2e-3;
  rig.read(pose, 0, 0.1);  // 1.1 mm: outside
  EXPECT_EQ(rig.outOfRangeReadings(), 10);
  Pose turned = rig.geometry().homePose();
  turned[5] += 1250.0 * units::kArcsec;  // H = 0.3 m · tan(1250") = 1.82 mm
  rig.read(turned, 5, 0.1);
  EXPECT_EQ(rig.outOfRangeReadings(), 20);
}

TEST(PositioningRig, SameSeedSameReadings) {
  const StepEstimate a = stepTest(ErrorSources{}, 0.3e-6, 9), b = stepTest(ErrorSources{}, 0.3e-6, 9);
  EXPECT_EQ(a.step, b.step);
  EXPECT_EQ(a.sigma, b.sigma);
  EXPECT_NE(stepTest(ErrorSources{}, 0.3e-6, 10).step, a.step);
}

TEST(PositioningRig, UnknownErrorSourceIsRejected) {
  ErrorSources s;
  EXPECT_THAT([&] { s.set("gremlins", false); }, ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("unknown error source 'gremlins'")));
}

}  // namespace
}  // namespace hexbench::sim
