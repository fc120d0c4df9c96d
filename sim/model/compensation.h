// Compensated commands: the six screw angles whose static equilibrium in the compliant model is
// the desired pose of the pivot (issue 13).
//
// Newton on the screw angles θ: the pose error e(θ) = poseError(reached, desired) (m, and the
// rotation vector in B, rad) is driven to zero with the sensitivity S = ∂e/∂θ from the implicit
// function theorem (ModelWorkspace::poseSensitivity), kept across iterations while it converges
// (chord Newton). It starts from the rigid inverse kinematics with the passive-spiral correction.
// A command is handed out only when it converged.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinematics/pose.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim {

struct CompensationOptions {
  double position_tolerance = 1e-9;        // m: the reached pivot within this of the desired
  double rotation_tolerance = 4.84813681109536e-9;  // rad (0.001 arcsec)
  int max_iterations = 20;
  /// K of leg temperature above its reference: each leg's drive.thermal_expansion lengthens it,
  /// which the command must take back.
  double temperature_offset = 0.0;
};

struct CompensatedCommand {
  bool converged = false;
  std::string message;  // why not, when it did not converge
  int iterations = 0;   // Newton steps on the screw angles
  kinematics::Vector6d motor_angles = kinematics::Vector6d::Zero();  // screw angles to command (rad)
  kinematics::Vector6d rigid_motor_angles = kinematics::Vector6d::Zero();  // the rigid IK's, for comparison
  kinematics::Vector6d residual = kinematics::Vector6d::Zero();  // poseError(reached, desired): m, rad
  StaticSolution solution;  // the equilibrium of the compensated command
  /// Strokes and hinge stops the compensated command (read through the rigid kinematics) goes
  /// beyond: a converged command with any is not one to send.
  std::vector<std::string> limit_violations;
  bool usable() const { return converged && limit_violations.empty(); }
};

/// The compensated command for `desired` (absolute pose of the pivot) under the workspace's
/// model options (elevation, payload) and external load.
CompensatedCommand compensate(ModelWorkspace& workspace, const kinematics::Pose& desired,
                              const CompensationOptions& options = {});

/// The pose whose rigid inverse kinematics with the passive-spiral correction gives
/// `motor_angles` (Newton from `guess` on the rigid kinematics alone): how a compensated command
/// reads as an offset to the commanded pose.
kinematics::Pose rigidPoseOf(const CompliantModel& model, const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess);

/// Least-squares polynomial y ≈ Σ c_i·x^i, i = 0..order (Eigen's QR, on x scaled to [−1, 1] and
/// the coefficients scaled back). Needs more points than the order.
Eigen::VectorXd fitPolynomial(const std::vector<double>& x, const std::vector<double>& y, int order);
double evaluatePolynomial(const Eigen::VectorXd& c, double x);

/// Least-squares harmonic series of `order` in the elevation e (rad): y = c0 + Σ_k a_k cos(k e) +
/// b_k sin(k e), returned as [c0, a1, b1, a2, b2, ...]. Gravity in B is g (cos e h + sin e ẑ)
/// with h horizontal, so a response linear in gravity is c0 + a1 cos e + b1 sin e exactly: one
/// harmonic is the physics' own form.
Eigen::VectorXd fitHarmonic(const std::vector<double>& e, const std::vector<double>& y, int order);
double evaluateHarmonic(const Eigen::VectorXd& c, double e);

/// The screw-angle equivalent of each leg's thermal lengthening at `temperature_offset` K (what
/// the drive train adds to the model's screw angle, sim/rig/drive_train.cc).
kinematics::Vector6d thermalScrewAngles(const CompliantModel& model, double temperature_offset);

}  // namespace hexbench::sim
