// Modes and frequency responses of the compliant hexapod (issue 16), checked three ways: the
// rigid-leg limit against the rigid platform on the analytic K, a time-domain run of the Simbody
// model started in a mode, and the modes' own M-orthonormality and effective-mass sums.
#include "sim/model/modal.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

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

TEST(Modes, RigidLegLimitIsTheRigidPlatformOnTheAnalyticStiffness) {
  // Gravity off, legs almost massless, bending 1e-9 of the paper's, torsion and shear kept: the
  // six platform modes are those of the platform and payload as one rigid body on
  // K = Jᵀ·diag(k_leg)·J, each leg's k its two hinges in series with the screw back-drive through
  // their torsion (compliant_model_test). The rigid body's mass matrix is built here from the
  // hexapod file's masses, centres of mass and principal inertias, not taken from Simbody.
  HexapodConfig config = withBending(1e-9);
  config.leg_bodies = {1e-6, 1e-6, 1e-6};
  ModelOptions o;
  o.gravity = false;
  const ModalAnalysis a = homeModes(config, o);
  const CompliantModel model(config, o);
  const kinematics::HexapodGeometry& g = model.geometry();
  const double pitch = g.actuator(0).screw_lead / (2.0 * units::kPi);
  const hinge::Matrix6d& Kh = config.hinge.parameters().stiffness.matrix();
  const double back_drive = Kh(hinge::kTorsion, hinge::kTorsion) / (2.0 * pitch * pitch);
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
    if (!m.leg_local && platform.size() < 6) platform.push_back(m.frequency);
  ASSERT_EQ(platform.size(), 6u);
  double worst = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double expected = std::sqrt(rigid.eigenvalues()[i]) / (2.0 * units::kPi);
    worst = std::max(worst, std::abs(platform[std::size_t(i)] / expected - 1.0));
    std::printf("rigid-leg limit: mode %d %.4f Hz, rigid body on K %.4f Hz\n", i + 1, platform[std::size_t(i)], expected);
  }
  // Measured 1.4e-7 (the issue asks 1e-4): what is left is the bending kept at 1e-9, the legs'
  // 1e-6 kg and the moment the screw reaction puts on the platform, which J leaves out. Ten
  // times the residual is asserted.
  EXPECT_LT(worst, 1.5e-6);
  std::printf("rigid-leg limit: worst relative %.3g\n", worst);
}

TEST(Modes, AreMOrthonormalAndTheirEffectiveMassesAddUpToThePlatforms) {
  for (const bool payload : {true, false}) {
    ModelOptions o;
    o.payload = payload;
    const HexapodConfig config = loadHexapodConfig(kHexapod);
    const ModalAnalysis a = homeModes(config, o);
    // Measured 3.6e-15: Eigen's solver normalises to rounding.
    EXPECT_LT(a.orthonormality_error, 1e-9);
    Vector6d sum = Vector6d::Zero();
    for (const Mode& m : a.modes) sum += m.effective_mass;
    // The platform's and payload's mass and inertia about the pivot, from the file.
    const double mass = config.platform.mass + (payload ? config.payload.mass : 0.0);
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(a.total_mass[d], mass, 1e-9 * mass) << d;
    // Measured 4e-16 relative; the issue asks 1e-6.
    EXPECT_LT(((sum - a.total_mass).cwiseQuotient(a.total_mass)).cwiseAbs().maxCoeff(), 1e-9);
    // The tangent stiffness is symmetric to its differencing error (measured 1.05e-8).
    EXPECT_LT(a.asymmetry, 1e-7);
  }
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
    if (mode.leg_local || mode.platform_energy < 0.5) continue;
    if (checked == 1 && mode.frequency < a.modes[i - 1].frequency * 1.01) continue;  // not its pair's twin
    Eigen::Index dominant = 0;
    kinematics::Vector6d weighed = mode.pivot.cwiseAbs();
    weighed.tail<3>() *= model.geometry().characteristicLength();
    weighed.maxCoeff(&dominant);
    const double amplitude = 1e-6 / weighed[dominant];  // 1 um at the pivot or at the hinges
    const double periods = 20.0, interval = 1.0 / (mode.frequency * 64.0);
    const std::vector<kinematics::Vector6d> motion =
        workspace.freeVibration(amplitude * mode.shape, periods / mode.frequency, interval);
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

}  // namespace
}  // namespace hexbench::sim
