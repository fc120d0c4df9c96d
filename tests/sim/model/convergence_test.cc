// The solver across the whole allowed range of every stiffness in a hexapod file: each value
// either converges or fails for a reason the message names. And where the hinges' axial
// stiffness governs, the compliant sag agrees with the analytic K = Jᵀ·diag(k_leg)·J from the
// stiffest allowed hinge down to soft ones.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "kinematics/stiffness.h"
#include "sim/config/hexapod_reader.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using kinematics::Vector6d;
const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

// The default hexapod with one hinge-matrix diagonal entry set.
HexapodConfig withHingeStiffness(const std::vector<int>& entries, double value) {
  HexapodConfig c = loadHexapodConfig(kHexapod);
  hinge::HingeModelParameters p = c.hinge.parameters();
  hinge::Matrix6d K = p.stiffness.matrix();
  for (const int k : entries) K(k, k) = value;
  p.stiffness = hinge::HingeStiffness::fromMatrix(K);
  c.hinge = hinge::HingeModel(p);
  return c;
}

HexapodConfig withStopStiffness(double value) {
  HexapodConfig c = loadHexapodConfig(kHexapod);
  hinge::HingeModelParameters p = c.hinge.parameters();
  p.stop = hinge::MechanicalStop(p.stop.limit(), value);
  c.hinge = hinge::HingeModel(p);
  return c;
}

HexapodConfig withActuatorStiffness(double value) {
  HexapodConfig c = loadHexapodConfig(kHexapod);
  c.actuator_stiffness = value;
  return c;
}

// Every decade from `lowest` up to the largest allowed value.
std::vector<double> decades(double lowest, double largest) {
  std::vector<double> values;
  for (double v = lowest; v <= largest * (1.0 + 1e-9); v *= 10.0) values.push_back(v);
  return values;
}

struct Walk {
  const char* key;
  std::function<HexapodConfig(double)> config;
  std::vector<double> values;
  bool loaded;    // 1.2 t at zenith, or no load
  double move_x;  // m, the second command's offset along x from home
};

std::string describe(const Walk& walk, double value) { return std::string(walk.key) + " = " + std::to_string(value); }

TEST(Convergence, EveryStiffnessInItsAllowedRangeConvergesOrSaysWhy) {
  const std::vector<double> linear = decades(1.0, kMaxStiffness_N_per_m);
  const std::vector<double> rotational = decades(1e-3, kMaxRotationalStiffness_Nm_per_rad);
  const std::vector<Walk> walks = {
      {"axial_stiffness_N_per_m", [](double v) { return withHingeStiffness({hinge::kAxial}, v); }, linear, true, 6e-3},
      {"shear_stiffness_N_per_m", [](double v) { return withHingeStiffness({hinge::kShearX, hinge::kShearY}, v); },
       linear, true, 6e-3},
      {"bending_stiffness_Nm_per_rad", [](double v) { return withHingeStiffness({hinge::kBendX, hinge::kBendY}, v); },
       rotational, true, 6e-3},
      {"torsion_stiffness_Nm_per_rad", [](double v) { return withHingeStiffness({hinge::kTorsion}, v); }, rotational,
       true, 6e-3},
      // 30 mm sideways without load bends the hinges past their 2.5° stop, so the stop acts.
      {"stop_stiffness_Nm_per_rad", withStopStiffness, rotational, false, 30e-3},
      {"actuator axial_stiffness_N_per_m", withActuatorStiffness, linear, true, 6e-3},
  };
  int converged = 0, failed = 0;
  for (const Walk& walk : walks) {
    for (const double value : walk.values) {
      ModelOptions options;
      options.gravity = options.payload = walk.loaded;
      const CompliantModel model(walk.config(value), options);
      ModelWorkspace workspace(model);
      Pose moved = model.geometry().homePose();
      moved[0] += walk.move_x;
      for (const Pose& pose : {model.geometry().homePose(), moved}) {
        const StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
        if (s.converged()) {
          ++converged;
          EXPECT_TRUE(s.pose.allFinite()) << describe(walk, value);
          EXPECT_TRUE(s.message.empty()) << describe(walk, value);
        } else {
          ++failed;
          // A real reason: the first linear step from the rigid configuration already leaves the
          // hinge model's small deflections (the structure cannot carry its load).
          EXPECT_NE(s.message.find("too soft for the load"), std::string::npos)
              << describe(walk, value) << ": " << toString(s.status) << ": " << s.message;
        }
      }
    }
  }
  // Measured: 138 of 162 solves converge. The 24 failures are the softest values, which cannot
  // carry 1.2 t: hinge axial ≤ 1e4 N/m, shear ≤ 10 N/m, torsion ≤ 0.1 N·m/rad (the screw's
  // reaction torque spins the legs) and actuator ≤ 1e4 N/m.
  EXPECT_GT(converged, 4 * failed);
  std::printf("%d solves converged, %d failed for a named reason\n", converged, failed);
}

TEST(Convergence, StiffHingesSagAsTheAnalyticStiffnessSays) {
  // 12 kN down at the platform origin, no gravity: the sag follows K = Jᵀ·diag(k_leg)·J with
  // each leg two hinges in series with the screw back-drive k_t/(2·pitch²), from a hinge as
  // soft as 1e6 N/m to the stiffest allowed. The first two steps are the range where the old
  // fixed residual tolerance of 1e-6 N could not be met (1e11 N/m and up).
  for (const double axial : decades(1e6, kMaxStiffness_N_per_m)) {
    const HexapodConfig config = withHingeStiffness({hinge::kAxial}, axial);
    ModelOptions options;
    options.gravity = options.payload = false;
    const CompliantModel model(config, options);
    ModelWorkspace workspace(model);
    const Eigen::Vector3d force(0.0, 0.0, -1.2e4);
    workspace.setExternalLoad(force, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    const Pose home = model.geometry().homePose();
    const StaticSolution s = workspace.solve(model.motorAngles(home, true), home);
    ASSERT_TRUE(s.converged()) << axial << " N/m: " << s.message;
    const double pitch = model.geometry().actuator(0).screw_lead / (2.0 * M_PI);
    const double back_drive = config.hinge.parameters().stiffness(hinge::kTorsion, hinge::kTorsion) / (2.0 * pitch * pitch);
    const kinematics::Matrix6d K = kinematics::stiffnessMatrix(
        model.geometry(), home, Vector6d::Constant(kinematics::legAxialStiffness(axial, back_drive)));
    kinematics::Vector6d wrench = kinematics::Vector6d::Zero();
    wrench.head<3>() = force;
    const kinematics::Vector6d analytic = K.lu().solve(wrench);
    const double sag = s.pose[2] - home[2];
    // Measured |sag/analytic − 1|: 4.8e-5 at 1e6 N/m and 4.0e-6 at 1e7 (a sag of 5.7 and 0.57 mm:
    // geometric nonlinearity and the hinges' bending, which K leaves out), 3.7e-7 or less from
    // 1e8 to 1e13. Ten times those are asserted.
    const double tolerance = axial < 1e8 ? 5e-4 : 4e-6;
    EXPECT_NEAR(sag / analytic[2], 1.0, tolerance) << axial << " N/m";
  }
}

}  // namespace
}  // namespace hexbench::sim
