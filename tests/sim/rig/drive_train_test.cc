#include "sim/rig/drive_train.h"

#include <gmock/gmock.h>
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

TEST(DriveTrain, InvalidParametersAreRejectedWithTheirValues) {
  using ::testing::HasSubstr;
  using ::testing::ThrowsMessage;
  DriveTrainParameters p;
  p.harmonic_ratio = 0.0;
  EXPECT_THAT([&] { DriveTrain{p}; }, ThrowsMessage<std::invalid_argument>(HasSubstr("ratio 0, pitch 0.000159155 m/rad")));
  p = DriveTrainParameters{};
  p.pitch = 0.0;
  EXPECT_THAT([&] { DriveTrain{p}; }, ThrowsMessage<std::invalid_argument>(HasSubstr("screw pitch finite and not zero")));
  p = DriveTrainParameters{};
  p.dead_band_counts = -1;
  EXPECT_THAT([&] { DriveTrain{p}; }, ThrowsMessage<std::invalid_argument>(HasSubstr("band -1 counts")));
}

// A negative pitch is a left-handed screw: it runs, and the active length keeps its sign rule
// (−pitch × screw angle, eqs. 6 and 13) whichever the hand.
TEST(DriveTrain, ALeftHandedScrewIsADriveOfItsOwn) {
  DriveTrainParameters p;
  p.pitch = -p.pitch;
  const DriveTrain d(p);
  EXPECT_DOUBLE_EQ(d.activeLength(1.0), -p.pitch);
  EXPECT_DOUBLE_EQ(d.screwAngle(d.activeLength(0.3)), 0.3);
}

// The counts `hexbench ik --motor` prints are the encoder targets the drive's own loop aims for.
TEST(DriveTrain, EncoderCountsAreTheLoopsTargets) {
  DriveTrainParameters p;
  p.encoder_counts_per_rev = 4096;
  DriveTrain d(p);
  for (const double screw : {0.0, 0.01, -0.37, 12.5}) {
    ASSERT_TRUE(d.encoderCounts(screw).has_value());
    EXPECT_EQ(d.move(screw).encoder, *d.encoderCounts(screw)) << screw;
    EXPECT_DOUBLE_EQ(d.motorAngle(screw), p.harmonic_ratio * screw);
  }
  p.encoder_counts_per_rev = 0;
  EXPECT_FALSE(DriveTrain(p).encoderCounts(1.0).has_value());
}

}  // namespace
}  // namespace hexbench::sim
