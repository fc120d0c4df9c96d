#include "kinematics/stiffness.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "kinematics/jacobian.h"
#include "tests/kinematics/reference_geometry.h"

namespace hexbench::kinematics {
namespace {

using testing::RandomPoses;
using testing::referenceGeometry;
using units::kDeg;
using units::kNPerUm;

constexpr double kHingeAxial = 3.15e8;  // N/m, the paper's FEA value

Vector6d referenceLegs() { return Vector6d::Constant(legAxialStiffness(kHingeAxial)); }

TEST(Stiffness, LegIsTwoHingesInSeriesWithTheActuator) {
  EXPECT_DOUBLE_EQ(legAxialStiffness(kHingeAxial), kHingeAxial / 2);
  EXPECT_DOUBLE_EQ(legAxialStiffness(kHingeAxial, kHingeAxial), kHingeAxial / 3);
}

TEST(Stiffness, MatrixIsSymmetricPositiveDefinite) {
  const HexapodGeometry g = referenceGeometry();
  RandomPoses poses(g, 6e-3, 0.6 * kDeg);
  for (int n = 0; n < 20; ++n) {
    const Matrix6d K = stiffnessMatrix(g, poses.next(), referenceLegs());
    // measured 5.6e-17 relative (rounding); 8 units of rounding (1e-15) are asserted
    EXPECT_LT((K - K.transpose()).cwiseAbs().maxCoeff(), 1e-15 * K.cwiseAbs().maxCoeff());
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(K);
    EXPECT_GT(eig.eigenvalues().minCoeff(), 0.0);
  }
}

TEST(Stiffness, ReferenceHexapodFigures) {
  const HexapodGeometry g = referenceGeometry();
  const StiffnessSummary s = stiffnessAt(g, g.homePose(), referenceLegs(), Eigen::Vector3d::Zero());
  // x and y agree for the three-fold symmetric layout; differences are rounding.
  EXPECT_NEAR(s.lateral_x / s.lateral_y, 1.0, 1e-12);
  EXPECT_NEAR(s.lateral_x_rotation_held / s.lateral_y_rotation_held, 1.0, 1e-12);
  // Closed forms for legs at β from vertical: K_xx = 3·k_leg·sin²β, K_zz = 6·k_leg·cos²β.
  const double h = g.homePose()[2];
  const double cos2 = h * h / (g.homeLength(0) * g.homeLength(0));
  const double k_leg = legAxialStiffness(kHingeAxial);
  // measured 8.9e-16 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(s.lateral_x_rotation_held / (3 * k_leg * (1 - cos2)), 1.0, 1e-14);
  // measured 2.2e-16 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(s.vertical_rotation_held / (6 * k_leg * cos2), 1.0, 3e-15);
  // docs/physics.md's independent figures, 138.5 and 667 N/µm, are rounded to about 0.2 %
  // (measured 138.502 and 667.996 N/µm).
  EXPECT_NEAR(s.lateral_x_rotation_held / kNPerUm, 138.5, 0.3);
  EXPECT_NEAR(s.vertical_rotation_held / kNPerUm, 667.0, 1.5);
  // Vertical translation is uncoupled from rotation at Po by symmetry; lateral is not, so a
  // push at Po that lets the platform tilt meets less stiffness than 138.5.
  EXPECT_NEAR(s.vertical / s.vertical_rotation_held, 1.0, 1e-12);  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_LT(s.lateral_x, s.lateral_x_rotation_held);
  EXPECT_NEAR(s.lateral_x / kNPerUm, 138.0, 0.05);  // measured 137.9999
}

TEST(Stiffness, ComplianceAtAPointMatchesAJacobianAboutThatPoint) {
  // Move the reference point to Q by rebuilding the hexapod with the platform origin at Q: its
  // stiffness about its own origin must equal the shifted compliance of the original.
  const HexapodGeometry g = referenceGeometry();
  const Eigen::Vector3d p_PoQ(0.05, -0.02, 0.3);
  ExplicitParameters e;
  for (int i = 0; i < kNumLegs; ++i) {
    const auto k = static_cast<std::size_t>(i);
    e.p_BoBi_B[k] = g.p_BoBi_B(i);
    e.p_PoAi_P[k] = g.p_PoAi_P(i) - p_PoQ;
    e.n_B[k] = g.n_B(i);
    e.j_P[k] = g.j_P(i);
  }
  e.home_pose = g.homePose();
  e.home_pose.head<3>() += p_PoQ;
  const HexapodGeometry shifted = HexapodGeometry::fromCoordinates(e, g.actuator(0));
  const Matrix6d C_Q = complianceAt(stiffnessMatrix(g, g.homePose(), referenceLegs()), p_PoQ);
  const Matrix6d C_shifted = stiffnessMatrix(shifted, shifted.homePose(), referenceLegs()).inverse();
  // measured 1.5e-16 relative (rounding), about a tenth of the tolerance
  EXPECT_LT((C_Q - C_shifted).cwiseAbs().maxCoeff(), 2e-15 * C_Q.cwiseAbs().maxCoeff());
  const StiffnessSummary s = stiffnessAt(g, g.homePose(), referenceLegs(), p_PoQ);
  EXPECT_NEAR(s.lateral_x, 1.0 / C_shifted(0, 0), 1e-9 * s.lateral_x);  // measured exactly 0; the tolerance allows for rounding of the value
}

TEST(Stiffness, ComplianceInvertsStiffnessAtTheOrigin) {
  const HexapodGeometry g = referenceGeometry();
  const Matrix6d K = stiffnessMatrix(g, g.homePose(), referenceLegs());
  const Matrix6d C = complianceAt(K, Eigen::Vector3d::Zero());
  // measured 3.4e-16 (rounding), about a tenth of the tolerance
  EXPECT_LT((K * C - Matrix6d::Identity()).cwiseAbs().maxCoeff(), 4e-15);
}

}  // namespace
}  // namespace hexbench::kinematics
