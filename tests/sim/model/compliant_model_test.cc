#include "sim/model/compliant_model.h"
#include "sim/model/model_comparison.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "kinematics/forward_kinematics.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/stiffness.h"
#include "common/units.h"
#include "tests/kinematics/reference_geometry.h"
#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using kinematics::Vector6d;
const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

// The default hexapod with the hinges' bending stiffness `factor` times the paper's and the
// torsion `torsion_factor` times the default.
HexapodConfig withSoftHinges(double factor, double torsion_factor = 1.0) {
  HexapodConfig c = loadHexapodConfig(kHexapod);
  hinge::HingeModelParameters p = c.hinge.parameters();
  hinge::Matrix6d K = p.stiffness.matrix();
  K(hinge::kBendX, hinge::kBendX) *= factor;
  K(hinge::kBendY, hinge::kBendY) *= factor;
  K(hinge::kTorsion, hinge::kTorsion) *= torsion_factor;
  p.stiffness = hinge::HingeStiffness::fromMatrix(K);
  c.hinge = hinge::HingeModel(p);
  return c;
}

ModelOptions unloaded() {
  ModelOptions o;
  o.gravity = false;
  o.payload = false;
  return o;
}

// Also the guard for docs/simbody-traps.md trap 1: the default build is Release, and a Release client
// built with NDEBUG would crash in this first solve.
TEST(CompliantModel, HomeCommandIsHomeWithoutLoads) {
  CompliantModel model(loadHexapodConfig(kHexapod), unloaded());
  ModelWorkspace workspace(model);
  const StaticSolution s = workspace.solve(model.motorAngles(model.geometry().homePose(), true), model.geometry().homePose());
  ASSERT_TRUE(s.converged()) << s.message;
  // measured 4.8e-17; the pose's z of 0.54 m rounds at 1.1e-16 m, so 8 units (1e-15) are asserted
  EXPECT_LT((s.pose - model.geometry().homePose()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(CompliantModel, SoftBendingReturnsTheCommandedPoseWithTheSpiralCorrection) {
  // Bending 1e-9 of the paper's: the hinges are nearly ideal Hooke joints, torsion, shear and
  // axial stiffness kept. Commanding the rigid-IK motor angles with the passive-spiral
  // correction must then put the platform where it was commanded.
  CompliantModel model(withSoftHinges(1e-9), unloaded());
  ModelWorkspace workspace(model);
  kinematics::testing::RandomPoses poses(model.geometry(), 6e-3, 0.6 * units::kDeg, 5);
  double worst_position = 0.0, worst_angle = 0.0;
  for (int n = 0; n < 10; ++n) {
    const Pose pose = poses.next();
    const StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
    ASSERT_TRUE(s.converged()) << s.message;
    worst_position = std::max(worst_position, (s.pose.head<3>() - pose.head<3>()).cwiseAbs().maxCoeff());
    worst_angle = std::max(worst_angle, (s.pose.tail<3>() - pose.tail<3>()).cwiseAbs().maxCoeff());
  }
  // The issue asks for 1e-9 m and rad; the measured worst cases are 1.9e-15 m and 2.3e-15 rad
  // (Newton to rounding), so ten times those is asserted.
  EXPECT_LT(worst_position, 2e-14);
  EXPECT_LT(worst_angle, 3e-14);
}

TEST(CompliantModel, ALegsLengthOffsetLengthensItAndItsCommandTakesItBack) {
  // Leg 3's home zero 20 µm off, the hinges nearly ideal Hooke joints: the nominal command then
  // reaches the pose whose rigid leg 3 is 20 µm longer (forward kinematics), and the command of
  // the hexapod that knows its offset reaches the commanded pose again.
  const HexapodConfig nominal = withSoftHinges(1e-9);
  HexapodConfig offset = nominal;
  offset.legs[2].length_offset = 20e-6;
  CompliantModel nominal_model(nominal, unloaded()), offset_model(offset, unloaded());
  ModelWorkspace workspace(offset_model);
  const Pose pose = nominal_model.geometry().homePose() + (Pose() << 1e-3, -2e-3, 3e-3, 1e-4, -2e-4, 3e-4).finished();
  const StaticSolution s = workspace.solve(nominal_model.motorAngles(pose, true), pose);
  ASSERT_TRUE(s.converged()) << s.message;
  Vector6d lengths = kinematics::legLengths(nominal_model.geometry(), pose);
  lengths[2] += 20e-6;
  const kinematics::ForwardKinematicsResult fk = kinematics::solveForwardKinematics(nominal_model.geometry(), lengths, pose);
  ASSERT_TRUE(fk.converged());
  const Vector6d moved = s.pose - pose;
  EXPECT_GT(moved.head<3>().norm(), 5e-6);  // the offset moves the platform by µm
  // What the forward kinematics leaves out is the passive spiral of the 13 µm move: the legs turn
  // by some 1e-5 rad, a few nm at the screw's pitch (measured 2.9e-9 m or rad).
  EXPECT_LT((s.pose - fk.pose()).cwiseAbs().maxCoeff(), 3e-8);
  const StaticSolution back = workspace.solve(offset_model.motorAngles(pose, true), pose);
  ASSERT_TRUE(back.converged()) << back.message;
  // Newton to rounding, as for the nominal hexapod (2e-14 there).
  EXPECT_LT((back.pose - pose).cwiseAbs().maxCoeff(), 3e-14);
}

TEST(CompliantModel, LeavingOutTheSpiralCorrectionCostsWhatEquation13Predicts) {
  CompliantModel model(withSoftHinges(1e-9), unloaded());
  ModelWorkspace workspace(model);
  Pose pose = model.geometry().homePose();
  pose[5] += 0.6 * units::kDeg;  // yaw twists every leg (kinematics tests)
  const StaticSolution with = workspace.solve(model.motorAngles(pose, true), pose);
  const StaticSolution without = workspace.solve(model.motorAngles(pose, false), pose);
  ASSERT_TRUE(with.converged() && without.converged());
  // Without the correction each leg ends δL2 off; mapped through the Jacobian that is the
  // forward kinematics of L + δL2.
  const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(model.geometry(), pose);
  Vector6d lengths;
  for (int i = 0; i < 6; ++i) lengths[i] = ik.legs[std::size_t(i)].length + ik.legs[std::size_t(i)].passive_length;
  const kinematics::ForwardKinematicsResult predicted = kinematics::solveForwardKinematics(model.geometry(), lengths, pose);
  ASSERT_TRUE(predicted.converged());
  const double error_with = (with.pose - pose).cwiseAbs().maxCoeff();
  const double error_without = (without.pose - pose).cwiseAbs().maxCoeff();
  // Measured: 1.3e-15 with the correction, 1.67e-6 (m or rad) without, and the uncorrected pose
  // within 1.5e-12 of the eq. 13 prediction.
  EXPECT_GT(error_without, 1e-6);
  EXPECT_LT(error_with, 2e-14);
  EXPECT_LT((without.pose - predicted.pose()).cwiseAbs().maxCoeff(), 1.5e-11);
}

TEST(CompliantModel, SoftBendingGivesTheAnalyticStiffnessWithTheScrewBackDrive) {
  // Bending near zero; torsion stays at its default. The screw pair is reversible in the model:
  // an axial force F turns the nut with torque F·pitch against the two hinges' torsion in
  // series, so each leg is the two hinges' axial stiffness in series with the back-drive
  // stiffness k_t/(2·pitch²) (1.5e10 N/m, 1 % of the leg). With torsion near zero too, the
  // back-drive would leave the legs almost free (measured 1.32 N/um lateral at 1e-4 torsion),
  // so the analytic figure is compared with that compliance included.
  const HexapodConfig config = withSoftHinges(1e-9);
  CompliantModel model(config, unloaded());
  ModelWorkspace workspace(model);
  const Vector6d home_angles = model.motorAngles(model.geometry().homePose(), true);
  const double push = 1000.0;  // N
  double measured[3];
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    f[axis] = push;
    workspace.setExternalLoad(f, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const StaticSolution s = workspace.solve(home_angles, model.geometry().homePose());
    ASSERT_TRUE(s.converged()) << toString(s.status) << ": " << s.message;
    measured[axis] = push / (s.pose[axis] - model.geometry().homePose()[axis]);
  }
  const double pitch = model.geometry().actuator(0).screw_lead / (2.0 * M_PI);
  const double torsion = config.hinge.parameters().stiffness(hinge::kTorsion, hinge::kTorsion);
  const double back_drive = torsion / (2.0 * pitch * pitch);
  const kinematics::StiffnessSummary analytic = kinematics::stiffnessAt(
      model.geometry(), model.geometry().homePose(), Vector6d::Constant(kinematics::legAxialStiffness(3.15e8, back_drive)),
      Eigen::Vector3d::Zero());
  // Measured 136.5843 / 136.5846 / 661.1455 N/um against 136.5846 / 136.5846 / 661.1449: within
  // 2.2e-6 (the issue allows 0.5 %, and 0.1 % between x and y); ten times that is asserted.
  EXPECT_NEAR(measured[0] / analytic.lateral_x, 1.0, 2e-5);
  EXPECT_NEAR(measured[1] / analytic.lateral_y, 1.0, 2e-5);
  EXPECT_NEAR(measured[2] / analytic.vertical, 1.0, 2e-5);
  EXPECT_NEAR(measured[0] / measured[1], 1.0, 2e-5);
}

TEST(CompliantModel, ActuatorStiffnessActsInSeriesWithTheHinges) {
  // An actuator as stiff as one hinge: each leg becomes three springs of 3.15e8 N/m (plus the
  // screw back-drive) in series, and the lateral stiffness follows the analytic K.
  HexapodConfig config = withSoftHinges(1e-9);
  config.actuator_stiffness = 3.15e8;
  CompliantModel model(config, unloaded());
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  const Vector6d motors = model.motorAngles(home, true);
  workspace.solve(motors, home);
  workspace.setExternalLoad(Eigen::Vector3d(1000.0, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const StaticSolution s = workspace.solve(motors, home);
  ASSERT_TRUE(s.converged()) << s.message;
  const double measured = 1000.0 / (s.pose[0] - home[0]);
  const double pitch = model.geometry().actuator(0).screw_lead / (2.0 * M_PI);
  const double back_drive = config.hinge.parameters().stiffness(hinge::kTorsion, hinge::kTorsion) / (2.0 * pitch * pitch);
  const double k_leg = 1.0 / (2.0 / 3.15e8 + 1.0 / 3.15e8 + 1.0 / back_drive);
  const kinematics::StiffnessSummary analytic =
      kinematics::stiffnessAt(model.geometry(), home, Vector6d::Constant(k_leg), Eigen::Vector3d::Zero());
  // Same agreement as the rigid-actuator case (2e-6 measured there).
  EXPECT_NEAR(measured / analytic.lateral_x, 1.0, 2e-5);
  // And with the spiral correction the commanded pose is still reached without load.
  workspace.setExternalLoad(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  Pose pose = home;
  pose[5] += 0.6 * units::kDeg;
  const StaticSolution moved = workspace.solve(model.motorAngles(pose, true), pose);
  ASSERT_TRUE(moved.converged());
  EXPECT_LT((moved.pose - pose).cwiseAbs().maxCoeff(), 2e-14);  // measured 2.4e-15
}

// A hexapod whose leg `leg` differs in axial stiffness from the others: the displacement of
// the compliant model under 1 kN along x, y and z against the analytic compliance with each
// leg's own k_leg (HexapodConfig::legAxialStiffness and the screws' back-drive), and against
// the compliance with that leg as stiff as the others (what ignoring the leg's value gives).
struct OneLegDiffers {
  double worst = 0.0;         // relative, against the analytic compliance with the leg's value
  double best_uniform = 1e9;  // relative, against the compliance ignoring it
};

OneLegDiffers compliantAgainstAnalytic(const HexapodConfig& config, int leg) {
  CompliantModel model(config, unloaded());
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  const Vector6d motors = model.motorAngles(home, true);
  const double pitch = model.geometry().actuator(0).screw_lead / (2.0 * M_PI);
  const double back_drive = config.hinge.parameters().stiffness(hinge::kTorsion, hinge::kTorsion) / (2.0 * pitch * pitch);
  Vector6d k_leg = config.legAxialStiffness();
  for (int i = 0; i < 6; ++i) k_leg[i] = 1.0 / (1.0 / k_leg[i] + 1.0 / back_drive);  // and the screw back-drive
  const kinematics::Matrix6d C = kinematics::stiffnessMatrix(model.geometry(), home, k_leg).inverse();
  Vector6d uniform = k_leg;
  uniform[leg] = k_leg[(leg + 1) % 6];
  const kinematics::Matrix6d C_uniform = kinematics::stiffnessMatrix(model.geometry(), home, uniform).inverse();
  OneLegDiffers r;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d f = Eigen::Vector3d::Zero();
    f[axis] = 1000.0;
    workspace.setExternalLoad(f, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const StaticSolution s = workspace.solve(motors, home);
    EXPECT_TRUE(s.converged()) << s.message;
    kinematics::Vector6d wrench = kinematics::Vector6d::Zero();
    wrench.head<3>() = f;
    const Eigen::Vector3d expected = (C * wrench).head<3>();
    r.worst = std::max(r.worst, (s.pose.head<3>() - home.head<3>() - expected).norm() / expected.norm());
    const Eigen::Vector3d without = (C_uniform * wrench).head<3>();
    r.best_uniform = std::min(r.best_uniform, (s.pose.head<3>() - home.head<3>() - without).norm() / without.norm());
  }
  return r;
}

TEST(CompliantModel, OneLegsOwnActuatorStiffnessActsOnThatLegOnly) {
  // Leg 3 with an actuator of 1e8 N/m, the others rigid (hexapod file `legs:`).
  HexapodConfig config = withSoftHinges(1e-9);
  config.legs[2].actuator_stiffness = 1e8;
  const Vector6d k_leg = config.legAxialStiffness();
  EXPECT_DOUBLE_EQ(k_leg[2], kinematics::legAxialStiffness(3.15e8, 1e8));
  EXPECT_DOUBLE_EQ(k_leg[0], kinematics::legAxialStiffness(3.15e8));
  const OneLegDiffers r = compliantAgainstAnalytic(config, 2);
  // Measured 2.9e-4 (2.2e-6 with equal legs): the soft leg tilts the platform under a lateral
  // force, the tilt twists the legs and the screws' passive spiral (eq. 13) moves the nuts, a
  // coupling the analytic K leaves out; the issue expects a few 1e-4 between the compliant model
  // and an independent one. Ten times the residual is asserted. Ignoring leg 3's own stiffness
  // would miss by more than 1 %.
  EXPECT_LT(r.worst, 3e-3);
  EXPECT_GT(r.best_uniform, 1e-2);
  std::printf("one soft actuator: compliant vs analytic, worst relative %.3g\n", r.worst);
}

TEST(CompliantModel, OneHingesOwnStiffnessActsOnThatHingeOnly) {
  // The platform hinge of leg 5 with a third of the shared axial stiffness and twice its
  // bending (which K leaves out and the soft-bending limit makes negligible).
  HexapodConfig config = withSoftHinges(1e-9);
  hinge::HingeModelParameters p = config.hinge.parameters();
  hinge::Matrix6d K = p.stiffness.matrix();
  K(hinge::kAxial, hinge::kAxial) = 1.05e8;
  K(hinge::kBendX, hinge::kBendX) *= 2.0;
  p.stiffness = hinge::HingeStiffness::fromMatrix(K);
  config.legs[4].platform_hinge = hinge::HingeModel(p);
  EXPECT_DOUBLE_EQ(config.legAxialStiffness()[4], kinematics::legAxialStiffness(3.15e8, 1.05e8, std::numeric_limits<double>::infinity()));
  EXPECT_DOUBLE_EQ(config.legAxialStiffness()[3], kinematics::legAxialStiffness(3.15e8));
  const OneLegDiffers r = compliantAgainstAnalytic(config, 4);
  // Measured 2.2e-4: the leg is half as stiff as the others (7.9e7 against 1.6e8 N/m with its
  // hinges in series); as with the soft actuator above, the tilt it causes twists the legs and
  // the passive spiral moves the nuts, which K leaves out. Ten times the residual is asserted;
  // ignoring the hinge's own value misses by over 1 %.
  EXPECT_LT(r.worst, 3e-3);
  EXPECT_GT(r.best_uniform, 1e-2);
  std::printf("one soft hinge: compliant vs analytic, worst relative %.3g\n", r.worst);
}

TEST(CompliantModel, EachLegsScrewIsItsOwn) {
  // Legs 2 and 5 left-handed, leg 3 with a 2 mm lead: the model's screws (Simbody screw
  // mobilizers of each leg's pitch) and the rigid IK's passive spiral per leg (eq. 13) agree,
  // so commanding with the correction puts the platform where it was commanded; the spiral of
  // the shared screw would not.
  HexapodConfig config = withSoftHinges(1e-9);
  config.legs[1].screw_hand = config.legs[4].screw_hand = kinematics::ScrewHand::kLeft;
  config.legs[2].screw_lead = 2e-3;
  CompliantModel model(config, unloaded());
  ModelWorkspace workspace(model);
  EXPECT_LT(kinematics::signedPitch(model.geometry().actuator(1)), 0.0);
  EXPECT_DOUBLE_EQ(kinematics::signedPitch(model.geometry().actuator(2)), 2e-3 / (2.0 * M_PI));
  Pose pose = model.geometry().homePose();
  pose[5] += 0.6 * units::kDeg;  // yaw twists every leg
  pose[0] += 2e-3;
  const StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
  ASSERT_TRUE(s.converged()) << s.message;
  // Motor angles from the shared screw's spiral, for comparison.
  const CompliantModel shared(withSoftHinges(1e-9), unloaded());
  Vector6d wrong = shared.motorAngles(pose, true);
  for (int i = 0; i < 6; ++i)  // the same active length, turned by each leg's own pitch
    wrong[i] *= kinematics::signedPitch(shared.geometry().actuator(i)) / kinematics::signedPitch(model.geometry().actuator(i));
  const StaticSolution off = workspace.solve(wrong, pose);
  ASSERT_TRUE(off.converged()) << off.message;
  // Measured 1.6e-15 with each leg's spiral (ten times asserted), 3.1e-6 with the shared one.
  EXPECT_LT((s.pose - pose).cwiseAbs().maxCoeff(), 2e-14);
  EXPECT_GT((off.pose - pose).cwiseAbs().maxCoeff(), 1e-7);
  std::printf("each leg's screw: %.3g, shared spiral: %.3g\n", (s.pose - pose).cwiseAbs().maxCoeff(),
              (off.pose - pose).cwiseAbs().maxCoeff());
}

TEST(CompliantModel, AFailedSolveIsReportedAndTheNextStartsAfresh) {
  CompliantModel model(loadHexapodConfig(kHexapod));
  ModelWorkspace workspace(model);
  Pose pose = model.geometry().homePose();
  pose[0] += 3e-3;
  StaticOptions one_step;
  one_step.max_iterations = 1;
  const StaticSolution failed = workspace.solve(model.motorAngles(pose, true), pose, one_step);
  EXPECT_FALSE(failed.converged());
  EXPECT_EQ(failed.status, StaticStatus::kMaxIterations);
  EXPECT_EQ(failed.message.rfind("no convergence in 1 iterations: residual ", 0), 0u) << failed.message;
  EXPECT_STREQ(toString(failed.status), "not converged (iteration limit)");
  const StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
  EXPECT_TRUE(s.converged()) << s.message;
  EXPECT_EQ(s.jacobian_builds, 1);
}

TEST(CompliantModel, GravityLoadsTheLegsAndTheMotors) {
  // Zenith, 1.2 t: six legs carry the weight of platform, payload and the upper leg halves.
  const HexapodConfig config = loadHexapodConfig(kHexapod);
  CompliantModel model(config);
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  const StaticSolution s = workspace.solve(model.motorAngles(home, true), home);
  ASSERT_TRUE(s.converged()) << s.message;
  const double cos_leg = home[2] / model.geometry().homeLength(0);
  const double carried = (config.payload.mass + config.platform.mass) * 9.80665;
  double total = 0.0;
  for (const double f : s.leg_axial_force) total += f * cos_leg;
  // The legs also carry part of their own weight (the nuts and half the rest), so the vertical
  // sum exceeds the platform's weight by at most the leg masses; compression is negative.
  EXPECT_LT(total, -carried);
  EXPECT_GT(total, -carried - 6 * 17.0 * 9.80665);
  // The load tries to turn the screw: the motor holds T = F·pitch (lead 1 mm), where F is the
  // force in the screw pair, the base hinge's less the weight of housing and screw along the leg.
  const double pitch = 1e-3 / (2 * M_PI);
  const double lower_weight = (config.leg_bodies.housing_mass + config.leg_bodies.screw_mass) * 9.80665 * cos_leg;
  for (std::size_t leg = 0; leg < 6; ++leg) {
    const double expected = (std::abs(s.leg_axial_force[leg]) - lower_weight) * pitch;
    // Agreement to six digits measured (the hinges' bending takes a trace of the load).
    EXPECT_NEAR(std::abs(s.motor_torque[leg]) / expected, 1.0, 1e-5);
  }
  EXPECT_TRUE(s.limit_violations.empty());
}

TEST(CompliantModel, TheStopEngagesBeyondTheRotationLimit) {
  // 30 mm sideways bends the hinges about 2.6°, past the 2.5° stop (and the 10 mm stroke, which
  // is reported as a limit violation, not refused: the model still solves).
  CompliantModel model(loadHexapodConfig(kHexapod), unloaded());
  ModelWorkspace workspace(model);
  Pose pose = model.geometry().homePose();
  pose[0] += 30e-3;
  const StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
  ASSERT_TRUE(s.converged()) << s.message;
  int engaged = 0;
  for (const auto& h : s.hinges) engaged += h.stop_engaged ? 1 : 0;
  EXPECT_GT(engaged, 0);
  EXPECT_FALSE(s.limit_violations.empty());
  for (const auto& h : s.hinges)
    if (h.stop_engaged) {
      EXPECT_GE(std::max(std::abs(h.bend_x), std::abs(h.bend_y)), 2.5 * units::kDeg);
    }
}

TEST(ModelWorkspace, WorkspacesOfOneModelDoNotShareLoadsOrHistory) {
  const CompliantModel model(loadHexapodConfig(kHexapod));
  Pose pose = model.geometry().homePose();
  pose[0] += 3e-3;
  const Vector6d motors = model.motorAngles(pose, true);
  ModelWorkspace pushed(model), plain(model);
  pushed.setExternalLoad(Eigen::Vector3d(2000.0, 0.0, 0.0), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  const StaticSolution a = pushed.solve(motors, pose);
  const StaticSolution b = plain.solve(motors, pose);
  ASSERT_TRUE(a.converged() && b.converged());
  // 2 kN at about 140 N/um moves the platform some 14 um; the other workspace does not see it.
  EXPECT_GT(a.pose[0] - b.pose[0], 10e-6);
  // A workspace that solved other commands first (and keeps their Jacobian) ends where a new
  // one does, to the solver's step tolerance (1e-12).
  ModelWorkspace used(model);
  Pose other = pose;
  other[5] += 0.5 * units::kDeg;
  ASSERT_TRUE(used.solve(model.motorAngles(other, true), other).converged());
  const StaticSolution c = used.solve(motors, pose);
  ASSERT_TRUE(c.converged());
  EXPECT_LT((c.pose - b.pose).cwiseAbs().maxCoeff(), 3e-15);  // measured 3.0e-16, about a tenth of the tolerance
  EXPECT_EQ(used.counters().solves, 2);
  EXPECT_GE(used.counters().jacobian_builds, 1);
  EXPECT_GT(used.counters().residual_evaluations, used.counters().iterations);
}

TEST(CompliantModel, PivotDriftMovesTheHingeCentresOfTheWholeModel) {
  // 6 mm sideways bends the hinges about 0.5°; a drift of 0.05 m/rad along the leg moves each
  // rotation centre some 0.4 mm along its hinge frame's z (from the base toward the platform).
  // Base and platform hinge of a leg bend by nearly the same angle, so the leg shifts nearly as
  // a whole and the platform keeps only the difference: 63 nm measured, against 1e-12 m of
  // solver tolerance; 10 nm asserted.
  HexapodConfig config = loadHexapodConfig(kHexapod);
  const CompliantModel ideal(config, unloaded());
  hinge::HingeModelParameters p = config.hinge.parameters();
  p.pivot = {0.05, 0.0};
  config.hinge = hinge::HingeModel(p);
  const CompliantModel drifting(config, unloaded());
  Pose pose = ideal.geometry().homePose();
  pose[0] += 6e-3;
  ModelWorkspace a(ideal), b(drifting);
  const StaticSolution s_ideal = a.solve(ideal.motorAngles(pose, true), pose);
  const StaticSolution s_drift = b.solve(drifting.motorAngles(pose, true), pose);
  ASSERT_TRUE(s_ideal.converged() && s_drift.converged());
  EXPECT_GT((s_drift.pose - s_ideal.pose).head<3>().norm(), 10e-9);
}

// The solver's grouped Jacobian (6 + 2·max(n_leg) residual evaluations) against the one built
// column by column, at a solved loaded equilibrium away from home, with one leg carrying an
// extra unknown (a compliant actuator) so that the groups are of unequal legs.
TEST(ModelWorkspace, GroupedJacobianEqualsTheColumnByColumnOne) {
  HexapodConfig config = loadHexapodConfig(kHexapod);
  config.legs[4].actuator_stiffness = 2e8;
  CompliantModel model(config);
  ModelWorkspace workspace(model);
  Pose pose = model.geometry().homePose();
  pose[0] += 3e-3;
  pose[4] += 0.3 * units::kDeg;
  ASSERT_TRUE(workspace.solve(model.motorAngles(pose, true), pose).converged());
  const ModelWorkspace::Counters before = workspace.counters();
  const Eigen::MatrixXd grouped = comparison::equilibriumJacobian(workspace, true);
  const long evaluations = workspace.counters().residual_evaluations - before.residual_evaluations;
  const Eigen::MatrixXd dense = comparison::equilibriumJacobian(workspace, false);
  ASSERT_EQ(grouped.rows(), 6 + 6 * 7 + 1);
  EXPECT_EQ(evaluations, 6 * 2 + 8 * 2);  // the platform's 6 columns, then 8 groups (leg 5 has 8 unknowns)
  // Row by row, relative to the row's largest entry: the platform's rows (forces and moments of
  // very different sizes from the legs') are held to their own scale.
  double difference = 0.0;
  for (Eigen::Index r = 0; r < dense.rows(); ++r)
    difference = std::max(difference, (grouped.row(r) - dense.row(r)).cwiseAbs().maxCoeff() / dense.row(r).cwiseAbs().maxCoeff());
  // Measured 1.2e-14 of the row's largest entry: only rounding, the perturbations being the same
  // (the leg blocks are differenced alike, the platform rows summed in another order); ten times that.
  EXPECT_LT(difference, 1e-13);
  // The blocks coupling two different legs are zero in both: leg 2's rows do not move when leg
  // 1's unknowns do (the structure the grouping rests on).
  EXPECT_EQ(dense.block(6 + 7, 6, 7, 7).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(grouped.block(6, 6 + 7, 7, 7).cwiseAbs().maxCoeff(), 0.0);
  std::printf("grouped vs column-by-column Jacobian: %.3g of each row's largest entry, %ld residual evaluations\n",
              difference, evaluations);
}

}  // namespace
}  // namespace hexbench::sim
