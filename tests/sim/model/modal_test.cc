// Modes and frequency responses of the compliant hexapod (issue 16), checked three ways: the
// rigid-leg limit against the rigid platform on the analytic K, a time-domain run of the Simbody
// model started in a mode, and the modes' own M-orthonormality and effective-mass sums.
#include "sim/model/model_comparison.h"
#include "sim/model/modal.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/units.h"
#include "kinematics/stiffness.h"
#include "sim/config/hexapod_reader.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using kinematics::Vector6d;
const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

// Modes at the home command's equilibrium.
ModalAnalysis homeModes(const HexapodConfig& config, const ModelOptions& options, Linearization* out = nullptr) {
  const CompliantModel model(config, options);
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  const StaticSolution s = workspace.solve(model.motorAngles(home, true), home);
  EXPECT_TRUE(s.converged()) << s.message;
  const Linearization lin = workspace.linearize();
  if (out) *out = lin;
  return modalAnalysis(lin, model.geometry().characteristicLength());
}

// The default hexapod with the hinges' bending stiffness `factor` times the paper's.
HexapodConfig withBending(double factor) {
  HexapodConfig c = loadHexapodConfig(kHexapod);
  hinge::HingeModelParameters p = c.hinge.parameters();
  hinge::Matrix6d K = p.stiffness.matrix();
  K(hinge::kBendX, hinge::kBendX) *= factor;
  K(hinge::kBendY, hinge::kBendY) *= factor;
  p.stiffness = hinge::HingeStiffness::fromMatrix(K);
  c.hinge = hinge::HingeModel(p);
  return c;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

// The six platform modes of the rigid-leg limit against the rigid platform on the analytic K:
// gravity off, legs almost massless, bending 1e-9 of the paper's, torsion and shear kept. Each
// leg's k is its two hinges in series with the screw back-drive: an axial force F turns the nut
// against the hinges' torsion (2/K_t per N·m, compliant_model_test) and, with a servo of
// stiffness k_s at the motor, the screw against the loop (1/(ratio²·k_s)), so
// δ = p²·F·(2/K_t + 1/(ratio²·k_s)). The rigid body's mass matrix is built from the hexapod
// file's masses, centres of mass and principal inertias, not taken from Simbody. Returns the
// largest relative difference.
double rigidLegLimit(double servo_stiffness) {
  HexapodConfig config = withBending(1e-9);
  config.leg_bodies = {1e-6, 1e-6, 1e-6};
  config.drive.servo_stiffness = servo_stiffness;
  ModelOptions o;
  o.gravity = false;
  const ModalAnalysis a = homeModes(config, o);
  const CompliantModel model(config, o);
  const kinematics::HexapodGeometry& g = model.geometry();
  const double pitch = g.actuator(0).screw_lead / (2.0 * units::kPi);
  const hinge::Matrix6d& Kh = config.hinge.parameters().stiffness.matrix();
  const double ratio = config.drive.harmonic_ratio;
  const double back_drive = 1.0 / (pitch * pitch * (2.0 / Kh(hinge::kTorsion, hinge::kTorsion) +
                                                    1.0 / (ratio * ratio * servo_stiffness)));
  const double k_leg = 1.0 / (2.0 / Kh(hinge::kAxial, hinge::kAxial) + 1.0 / back_drive);
  const kinematics::Matrix6d K = kinematics::stiffnessMatrix(g, g.homePose(), Vector6d::Constant(k_leg));
  // Kinetic energy ½m|v + ω×c|² + ½ωᵀI_cω about the pivot, in [x, y, z, rx, ry, rz].
  kinematics::Matrix6d M = kinematics::Matrix6d::Zero();
  for (const RigidBodyConfig& body : {config.platform, config.payload}) {
    const Eigen::Matrix3d S = skew(body.center_of_mass);
    M.topLeftCorner<3, 3>() += body.mass * Eigen::Matrix3d::Identity();
    M.topRightCorner<3, 3>() += -body.mass * S;
    M.bottomLeftCorner<3, 3>() += body.mass * S;
    M.bottomRightCorner<3, 3>() += Eigen::Matrix3d(body.principal_inertia.asDiagonal()) - body.mass * S * S;
  }
  Eigen::GeneralizedSelfAdjointEigenSolver<kinematics::Matrix6d> rigid(K, M);
  std::vector<double> platform;
  for (const Mode& m : a.modes)
    if (m.platformMode() && platform.size() < 6) platform.push_back(m.frequency);
  EXPECT_EQ(platform.size(), 6u);
  double worst = 0.0;
  for (std::size_t i = 0; i < 6 && i < platform.size(); ++i) {
    const double expected = std::sqrt(rigid.eigenvalues()[Eigen::Index(i)]) / (2.0 * units::kPi);
    worst = std::max(worst, std::abs(platform[i] / expected - 1.0));
    std::printf("rigid-leg limit, servo %g: mode %zu %.4f Hz, rigid body on K %.4f Hz\n", servo_stiffness, i + 1,
                platform[i], expected);
  }
  return worst;
}

TEST(Modes, RigidLegLimitIsTheRigidPlatformOnTheAnalyticStiffness) {
  const double held = rigidLegLimit(std::numeric_limits<double>::infinity());
  // Measured 1.9e-7 (the issue asks 1e-4): what is left is the bending kept at 1e-9, the legs'
  // 1e-6 kg and the moment the screw reaction puts on the platform, which J leaves out. Ten
  // times the residual is asserted.
  EXPECT_LT(held, 1.5e-6);
  // A position loop softens each leg by the screw's back-drive against it. Through a 1 mm lead
  // and a 100:1 harmonic drive a loop of 1e-3 N·m/rad at the motor is already 4e8 N/m of leg,
  // as stiff as the hinges, so a much softer loop than any real one is taken to make the path
  // matter (the z mode drops from 113 to 96 Hz). Measured 8.8e-7 against K with it; ten times
  // is asserted.
  const double servo = rigidLegLimit(1e-3);
  EXPECT_LT(servo, 1e-5);
  std::printf("rigid-leg limit: worst relative %.3g held, %.3g with a servo\n", held, servo);
}

TEST(Modes, AreMOrthonormalAndTheirEffectiveMassesAddUpToThePlatforms) {
  for (const bool payload : {true, false}) {
    ModelOptions o;
    o.payload = payload;
    const HexapodConfig config = loadHexapodConfig(kHexapod);
    const ModalAnalysis a = homeModes(config, o);
    // Measured 3.6e-15: Eigen's solver normalises to rounding.
    EXPECT_LT(a.orthonormality_error, 1e-9);
    Vector6d sum = Vector6d::Zero(), platform_sum = Vector6d::Zero();
    for (const Mode& m : a.modes) sum += m.effective_mass, platform_sum += m.platform_effective_mass;
    // The platform-only form: the platform's and payload's mass and inertia about the pivot, from the file.
    const double mass = config.platform.mass + (payload ? config.payload.mass : 0.0);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(a.platform_total_mass[d], mass, 1e-9 * mass) << d;
    // The finite-element form: every mobile body, its masses from the file (six legs of housing,
    // screw and nut; 1402 kg with the payload).
    const double mobile = mass + 6.0 * (config.leg_bodies.housing_mass + config.leg_bodies.screw_mass + config.leg_bodies.nut_mass);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(a.total_mass[d], mobile, 1e-9 * mobile) << d;
    if (payload) {
      EXPECT_NEAR(a.total_mass[0], 1402.0, 1e-6);
    }
    // Measured 4e-16 relative; the issue asks 1e-6.
    EXPECT_LT(((sum - a.total_mass).cwiseQuotient(a.total_mass)).cwiseAbs().maxCoeff(), 1e-9);
    EXPECT_LT(((platform_sum - a.platform_total_mass).cwiseQuotient(a.platform_total_mass)).cwiseAbs().maxCoeff(), 1e-9);
    // The bodies' kinetic energies, from their own velocities and inertias, add up to the mode's
    // (phi^T M phi = 1): an independent construction of the mass matrix. Measured 2e-15.
    for (const Mode& m : a.modes) {
      double energy = 0.0;
      for (const BodyInMode& b : m.bodies) energy += b.energy;
      EXPECT_NEAR(energy, 1.0, 1e-9) << m.frequency;
      // The platform body's share is the platform energy computed from M's platform block.
      EXPECT_NEAR(m.bodies.front().energy, m.platform_energy, 1e-9) << m.frequency;
    }
    // The tangent stiffness is symmetric to its differencing error (measured 1.05e-8).
    EXPECT_LT(a.asymmetry, 1e-7);
  }
}

// Which bodies move: the default hexapod's six lowest modes are its housings turning about their
// legs (the hinges' torsion, the softest), the seventh the platform shifting along x; the
// description says so, body by body. The finite-element effective mass of mode 7 along x counts the
// legs moving with it: 1250 kg, against 1196 kg with the platform alone moving rigidly.
TEST(Modes, SayWhichBodiesMoveAndHow) {
  ModelOptions o;
  o.payload = true;
  const ModalAnalysis a = homeModes(loadHexapodConfig(kHexapod), o);
  ASSERT_GE(a.modes.size(), 7u);
  for (std::size_t i = 0; i < 6; ++i) {
    const Mode& m = a.modes[i];
    double housings = 0.0;
    for (std::size_t b = 0; b < m.bodies.size(); ++b)
      if (a.bodies[b].name == "housing") {
        housings += m.bodies[b].energy;
        if (m.bodies[b].energy > 0.05) {
          EXPECT_STREQ(m.bodies[b].how(), "turning") << i;
        }
      }
    EXPECT_GT(housings, 0.9) << i;
    EXPECT_EQ(m.description.rfind("housings turning", 0), 0u) << m.description;
  }
  EXPECT_EQ(a.modes[6].description.rfind("platform 97", 0), 0u) << a.modes[6].description;
  EXPECT_NEAR(a.modes[6].effective_mass[0], 1249.85, 0.05);
  EXPECT_NEAR(a.modes[6].platform_effective_mass[0], 1196.02, 0.05);
}

TEST(Modes, AServoScrewCarriesItsRotorsInertia) {
  // With a position loop each screw is a coordinate of its own, held by the loop through the
  // harmonic drive; the rotor's inertia, reflected by the ratio squared, lowers the screws' own
  // modes and leaves the platform's (which hardly turn the screws) nearly where they are.
  HexapodConfig config = loadHexapodConfig(kHexapod);
  config.drive.servo_stiffness = 50.0;  // N·m/rad at the motor
  const ModalAnalysis light = homeModes(config, ModelOptions{});
  config.drive.rotor_inertia = 1e-4;  // kg·m² at the motor
  const ModalAnalysis heavy = homeModes(config, ModelOptions{});
  const ModalAnalysis held = homeModes(loadHexapodConfig(kHexapod), ModelOptions{});
  ASSERT_EQ(light.modes.size(), held.modes.size() + 6);  // six screws more
  // The highest mode (a screw spinning on the loop) against the loop and the reflected rotor:
  // f = sqrt(k / J) / 2π at the motor, the screw's own inertia small beside 1 kg·m².
  const double expected = std::sqrt(50.0 / 1e-4) / (2.0 * units::kPi);
  double nearest = 0.0;
  for (const Mode& m : heavy.modes)
    if (std::abs(m.frequency - expected) < std::abs(nearest - expected)) nearest = m.frequency;
  std::printf("servo screws: highest mode %.1f Hz light, %.1f Hz with the rotor (loop and rotor alone %.1f Hz)\n",
              light.modes.back().frequency, nearest, expected);
  // Measured 9e-4 (the screw's own inertia and its coupling to the nut and the hinges); ten times
  // is asserted.
  EXPECT_NEAR(nearest / expected, 1.0, 1e-2);
  EXPECT_GT(light.modes.back().frequency, 10.0 * nearest);
}

TEST(Modes, TheComplianceAtZeroFrequencyIsTheStaticSolversCompliance) {
  // The modal sum at 0 Hz against finite differences of whole static solves: ±10 N along each
  // axis (and ±10 N·m about each) at the payload's centre of mass, the pivot's displacement.
  const HexapodConfig config = loadHexapodConfig(kHexapod);
  const CompliantModel model(config);
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  const kinematics::Vector6d motors = model.motorAngles(home, true);
  ASSERT_TRUE(workspace.solve(motors, home).converged());
  const ModalAnalysis modal = modalAnalysis(workspace.linearize(), model.geometry().characteristicLength());
  const Eigen::Vector3d p_CQ = config.payload.center_of_mass;  // the pivot is P's origin, R_BP = I at home
  const Matrix6c C = complianceAt(modal, ModalDamping{}, 0.0, p_CQ);
  double worst = 0.0;
  for (int input = 0; input < 6; ++input) {
    kinematics::Vector6d motion[2];
    for (int side = 0; side < 2; ++side) {
      Eigen::Vector3d f = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
      (input < 3 ? f : moment)[input % 3] = side == 0 ? 10.0 : -10.0;
      workspace.setExternalLoad(f, moment, p_CQ);
      const StaticSolution s = workspace.solve(motors, home);
      ASSERT_TRUE(s.converged()) << s.message;
      motion[side] = kinematics::poseError(s.pose, home);
    }
    const kinematics::Vector6d column = (motion[0] - motion[1]) / 20.0;
    const double scale = C.col(input).cwiseAbs().maxCoeff();
    worst = std::max(worst, (C.col(input).real() - column).cwiseAbs().maxCoeff() / scale);
    EXPECT_LT(C.col(input).imag().cwiseAbs().maxCoeff(), 1e-12 * scale);
  }
  workspace.setExternalLoad(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  // Measured 6.5e-8, relative to each column's largest entry: the differencing of the tangent
  // stiffness and the solves' own convergence. Ten times is asserted.
  EXPECT_LT(worst, 7e-7);
  std::printf("compliance at 0 Hz vs static solves: worst relative %.3g\n", worst);
}

// The frequency of a sampled oscillation from its zero crossings (linear interpolation between
// samples), mean removed.
double crossingFrequency(const std::vector<double>& x, double interval) {
  double mean = 0.0;
  for (double v : x) mean += v / double(x.size());
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double a = x[i - 1] - mean, b = x[i] - mean;
    if ((a < 0.0) != (b < 0.0)) crossings.push_back(interval * (double(i - 1) + a / (a - b)));
  }
  if (crossings.size() < 3) return 0.0;
  return 0.5 * double(crossings.size() - 1) / (crossings.back() - crossings.front());
}

TEST(Modes, TheSimbodyModelStartedInAModeOscillatesAtItsFrequency) {
  // The undamped model, displaced from its equilibrium along a platform mode and released,
  // integrated in time (Simbody's Runge–Kutta–Merson); the frequency of the pivot's dominant
  // motion from zero crossings over 20 periods against the eigenvalue's. The first platform
  // mode and the first of another shape (the default hexapod's modes 1-6 are the legs' own, in
  // which the pivot hardly moves).
  const HexapodConfig config = loadHexapodConfig(kHexapod);
  const CompliantModel model(config);
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  ASSERT_TRUE(workspace.solve(model.motorAngles(home, true), home).converged());
  const ModalAnalysis a = modalAnalysis(workspace.linearize(), model.geometry().characteristicLength());
  int checked = 0;
  for (std::size_t i = 0; i < a.modes.size() && checked < 2; ++i) {
    const Mode& mode = a.modes[i];
    if (!mode.platformMode()) continue;
    if (checked == 1 && mode.frequency < a.modes[i - 1].frequency * 1.01) continue;  // not its pair's twin
    Eigen::Index dominant = 0;
    kinematics::Vector6d weighed = mode.pivot.cwiseAbs();
    weighed.tail<3>() *= model.geometry().characteristicLength();
    weighed.maxCoeff(&dominant);
    const double amplitude = 1e-6 / weighed[dominant];  // 1 um at the pivot or at the hinges
    const double periods = 20.0, interval = 1.0 / (mode.frequency * 64.0);
    const std::vector<kinematics::Vector6d> motion =
        comparison::freeVibration(workspace, amplitude * mode.shape, periods / mode.frequency, interval);
    std::vector<double> x;
    for (const kinematics::Vector6d& m : motion) x.push_back(m[dominant]);
    const double measured = crossingFrequency(x, interval);
    std::printf("time domain: mode %zu (%s) %.4f Hz, oscillation %.4f Hz\n", i + 1, mode.name.c_str(), mode.frequency, measured);
    // Measured 1.3e-5 for both (the issue asks 0.1 %): zero crossings interpolated linearly
    // between 64 samples per period. Ten times is asserted.
    EXPECT_NEAR(measured / mode.frequency, 1.0, 1.5e-4) << mode.name;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

// Each hinge's part of the stiffness, built by differencing that hinge's force alone, against
// the whole K: with gravity off the hinges are the only elastic elements of a hexapod with rigid
// actuators, so their twelve parts add up to K. Measured max|Σ K_h − K| / max|K| = 3.4e-11 (the
// central differences' own error, the symmetrization taken out); allowed 5e-10.
TEST(Modes, TheHingesPartsOfTheStiffnessAddUpToIt) {
  ModelOptions options;
  options.gravity = false;
  const CompliantModel model(loadHexapodConfig(kHexapod), options);
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  ASSERT_TRUE(workspace.solve(model.motorAngles(home, true), home).converged());
  const Linearization lin = workspace.linearize(1e-7, true);
  ASSERT_EQ(lin.hinge_stiffness.size(), 12u);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(lin.stiffness.rows(), lin.stiffness.cols());
  for (const Eigen::MatrixXd& k : lin.hinge_stiffness) sum += k;
  sum = 0.5 * (sum + sum.transpose());
  const double relative = (sum - lin.stiffness).cwiseAbs().maxCoeff() / lin.stiffness.cwiseAbs().maxCoeff();
  std::printf("max|sum K_h - K| / max|K| = %.3g\n", relative);
  EXPECT_LT(relative, 5e-10);
  // Without the request there is nothing per hinge (and nothing is computed for it).
  EXPECT_TRUE(workspace.linearize().hinge_stiffness.empty());
}

// Hinges alike give every mode their ratio; two groups of hinges give each mode a ratio between
// theirs, by the energy each group carries in it; stiffness-proportional damping scales with the
// mode's frequency over each hinge's reference frequency.
TEST(Modes, HingesOfDifferentDampingGiveEachModeItsEnergyWeightedRatio) {
  const CompliantModel model(loadHexapodConfig(kHexapod));
  ModelWorkspace workspace(model);
  const Pose home = model.geometry().homePose();
  ASSERT_TRUE(workspace.solve(model.motorAngles(home, true), home).converged());
  const Linearization lin = workspace.linearize(1e-7, true);
  const ModalAnalysis modal = modalAnalysis(lin, model.geometry().characteristicLength());
  const std::vector<HingeRatio> alike(12, HingeRatio{0.03, 50.0});
  for (const double r : hingeWeightedRatios(modal, lin, alike, ModalDamping::Kind::kModal)) EXPECT_NEAR(r, 0.03, 1e-15);
  const std::vector<double> proportional = hingeWeightedRatios(modal, lin, alike, ModalDamping::Kind::kStiffnessProportional);
  for (std::size_t i = 0; i < modal.modes.size(); ++i)
    EXPECT_NEAR(proportional[i], 0.03 * modal.modes[i].frequency / 50.0, 1e-12 * proportional[i]);
  // Leg 1's two hinges at 0.2, the others at 0.01.
  std::vector<HingeRatio> one_leg(12, HingeRatio{0.01, 50.0});
  one_leg[0].ratio = one_leg[6].ratio = 0.2;
  const std::vector<double> ratios = hingeWeightedRatios(modal, lin, one_leg, ModalDamping::Kind::kModal);
  bool some_above = false;
  for (std::size_t i = 0; i < ratios.size(); ++i) {
    EXPECT_GE(ratios[i], 0.01 - 1e-12);
    EXPECT_LE(ratios[i], 0.2 + 1e-12);
    some_above = some_above || ratios[i] > 0.011;
  }
  EXPECT_TRUE(some_above);
  // Each mode's ratio is 0.01 plus 0.19 times leg 1's share of its hinge strain energy, the share
  // computed here from the hinges' stiffness; some modes put a good part of it in leg 1.
  double largest_share = 0.0;
  for (std::size_t i = 0; i < modal.modes.size(); ++i) {
    const Eigen::VectorXd& phi = modal.modes[i].shape;
    double leg1 = 0.0, all = 0.0;
    for (std::size_t h = 0; h < 12; ++h) {
      const double e = phi.dot(lin.hinge_stiffness[h] * phi);
      all += e;
      if (h == 0 || h == 6) leg1 += e;
    }
    largest_share = std::max(largest_share, leg1 / all);
    EXPECT_NEAR(ratios[i], 0.01 + 0.19 * leg1 / all, 1e-12) << i;
  }
  EXPECT_GT(largest_share, 0.3);
  const Linearization without = workspace.linearize();
  EXPECT_THAT([&] { (void)hingeWeightedRatios(modal, without, one_leg, ModalDamping::Kind::kModal); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("no stiffness per hinge")));
}

}  // namespace
}  // namespace hexbench::sim
