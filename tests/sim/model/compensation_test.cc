// Compensated commands (issue 13): the screw angles whose equilibrium is the desired pose.
#include "sim/model/compensation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.h"
#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using kinematics::Vector6d;
const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

Pose aPose(const CompliantModel& model) {
  Pose p = model.geometry().homePose();
  p[0] += 3e-3;
  p[2] -= 2e-3;
  p[4] += 0.3 * units::kDeg;
  p[5] -= 0.2 * units::kDeg;
  return p;
}

ModelOptions at(double elevation_deg, bool payload) {
  ModelOptions o;
  o.elevation = elevation_deg * units::kDeg;
  o.payload = payload;
  return o;
}

TEST(Compensation, ACompensatedCommandReproducesItsPoseSolvedAgainFromScratch) {
  const HexapodConfig config = loadHexapodConfig(kHexapod);
  for (const double elevation : {90.0, 30.0}) {
    const CompliantModel model(config, at(elevation, true));
    ModelWorkspace workspace(model);
    const Pose desired = aPose(model);
    const CompensatedCommand c = compensate(workspace, desired);
    ASSERT_TRUE(c.converged) << c.message;
    // The rigid command's error, to show what compensation removes.
    const StaticSolution rigid = workspace.solve(c.rigid_motor_angles, desired);
    ASSERT_TRUE(rigid.converged());
    const Vector6d rigid_error = kinematics::poseError(rigid.pose, desired);
    // A new model and workspace, the command solved cold.
    const CompliantModel again(config, at(elevation, true));
    ModelWorkspace fresh(again);
    const StaticSolution s = fresh.solve(c.motor_angles, desired);
    ASSERT_TRUE(s.converged()) << s.message;
    const Vector6d e = kinematics::poseError(s.pose, desired);
    std::printf("elevation %g: %d iterations; rigid command error %.3g m, %.3g arcsec; compensated %.3g m, %.3g arcsec\n",
                elevation, c.iterations, rigid_error.head<3>().cwiseAbs().maxCoeff(),
                rigid_error.tail<3>().cwiseAbs().maxCoeff() / units::kArcsec, e.head<3>().cwiseAbs().maxCoeff(),
                e.tail<3>().cwiseAbs().maxCoeff() / units::kArcsec);
    EXPECT_GT(rigid_error.head<3>().cwiseAbs().maxCoeff(), 1e-6);  // micrometres of sag and parasitics
    // The 1 nm and 0.001 arcsec; solved again from scratch the equilibrium lands within
    // the solver's own tolerance of the same point.
    EXPECT_LT(e.head<3>().cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(e.tail<3>().cwiseAbs().maxCoeff(), 0.001 * units::kArcsec);
  }
}

TEST(Compensation, TheSensitivityIsThatOfWholeSolves) {
  // The implicit-function sensitivity against central differences of whole equilibrium solves,
  // ±1e-2 rad (1.6 um of leg) on each screw.
  const CompliantModel model(loadHexapodConfig(kHexapod));
  ModelWorkspace workspace(model);
  const Pose desired = aPose(model);
  const Vector6d motors = model.motorAngles(desired, true);
  ASSERT_TRUE(workspace.solve(motors, desired).converged());
  const kinematics::Matrix6d S = workspace.poseSensitivity(true);
  const Pose base = workspace.solve(motors, desired).pose;
  kinematics::Matrix6d D;
  const double h = 1e-2;
  for (int j = 0; j < 6; ++j) {
    Vector6d plus = motors, minus = motors;
    plus[j] += h;
    minus[j] -= h;
    const StaticSolution a = workspace.solve(plus, desired), b = workspace.solve(minus, desired);
    ASSERT_TRUE(a.converged() && b.converged());
    D.col(j) = (kinematics::poseError(a.pose, base) - kinematics::poseError(b.pose, base)) / (2.0 * h);
  }
  const double worst = (S - D).cwiseAbs().maxCoeff() / D.cwiseAbs().maxCoeff();
  std::printf("sensitivity: implicit function against whole solves, worst relative %.3g\n", worst);
  // Measured 1.5e-6 relative to the largest entry, the same with steps of 1e-3 and 1e-2 rad for
  // the whole solves, so it is the implicit-function side's: the solver's Jacobian is itself a
  // central difference (step 1e-7). Ample for Newton on the screw angles. Ten times is asserted.
  EXPECT_LT(worst, 1.5e-5);
}

TEST(Compensation, IdealHingesWithoutLoadNeedNoCompensation) {
  // At zenith with the payload off and the hinges made ideal joints (axial, shear and torsion
  // 1e3 times stiffer, bending 1e3 times softer), the structure hardly deflects and the hinges
  // resist no motion: the compensated command tends to the rigid IK's. (Scaling the bending up
  // with the rest would not do: the hinges' bending moments then load the legs in proportion to
  // their stiffness, and the parasitic motion they cause stays.)
  HexapodConfig stiff = loadHexapodConfig(kHexapod);
  hinge::HingeModelParameters p = stiff.hinge.parameters();
  hinge::Vector6d scale = hinge::Vector6d::Constant(1e3);
  scale[hinge::kBendX] = scale[hinge::kBendY] = 1e-3;
  p.stiffness = p.stiffness.scaledPerCoordinate(scale);
  stiff.hinge = hinge::HingeModel(p);
  const auto correction = [](const HexapodConfig& config) {
    const CompliantModel model(config, at(90.0, false));
    ModelWorkspace workspace(model);
    const CompensatedCommand c = compensate(workspace, aPose(model));
    EXPECT_TRUE(c.converged) << c.message;
    return (c.motor_angles - c.rigid_motor_angles).cwiseAbs().maxCoeff();
  };
  const double nominal = correction(loadHexapodConfig(kHexapod)), stiffer = correction(stiff);
  std::printf("compensation minus rigid IK: %.3g rad nominal, %.3g rad with ideal hinges\n", nominal, stiffer);
  // Measured 9.3e-4 of the nominal correction: what is left is the platform's own weight on legs
  // a thousand times stiffer.
  EXPECT_LT(stiffer, 2e-3 * nominal);
}

TEST(Compensation, ATemperatureOffsetIsTakenBack) {
  // Legs 5 K warm lengthen by 36 um each (7.2 um/K): the compensated command takes it back.
  const CompliantModel model(loadHexapodConfig(kHexapod));
  ModelWorkspace workspace(model);
  const Pose desired = aPose(model);
  CompensationOptions o;
  o.temperature_offset = 5.0;
  const CompensatedCommand warm = compensate(workspace, desired, o), cold = compensate(workspace, desired);
  ASSERT_TRUE(warm.converged && cold.converged);
  const StaticSolution s = workspace.solve(warm.motor_angles + thermalScrewAngles(model, 5.0), desired);
  EXPECT_LT(kinematics::poseError(s.pose, desired).head<3>().cwiseAbs().maxCoeff(), 1e-9);
  // Each leg's screw turns back by its thermal length over its pitch (plus the small change of
  // the structure's deflection): measured to 1e-6 relative.
  const Vector6d back = cold.motor_angles - warm.motor_angles, thermal = thermalScrewAngles(model, 5.0);
  EXPECT_LT((back - thermal).cwiseAbs().maxCoeff() / thermal.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(Compensation, AFitReproducesAKnownPolynomial) {
  // A cubic in elevation (deg) with coefficients of the sizes of a real table, sampled every 5
  // deg from 0 to 90: the cubic fit gives it back, and a quartic fit adds nothing.
  const std::vector<double> c = {91.1, 0.0518, -0.0168, 5.5e-5};
  const auto cubicOf = [&](double e) { return c[0] + c[1] * e + c[2] * e * e + c[3] * e * e * e; };
  std::vector<double> x, y;
  for (int k = 0; k <= 18; ++k) {
    x.push_back(5.0 * k);
    y.push_back(cubicOf(x.back()));
  }
  const Eigen::VectorXd cubic = fitPolynomial(x, y, 3), quartic = fitPolynomial(x, y, 4);
  for (int i = 0; i < 4; ++i) {
    // Measured within 2e-13 relative (rounding of the scaled fit and its expansion).
    EXPECT_NEAR(cubic[i], c[std::size_t(i)], 2e-12 * std::abs(c[std::size_t(i)])) << i;
    EXPECT_NEAR(quartic[i], c[std::size_t(i)], 2e-11 * std::abs(c[std::size_t(i)])) << i;
  }
  EXPECT_LT(std::abs(quartic[4]), 1e-15);
  for (double e : {2.5, 47.5, 88.0}) EXPECT_NEAR(evaluatePolynomial(cubic, e), cubicOf(e), 1e-10);
}

TEST(Compensation, RigidPoseOfTheRigidCommandIsThePose) {
  const CompliantModel model(loadHexapodConfig(kHexapod));
  const Pose p = aPose(model);
  const Pose back = rigidPoseOf(model, model.motorAngles(p, true), model.geometry().homePose());
  EXPECT_LT((back - p).cwiseAbs().maxCoeff(), 1e-13);  // Newton on the rigid kinematics, to rounding
}

}  // namespace
}  // namespace hexbench::sim
