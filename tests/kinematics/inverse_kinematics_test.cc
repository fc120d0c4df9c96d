#include "kinematics/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/kinematics/reference_geometry.h"

namespace hexbench::kinematics {
namespace {

using testing::RandomPoses;
using testing::referenceActuator;
using testing::referenceGeometry;
using testing::referenceSymmetric;
using units::kDeg;
using units::kPi;

Eigen::Matrix3d Rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d Ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

// Orientation of a leg half hanging from an ideal universal joint whose frame is R_BH (x = the
// joint's fixed axis, z = the leg's neutral direction): the half is turned about x, then about
// its own y, until its z axis lies along the leg direction u_B.
Eigen::Matrix3d universalJointChain(const Eigen::Matrix3d& R_BH, const Eigen::Vector3d& u_B) {
  const Eigen::Vector3d u_H = R_BH.transpose() * u_B;  // = Rx(a)·Ry(b)·z
  const double b = std::asin(u_H.x());
  const double a = std::atan2(-u_H.y(), u_H.z());
  return R_BH * Rx(a) * Ry(b);
}

// δL2 built without eqs. 8–12: orient the lower half by the universal-joint chain from the base
// and the upper half by the chain from the platform, read their relative turn about the leg
// axis, and let the thread turn it into length: the upper half (nut) turning by ψ about l
// relative to the lower half (screw) advances by ψ·P/2π along l for a right-hand thread.
double passiveLengthFromJointChains(const HexapodGeometry& g, const Pose& pose, int i, double hand) {
  const Transform X = transformFromPose(pose);
  const Eigen::Vector3d u = (X.p_BoPo_B + X.R_BP * g.p_PoAi_P(i) - g.p_BoBi_B(i)).normalized();
  const Eigen::Matrix3d R_B_lower = universalJointChain(g.R_BHb(i), u);
  const Eigen::Matrix3d R_B_upper = universalJointChain(X.R_BP * g.R_PHp(i), u);
  const Eigen::Matrix3d R_lower_upper = R_B_lower.transpose() * R_B_upper;
  EXPECT_NEAR(R_lower_upper(2, 2), 1.0, 1e-14);  // both z axes lie on the leg; measured 6.7e-16 (rounding)
  const double psi = std::atan2(R_lower_upper(1, 0), R_lower_upper(0, 0));
  return hand * psi / (2.0 * kPi) * g.actuator(0).screw_lead;
}

TEST(InverseKinematics, HomeHasEqualLegsAndNoSpiral) {
  const HexapodGeometry g = referenceGeometry();
  const InverseKinematics ik = solveInverseKinematics(g, g.homePose());
  for (const LegState& leg : ik.legs) {
    EXPECT_NEAR(leg.length, ik.legs[0].length, 1e-15);  // measured 1.1e-16 (rounding)
    EXPECT_EQ(leg.delta_length, 0.0);
    EXPECT_EQ(leg.passive_rotation, 0.0);
    EXPECT_EQ(leg.active_length, 0.0);
  }
}

TEST(InverseKinematics, VerticalMoveLengthensEveryLegByTheSameAmountWithoutSpiral) {
  const HexapodGeometry g = referenceGeometry();
  Pose pose = g.homePose();
  pose[2] += 6e-3;
  const InverseKinematics ik = solveInverseKinematics(g, pose);
  const double L0 = g.homeLength(0);
  const double h = g.homePose()[2];
  const double horizontal = std::sqrt(L0 * L0 - h * h);
  const double expected = std::hypot(horizontal, h + 6e-3) - L0;
  for (const LegState& leg : ik.legs) {
    EXPECT_NEAR(leg.delta_length, expected, 1e-15);  // measured 1.1e-16 (rounding)
    // A pure z move keeps every leg in its vertical plane containing n_i: no twist.
    EXPECT_NEAR(leg.passive_rotation, 0.0, 1e-15);  // measured exactly 0; the tolerance allows for rounding of the value
  }
}

TEST(InverseKinematics, LengthsAgreeWithLegLengths) {
  const HexapodGeometry g = referenceGeometry();
  RandomPoses poses(g, 6e-3, 0.6 * kDeg);
  for (int n = 0; n < 100; ++n) {
    const Pose pose = poses.next();
    const InverseKinematics ik = solveInverseKinematics(g, pose);
    const Vector6d L = legLengths(g, pose);
    for (int i = 0; i < kNumLegs; ++i) EXPECT_EQ(ik.legs[static_cast<std::size_t>(i)].length, L[i]);
  }
}

TEST(InverseKinematics, PassiveSpiralMatchesUniversalJointChains) {
  const HexapodGeometry g = referenceGeometry();
  RandomPoses poses(g, 6e-3, 0.6 * kDeg);
  double worst = 0.0, largest = 0.0;
  for (int n = 0; n < 1000; ++n) {
    const Pose pose = poses.next();
    const InverseKinematics ik = solveInverseKinematics(g, pose);
    for (int i = 0; i < kNumLegs; ++i) {
      const LegState& leg = ik.legs[static_cast<std::size_t>(i)];
      const double oracle = passiveLengthFromJointChains(g, pose, i, +1.0);
      worst = std::max(worst, std::abs(leg.passive_length - oracle));
      largest = std::max(largest, std::abs(oracle));
      EXPECT_NEAR(leg.active_length, leg.delta_length - leg.passive_length, 1e-18);  // measured exactly 0; the tolerance allows for rounding of the value
    }
  }
  // δL2 reaches 2.5 µm at these poses (|Δθ| up to 0.92°); the two constructions agree to
  // 5.3e-20 m (rounding of angles near 1e-2 rad, times P/2π). Tolerance ten times that.
  EXPECT_GT(largest, 2e-6);
  EXPECT_LT(worst, 5e-19);
}

TEST(InverseKinematics, LeftHandScrewReversesThePassiveLength) {
  ActuatorParameters left = referenceActuator();
  left.screw_hand = ScrewHand::kLeft;
  const HexapodGeometry right_hand = referenceGeometry();
  const HexapodGeometry left_hand = HexapodGeometry::fromSymmetric(referenceSymmetric(), left);
  RandomPoses poses(right_hand, 6e-3, 0.6 * kDeg);
  for (int n = 0; n < 50; ++n) {
    const Pose pose = poses.next();
    const InverseKinematics r = solveInverseKinematics(right_hand, pose);
    const InverseKinematics l = solveInverseKinematics(left_hand, pose);
    for (std::size_t i = 0; i < kNumLegs; ++i) {
      EXPECT_EQ(l.legs[i].passive_rotation, r.legs[i].passive_rotation);
      EXPECT_EQ(l.legs[i].passive_length, -r.legs[i].passive_length);
      EXPECT_NEAR(l.legs[i].passive_length,
                  // measured 4.0e-20 (rounding)
                  passiveLengthFromJointChains(left_hand, pose, static_cast<int>(i), -1.0), 5e-19);
    }
  }
}

TEST(InverseKinematics, YawTwistsSymmetricLegsAlike) {
  // A rotation about z respects the three-fold symmetry, so legs 1, 3, 5 twist alike and so do
  // legs 2, 4, 6.
  const HexapodGeometry g = referenceGeometry();
  Pose pose = g.homePose();
  pose[5] = 0.6 * kDeg;
  const InverseKinematics ik = solveInverseKinematics(g, pose);
  for (std::size_t i = 2; i < kNumLegs; ++i)
    EXPECT_NEAR(ik.legs[i].passive_rotation, ik.legs[i % 2].passive_rotation, 1e-15);  // measured 1.8e-16 (rounding)
  EXPECT_GT(std::abs(ik.legs[0].passive_rotation), 1e-4);
}

TEST(InverseKinematics, HingeAnglesDescribeTheLegDirection) {
  const HexapodGeometry g = referenceGeometry();
  RandomPoses poses(g, 6e-3, 0.6 * kDeg);
  for (int n = 0; n < 200; ++n) {
    const Pose pose = poses.next();
    const Transform X = transformFromPose(pose);
    const auto angles = hingeAngles(g, pose);
    for (int i = 0; i < kNumLegs; ++i) {
      const Eigen::Vector3d u = (X.p_BoPo_B + X.R_BP * g.p_PoAi_P(i) - g.p_BoBi_B(i)).normalized();
      const HingeBending& b = angles[static_cast<std::size_t>(i)].base;
      const HingeBending& p = angles[static_cast<std::size_t>(i)].platform;
      const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
      // Rebuild the leg direction from the angles; rounding only (residual 2e-16).
      EXPECT_LT((g.R_BHb(i) * Rx(b.about_first_axis) * Ry(b.about_second_axis) * z - u).norm(), 2e-15);
      EXPECT_LT((X.R_BP * g.R_PHp(i) * Rx(p.about_first_axis) * Ry(p.about_second_axis) * z - u).norm(), 2e-15);
      EXPECT_NEAR(std::cos(b.total), u.dot(g.R_BHb(i).col(2)), 1e-15);
      EXPECT_NEAR(std::cos(p.total), u.dot(X.R_BP * g.R_PHp(i).col(2)), 1e-15);
    }
  }
}

TEST(InverseKinematics, TranslationBendsBothEndsAlike) {
  // A pure translation keeps the platform parallel to the base, so each leg bends by the same
  // total angle at its two ends.
  const HexapodGeometry g = referenceGeometry();
  Pose pose = g.homePose();
  pose[0] += 6e-3;
  const auto angles = hingeAngles(g, pose);
  for (const LegHingeAngles& a : angles) {
    EXPECT_NEAR(a.base.total, a.platform.total, 1e-15);  // measured exactly 0; the tolerance allows for rounding of the value
    EXPECT_GT(a.base.total, 1e-3);  // 6 mm over a 0.65 m leg: up to 9e-3 rad
  }
}

TEST(InverseKinematics, PassiveLengthFormula) {
  ActuatorParameters a = referenceActuator();
  // eq. 13 with P = 1 mm: a full turn of the screw relative to the nut is one lead.
  EXPECT_DOUBLE_EQ(passiveLength(a, 2.0 * kPi), -1e-3);
  a.screw_hand = ScrewHand::kLeft;
  EXPECT_DOUBLE_EQ(passiveLength(a, 2.0 * kPi), 1e-3);
}

}  // namespace
}  // namespace hexbench::kinematics
