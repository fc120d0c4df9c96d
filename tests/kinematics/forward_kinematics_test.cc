#include "kinematics/forward_kinematics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "kinematics/inverse_kinematics.h"
#include "tests/kinematics/reference_geometry.h"

namespace hexbench::kinematics {
namespace {

using testing::RandomPoses;
using testing::referenceGeometry;
using units::kDeg;

TEST(ForwardKinematics, InverseThenForwardOverRandomPoses) {
  const HexapodGeometry g = referenceGeometry();
  RandomPoses poses(g, 6e-3, 0.6 * kDeg);
  double worst_position = 0.0, worst_angle = 0.0;
  int most_iterations = 0;
  for (int n = 0; n < 2000; ++n) {
    const Pose pose = poses.next();
    const ForwardKinematicsResult fk = solveForwardKinematics(g, legLengths(g, pose));
    ASSERT_TRUE(fk.converged()) << fk.message;
    worst_position = std::max(worst_position, (fk.pose().head<3>() - pose.head<3>()).cwiseAbs().maxCoeff());
    worst_angle = std::max(worst_angle, (fk.pose().tail<3>() - pose.tail<3>()).cwiseAbs().maxCoeff());
    most_iterations = std::max(most_iterations, fk.iterations);
  }
  // The bound is 1e-12; the measured worst cases are 3.4e-16 m and 4.6e-16 rad (Newton
  // lands on rounding), so ten times the residual is 5e-15 and that is what is asserted.
  EXPECT_LE(worst_position, 5e-15);
  EXPECT_LE(worst_angle, 5e-15);
  EXPECT_LE(most_iterations, 4);  // measured 3 from home at ±6 mm / ±0.6°
}

TEST(ForwardKinematics, StartsFromAGivenGuess) {
  const HexapodGeometry g = referenceGeometry();
  Pose pose = g.homePose();
  pose << 0.01, -0.02, 0.56, 0.02, -0.01, 0.03;
  Pose guess = pose;
  guess[0] += 1e-4;
  const ForwardKinematicsResult fk = solveForwardKinematics(g, legLengths(g, pose), guess);
  ASSERT_TRUE(fk.converged());
  EXPECT_LE(fk.iterations, 3);
  EXPECT_LT((fk.pose() - pose).cwiseAbs().maxCoeff(), 2e-15);  // measured 1.3e-16, about a tenth of the tolerance
}

TEST(ForwardKinematics, HomeLengthsConvergeAtOnce) {
  const HexapodGeometry g = referenceGeometry();
  Vector6d L;
  for (int i = 0; i < kNumLegs; ++i) L[i] = g.homeLength(i);
  const ForwardKinematicsResult fk = solveForwardKinematics(g, L);
  ASSERT_TRUE(fk.converged());
  EXPECT_EQ(fk.iterations, 0);
}

TEST(ForwardKinematics, ImpossibleLengthsAreReportedNotReturned) {
  const HexapodGeometry g = referenceGeometry();
  Vector6d L;
  L << 0.1, 2.0, 0.1, 2.0, 0.1, 2.0;  // no assembly near home
  const ForwardKinematicsResult fk = solveForwardKinematics(g, L);
  EXPECT_FALSE(fk.converged());
  EXPECT_EQ(fk.status, ForwardKinematicsStatus::kDiverged);
  EXPECT_EQ(fk.message,
            "Newton step of 4.39466 (m or rad) at iteration 0: the lengths are far from any pose "
            "near the guess");
  EXPECT_THAT([&] { (void)fk.pose(); }, ::testing::ThrowsMessage<std::logic_error>(::testing::HasSubstr("forward kinematics did not converge; no pose: " + fk.message)));
}

TEST(ForwardKinematics, SingularGuessIsReported) {
  // γ = 90° is a singular pose of this layout (jacobian_test); starting there fails cleanly.
  const HexapodGeometry g = referenceGeometry();
  Pose singular = g.homePose();
  singular[5] = 90.0 * kDeg;
  const Vector6d L = legLengths(g, singular) + Vector6d::Constant(1e-3);
  const ForwardKinematicsResult fk = solveForwardKinematics(g, L, singular);
  EXPECT_EQ(fk.status, ForwardKinematicsStatus::kSingular);
  EXPECT_EQ(fk.message.rfind("singular Jacobian at iteration 0 (reciprocal condition ", 0), 0u) << fk.message;
  EXPECT_STREQ(toString(fk.status), "not converged (singular Jacobian)");
}

TEST(ForwardKinematics, IterationLimitIsReported) {
  const HexapodGeometry g = referenceGeometry();
  RandomPoses poses(g, 6e-3, 0.6 * kDeg);
  ForwardKinematicsOptions options;
  options.max_iterations = 1;
  const ForwardKinematicsResult fk = solveForwardKinematics(g, legLengths(g, poses.next()), options);
  EXPECT_EQ(fk.status, ForwardKinematicsStatus::kMaxIterations);
  EXPECT_EQ(fk.message.rfind("no convergence in 1 iterations: leg length residual ", 0), 0u) << fk.message;
  EXPECT_STREQ(toString(fk.status), "not converged (iteration limit)");
}

TEST(ForwardKinematics, NonFiniteInputIsReported) {
  const HexapodGeometry g = referenceGeometry();
  Vector6d L = Vector6d::Constant(0.65);
  L[3] = NAN;
  const ForwardKinematicsResult fk = solveForwardKinematics(g, L);
  EXPECT_EQ(fk.status, ForwardKinematicsStatus::kNonFinite);
  EXPECT_EQ(fk.message, "leg lengths or guess are not finite");
  L[3] = -0.65;
  EXPECT_EQ(solveForwardKinematics(g, L).message, "leg lengths must be positive");
}

}  // namespace
}  // namespace hexbench::kinematics
