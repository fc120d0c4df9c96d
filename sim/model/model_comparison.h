// For comparison only: the compliant model's equilibrium and motion computed other ways than
// the production solver (ModelWorkspace::solve) does, to check it against them. Tests and
// benchmarks link the library hexbench::sim_model_comparison; the program does not.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/pose.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim::comparison {

/// The pose Simbody's LocalEnergyMinimizer reaches from the rigid configuration of `guess` at
/// `tolerance`. It does not honour the motor locks (the screws turn), and the external load,
/// which has no potential energy, is ignored by it.
kinematics::Pose minimizeEnergy(ModelWorkspace& workspace, const kinematics::Vector6d& motor_angles,
                                const kinematics::Pose& guess, double tolerance);

/// The pose after damped dynamic settling from the same start, screws locked, every other
/// mobility damped near critically, integrated (Runge–Kutta–Merson, accuracy 1e-6) until the
/// speeds fall below 1e-9 or `time_limit` seconds have passed.
kinematics::Pose settle(ModelWorkspace& workspace, const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                        double time_limit);

/// From the configuration of the workspace's last solve displaced by `dx` (in Linearization's
/// coordinates, q ← q + N·dx), released at rest with the screws locked and no damping: the
/// pivot's motion [x, y, z, rx, ry, rz] from that configuration, sampled every `interval` seconds
/// for `duration` (Runge–Kutta–Merson at accuracy 1e-9). The workspace is left at its equilibrium.
std::vector<kinematics::Vector6d> freeVibration(ModelWorkspace& workspace, const Eigen::VectorXd& dx, double duration,
                                                double interval);

/// The equilibrium Jacobian ∂r/∂x at the workspace's current configuration, as the solver
/// builds it (columns grouped, `grouped`) or column by column (2n residual evaluations).
Eigen::MatrixXd equilibriumJacobian(ModelWorkspace& workspace, bool grouped, double step = 1e-7);

}  // namespace hexbench::sim::comparison
