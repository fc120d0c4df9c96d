// For comparison only (tests and benchmarks): the compliant model's equilibrium and motion
// reached other ways than the production solver's (model_comparison.h).
//
// Tests: it is itself a test aid: tests/sim/model/compliant_model_test.cc and modal_test.cc use it.
#include "sim/model/model_comparison.h"

#include <Eigen/Geometry>
#include <stdexcept>
#include <string>

#include "sim/model/model_internals.h"
#include "sim/model/simbody_conversions.h"

namespace hexbench::sim {

// ∂r/∂x by central differences, one column at a time (2n residual evaluations): for
// comparison with jacobian() only.
Eigen::MatrixXd ModelWorkspace::Data::denseJacobian(double h) {
  const Eigen::VectorXd x0 = unknowns();
  const Eigen::Index n = x0.size();
  Eigen::MatrixXd J(n, n);
  for (Eigen::Index k = 0; k < n; ++k) J.col(k) = column(x0, k, h);
  setUnknowns(x0);
  return J;
}

namespace comparison {

Eigen::MatrixXd equilibriumJacobian(ModelWorkspace& workspace, bool grouped, double step) {
  auto& d = WorkspaceAccess::data(workspace);
  return grouped ? d.jacobian(step) : d.denseJacobian(step);
}

kinematics::Pose minimizeEnergy(ModelWorkspace& workspace, const kinematics::Vector6d& motor_angles,
                                const kinematics::Pose& guess, double tolerance) {
  auto& d = WorkspaceAccess::data(workspace);
  d.setRigidConfiguration(guess, motor_angles);
  try {
    SimTK::LocalEnergyMinimizer::minimizeEnergy(d.m.system, d.state, tolerance);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("LocalEnergyMinimizer failed: ") + e.what());
  }
  d.m.system.realize(d.state, SimTK::Stage::Position);
  return poseOf(d.m.platform, d.state);
}

kinematics::Pose settle(ModelWorkspace& workspace, const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                        double time_limit) {
  auto& d = WorkspaceAccess::data(workspace);
  const auto& m = d.m;
  d.setRigidConfiguration(guess, motor_angles);
  // Near-critical damping per mobility from the stiffness and mass diagonals: c = 2·√(k·m).
  const Eigen::MatrixXd K = d.jacobian(1e-7);
  SimTK::Matrix M;
  m.system.realize(d.state, SimTK::Stage::Position);
  m.matter.calcM(d.state, M);
  for (std::size_t k = 0; k < m.u_index.size(); ++k) {
    const int u = m.u_index[k];
    m.dampers[k].enable(d.state);
    m.dampers[k].setDamping(d.state, 2.0 * std::sqrt(std::abs(K(Eigen::Index(k), Eigen::Index(k))) * M(u, u)));
  }
  for (std::size_t leg = 0; leg < 6; ++leg) m.screws[leg].lock(d.state);
  d.state.updU() = 0.0;
  d.state.setTime(0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(m.system);
  integrator.setAccuracy(1e-6);
  SimTK::TimeStepper stepper(m.system, integrator);
  stepper.initialize(d.state);
  for (double t = 0.01; t <= time_limit + 1e-12; t += 0.01) {
    stepper.stepTo(t);
    if (integrator.getState().getU().normInf() < 1e-9) break;
  }
  d.state = integrator.getState();
  d.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);  // docs/simbody-traps.md trap 3
  for (std::size_t leg = 0; leg < 6; ++leg) m.screws[leg].unlock(d.state);
  for (const auto& damper : m.dampers) {
    damper.setDamping(d.state, 0.0);
    damper.disable(d.state);
  }
  d.state.updU() = 0.0;
  m.system.realize(d.state, SimTK::Stage::Position);
  return poseOf(m.platform, d.state);
}

std::vector<kinematics::Vector6d> freeVibration(ModelWorkspace& workspace, const Eigen::VectorXd& dx, double duration,
                                                double interval) {
  auto& d = WorkspaceAccess::data(workspace);
  const auto& m = d.m;
  m.system.realize(d.state, SimTK::Stage::Position);
  const SimTK::State equilibrium = d.state;
  const kinematics::Pose start = poseOf(m.platform, d.state);
  SimTK::State state = d.state;
  state.updQ() += d.qPerturbation(m.u_index, dx);
  for (std::size_t leg = 0; leg < 6; ++leg) m.screws[leg].lock(state);
  state.updU() = 0.0;
  state.setTime(0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(m.system);
  integrator.setAccuracy(1e-9);
  SimTK::TimeStepper stepper(m.system, integrator);
  stepper.initialize(state);
  std::vector<kinematics::Vector6d> samples;
  const auto sample = [&](const SimTK::State& s) {
    const kinematics::Pose p = poseOf(m.platform, s);
    kinematics::Vector6d motion;
    motion.head<3>() = p.head<3>() - start.head<3>();
    const Eigen::Matrix3d R = kinematics::transformFromPose(p).R_BP * kinematics::transformFromPose(start).R_BP.transpose();
    const Eigen::AngleAxisd turn(R);
    motion.tail<3>() = turn.angle() * turn.axis();
    samples.push_back(motion);
  };
  sample(integrator.getState());
  for (int i = 1; i * interval <= duration + 1e-12; ++i) {
    stepper.stepTo(i * interval);
    sample(integrator.getState());
  }
  d.state = equilibrium;
  d.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);  // docs/simbody-traps.md trap 3
  m.system.realize(d.state, SimTK::Stage::Position);
  return samples;
}

}  // namespace comparison
}  // namespace hexbench::sim
