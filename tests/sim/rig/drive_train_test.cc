#include "sim/rig/drive_train.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexbench::sim {
namespace {

// The default chain of the issue: lead 1 mm, harmonic drive 100:1, 10000 counts per motor turn
// gives 1 nm of leg per count.
DriveTrainParameters quantised() {
  DriveTrainParameters p;
  p.encoder_counts_per_rev = 10000;
  return p;
}

double length(const DriveTrainParameters& p, double screw_angle) { return screw_angle * p.pitch; }
double angle(const DriveTrainParameters& p, double leg_length) { return leg_length / p.pitch; }

TEST(DriveTrain, EverySourceOffPassesTheAngleThrough) {
  const DriveTrainParameters p;
  DriveTrain d(p);
  for (double wanted : {0.0, 1.0, -3.5, 18.85, 18.8500001}) {
    EXPECT_DOUBLE_EQ(d.move(wanted).model_angle, wanted);
  }
}

TEST(DriveTrain, OneNanometrePerCount) {
  const DriveTrainParameters p = quantised();
  EXPECT_NEAR(DriveTrain(p).lengthPerCount(), 1e-9, 1e-24);  // measured exactly 0; the tolerance allows for rounding of the value
}

TEST(DriveTrain, StepsBelowOneCountAreNotResolvedAndSeveralCountsAre) {
  const DriveTrainParameters p = quantised();
  DriveTrain d(p);
  d.move(0.0);
  // 0.4 nm rounds to zero counts: nothing moves.
  EXPECT_EQ(d.move(angle(p, 0.4e-9)).encoder, 0);
  EXPECT_NEAR(length(p, d.state().model_angle), 0.0, 1e-18);
  // 5.3 nm is five counts: the leg moves 5 nm, the rest is the quantisation error.
  EXPECT_EQ(d.move(angle(p, 5.3e-9)).encoder, 5);
  EXPECT_NEAR(length(p, d.state().model_angle), 5e-9, 1e-18);  // measured exactly 0; the tolerance allows for rounding of the value
}

TEST(DriveTrain, DeadBandStopsShortOnTheApproachSide) {
  DriveTrainParameters p = quantised();
  p.dead_band_counts = 2;
  DriveTrain d(p);
  EXPECT_EQ(d.move(angle(p, 100e-9)).encoder, 98);   // from below
  EXPECT_EQ(d.move(angle(p, 50e-9)).encoder, 52);    // from above
  EXPECT_EQ(d.move(angle(p, 51e-9)).encoder, 52);    // already inside the band: no move
}

TEST(DriveTrain, LostMotionMakesTheApproachDirectionMatter) {
  DriveTrainParameters p;
  p.lost_motion = 1e-3;  // rad at the screw: 0.16 um of leg
  DriveTrain d(p);
  const double up = d.move(1.0).model_angle;     // approached from below
  d.move(2.0);
  const double down = d.move(1.0).model_angle;   // approached from above
  EXPECT_NEAR(down - up, p.lost_motion, 1e-15);  // the bidirectional repeatability error; measured 1.1e-16 (rounding)
}

TEST(DriveTrain, StickSlipSwallowsMovesBelowTheSmallestStep) {
  DriveTrainParameters p;
  p.smallest_step = 10e-9;
  DriveTrain d(p);
  d.move(angle(p, 1e-6));
  // measured 2.1e-22 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(length(p, d.move(angle(p, 1e-6 + 5e-9)).model_angle), 1e-6, 3e-21);
  EXPECT_NEAR(length(p, d.move(angle(p, 1e-6 + 20e-9)).model_angle), 1e-6 + 20e-9, 1e-18);  // measured exactly 0; the tolerance allows for rounding of the value
}

TEST(DriveTrain, LeadErrorAndThermalExpansionChangeTheLengthNotTheTurn) {
  DriveTrainParameters p;
  p.lead_error_cumulative = 1e-4;  // 100 um/m
  p.thermal_expansion = 7.4e-6;    // steel leg of 0.65 m: 11.5e-6/K · 0.65 m
  DriveTrain d(p);
  const DriveState& s = d.move(angle(p, 5e-3), 2.0);
  EXPECT_DOUBLE_EQ(s.screw, angle(p, 5e-3));
  // The lead error scales the screw's travel; the thermal growth lengthens the leg, which in the
  // model is a smaller screw angle (active length = −pitch·θ). measured 6.6e-19 (rounding),
  // about a tenth of the tolerance
  EXPECT_NEAR(length(p, s.model_angle) - 5e-3, 1e-4 * 5e-3 - 7.4e-6 * 2.0, 7e-18);
}

TEST(DriveTrain, InvalidParametersAreRejected) {
  DriveTrainParameters p;
  p.harmonic_ratio = 0.0;
  EXPECT_THROW(DriveTrain{p}, std::invalid_argument);
  p = DriveTrainParameters{};
  p.dead_band_counts = -1;
  EXPECT_THROW(DriveTrain{p}, std::invalid_argument);
}

}  // namespace
}  // namespace hexbench::sim
