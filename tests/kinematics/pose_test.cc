#include "kinematics/pose.h"

#include <gtest/gtest.h>

#include <random>

namespace hexbench::kinematics {
namespace {

TEST(Pose, RotationIsRzRyRxAboutFixedAxes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int n = 0; n < 100; ++n) {
    const double a = angle(rng), b = angle(rng), g = angle(rng);
    const Eigen::Matrix3d expected = (Eigen::AngleAxisd(g, Eigen::Vector3d::UnitZ()) *
                                      Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()) *
                                      Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()))
                                         .toRotationMatrix();
    // Both are products of a few rounded trig values: residual ~4e-16.
    EXPECT_LT((rotationFromAngles(a, b, g) - expected).cwiseAbs().maxCoeff(), 4e-15);
  }
}

TEST(Pose, SingleAxisRotationsHaveTheRightSense) {
  // +α about x turns y toward z.
  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_NEAR((rotationFromAngles(0.1, 0, 0) * Eigen::Vector3d::UnitY()).z(), std::sin(0.1), 1e-16);
  // +β about y turns z toward x.
  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_NEAR((rotationFromAngles(0, 0.1, 0) * Eigen::Vector3d::UnitZ()).x(), std::sin(0.1), 1e-16);
  // +γ about z turns x toward y.
  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_NEAR((rotationFromAngles(0, 0, 0.1) * Eigen::Vector3d::UnitX()).y(), std::sin(0.1), 1e-16);
}

TEST(Pose, TransformRoundTrip) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-1.5, 1.5), position(-1.0, 1.0);
  for (int n = 0; n < 1000; ++n) {
    Pose pose;
    pose << position(rng), position(rng), position(rng), angle(rng), angle(rng), angle(rng);
    const Pose back = poseFromTransform(transformFromPose(pose));
    // atan2 of rounded entries; the largest residual seen is 1.1e-15 for |β| up to 1.5 rad,
    // where cβ is small and the conditioning of α and γ degrades.
    EXPECT_LT((back - pose).cwiseAbs().maxCoeff(), 1e-14) << pose.transpose();
  }
}

TEST(Pose, GimbalLockKeepsTheRotation) {
  const Eigen::Matrix3d R = rotationFromAngles(0.3, 0.5 * 3.14159265358979323846, -0.2);
  Transform X;
  X.R_BP = R;
  const Pose pose = poseFromTransform(X);
  // measured 1.8e-17 (rounding); entries near 1 round at 1.1e-16, so 8 units (1e-15) are asserted
  EXPECT_LT((rotationFromAngles(pose[3], pose[4], pose[5]) - R).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(Pose, AngularVelocityMapMatchesFiniteDifferences) {
  const double a = 0.3, b = -0.4, g = 0.7, h = 1e-6;
  const Eigen::Matrix3d E = angularVelocityMap(a, b, g);
  const Eigen::Matrix3d R = rotationFromAngles(a, b, g);
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    d[k] = h;
    const Eigen::Matrix3d Rdot =
        (rotationFromAngles(a + d[0], b + d[1], g + d[2]) -
         rotationFromAngles(a - d[0], b - d[1], g - d[2])) / (2 * h);
    const Eigen::Matrix3d W = Rdot * R.transpose();  // [ω]×
    const Eigen::Vector3d omega(W(2, 1), W(0, 2), W(1, 0));
    // Central differences with h = 1e-6: truncation ~h² and rounding ~1e-16/h; residual 3e-11.
    EXPECT_LT((omega - E.col(k)).cwiseAbs().maxCoeff(), 3e-10) << "column " << k;
  }
}

TEST(Pose, PoseErrorIsTheRotationVectorAboutTheFixedAxes) {
  Pose desired;
  desired << 0.01, -0.02, 0.55, 0.3 * M_PI / 180, -0.2 * M_PI / 180, 0.6 * M_PI / 180;
  const Eigen::Vector3d v(2e-6, -3e-6, 1.5e-6);  // rad, about the fixed axes of B
  Transform X = transformFromPose(desired);
  X.R_BP = Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix() * X.R_BP;
  X.p_BoPo_B += Eigen::Vector3d(1e-6, 2e-6, -3e-6);
  const Pose actual = poseFromTransform(X);
  const Vector6d e = poseError(actual, desired);
  // measured 2.5e-17 (rounding), about a tenth of the tolerance
  EXPECT_LT((e.head<3>() - Eigen::Vector3d(1e-6, 2e-6, -3e-6)).cwiseAbs().maxCoeff(), 3e-16);
  // Recovered through angle triples and back: measured 2e-17 rad; 1e-15 asserted.
  EXPECT_LT((e.tail<3>() - v).cwiseAbs().maxCoeff(), 1e-15);
  // The difference of the angle triples is not the rotation: at these angles the angle rates map
  // to B's axes through a matrix about 1 % from the identity.
  EXPECT_GT(((actual - desired).tail<3>() - v).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(poseError(desired, desired).norm(), 1e-15);  // measured 2e-19: R·Rᵀ is the identity to rounding
}

}  // namespace
}  // namespace hexbench::kinematics
