// The linearized dynamics about a static equilibrium and the pose's sensitivity to the screw
// angles (ModelWorkspace::linearize and poseSensitivity, compliant_model.h).
//
// Tests: tests/sim/model/modal_test.cc (against a time-domain run and the analytic rigid-leg
//  limit).
#include <Eigen/LU>
#include <cmath>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/model/compliant_model.h"
#include "sim/model/model_internals.h"
#include "sim/model/simbody_conversions.h"

namespace hexbench::sim {

// ∂q for a perturbation dx of the generalized speeds `coords` (indices into u; the others
// zero): N·dx, N at the current configuration.
SimTK::Vector ModelWorkspace::Data::qPerturbation(const std::vector<int>& coords, const Eigen::VectorXd& dx) const {
  SimTK::Vector u(state.getNU(), 0.0);
  for (std::size_t k = 0; k < coords.size(); ++k) u[coords[k]] = dx[Eigen::Index(k)];
  SimTK::Vector dq;
  m.matter.multiplyByN(state, false, u, dq);
  return dq;
}

Linearization ModelWorkspace::linearize(double step, bool per_hinge) {
  Data& w = *data_;
  const CompliantModel::Impl& m = w.m;
  m.system.realize(w.state, SimTK::Stage::Position);
  // The coordinates: every unknown of the statics, and the screw of each leg whose drive has a
  // servo stiffness (a held screw has none).
  std::vector<int> coords = m.u_index;
  std::vector<int> servo_legs;
  for (int leg = 0; leg < kinematics::kNumLegs; ++leg)
    if (std::isfinite(m.config.legDrive(leg).servo_stiffness)) {
      coords.push_back(int(m.screws[std::size_t(leg)].getFirstUIndex(w.state)));
      servo_legs.push_back(leg);
    }
  const Eigen::Index n = Eigen::Index(coords.size());
  const SimTK::Vector q0 = w.state.getQ();
  const auto forces = [&]() {
    const SimTK::Vector f = w.generalizedForces();
    Eigen::VectorXd r(n);
    for (Eigen::Index k = 0; k < n; ++k) r[k] = f[coords[std::size_t(k)]];
    return r;
  };
  // The generalized forces of one hinge alone, at the current configuration (realized to Position).
  const auto hingeForces = [&](const HingeForce& hinge) {
    w.scratch_body_forces = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
    SimTK::Vector mobility(w.state.getNU(), 0.0);
    hinge.calcForce(w.state, w.scratch_body_forces, w.scratch_particle_forces, mobility);
    SimTK::Vector f;
    m.matter.multiplyBySystemJacobianTranspose(w.state, w.scratch_body_forces, f);
    f += mobility;
    Eigen::VectorXd r(n);
    for (Eigen::Index k = 0; k < n; ++k) r[k] = f[coords[std::size_t(k)]];
    return r;
  };
  Linearization lin;
  Eigen::MatrixXd K(n, n);
  std::vector<const HingeForce*> hinges;
  if (per_hinge) {
    hinges.assign(m.base_hinges.begin(), m.base_hinges.end());
    hinges.insert(hinges.end(), m.platform_hinges.begin(), m.platform_hinges.end());
    lin.hinge_stiffness.assign(hinges.size(), Eigen::MatrixXd::Zero(n, n));
  }
  // q ← q + N·δx with N at the equilibrium: every column's δq before any perturbation.
  std::vector<SimTK::Vector> dqs;
  for (Eigen::Index k = 0; k < n; ++k) dqs.push_back(w.qPerturbation(coords, step * Eigen::VectorXd::Unit(n, k)));
  for (Eigen::Index k = 0; k < n; ++k) {
    const SimTK::Vector& dq = dqs[std::size_t(k)];
    w.state.updQ() = q0 + dq;
    const Eigen::VectorXd plus = forces();
    std::vector<Eigen::VectorXd> hinge_plus;
    for (const HingeForce* h : hinges) hinge_plus.push_back(hingeForces(*h));
    w.state.updQ() = q0 - dq;
    K.col(k) = -(plus - forces()) / (2.0 * step);
    for (std::size_t h = 0; h < hinges.size(); ++h)
      lin.hinge_stiffness[h].col(k) = -(hinge_plus[h] - hingeForces(*hinges[h])) / (2.0 * step);
  }
  w.state.updQ() = q0;
  m.system.realize(w.state, SimTK::Stage::Position);
  // The position loop holds each servo screw about its commanded angle: k at the motor is
  // ratio²·k at the screw, and the rotor's inertia likewise.
  const Eigen::Index first_servo = Eigen::Index(m.u_index.size());
  for (std::size_t j = 0; j < servo_legs.size(); ++j) {
    const DriveTrainParameters& d = m.config.legDrive(servo_legs[j]);
    K(first_servo + Eigen::Index(j), first_servo + Eigen::Index(j)) += d.harmonic_ratio * d.harmonic_ratio * d.servo_stiffness;
  }
  const double largest = K.cwiseAbs().maxCoeff();
  lin.asymmetry = largest > 0.0 ? (K - K.transpose()).cwiseAbs().maxCoeff() / largest : 0.0;
  lin.stiffness = 0.5 * (K + K.transpose());
  SimTK::Matrix M;
  m.matter.calcM(w.state, M);
  lin.mass.resize(n, n);
  for (Eigen::Index r = 0; r < n; ++r)
    for (Eigen::Index c = 0; c < n; ++c) lin.mass(r, c) = M(coords[std::size_t(r)], coords[std::size_t(c)]);
  for (std::size_t j = 0; j < servo_legs.size(); ++j) {
    const DriveTrainParameters& d = m.config.legDrive(servo_legs[j]);
    lin.mass(first_servo + Eigen::Index(j), first_servo + Eigen::Index(j)) += d.harmonic_ratio * d.harmonic_ratio * d.rotor_inertia;
  }
  // Rigid motion with the base: each free body (platform, housings) turns with w and its origin
  // moves with v + w × p; its speeds are those in its inboard frame F, fixed in Ground. The
  // nuts, rods and screws move with their housings (relative speeds zero).
  lin.base_motion = Eigen::Matrix<double, Eigen::Dynamic, 6>::Zero(n, 6);
  lin.leg_of.assign(std::size_t(n), -1);
  std::size_t k = 0;
  const auto freeBody = [&](const SimTK::MobilizedBody& body, int leg) {
    const SimTK::Transform X_GF = body.getInboardFrame(w.state);  // F on Ground
    const Eigen::Matrix3d R_FG = toEigen(X_GF.R()).transpose();
    const Eigen::Vector3d p_GoMo_G = toEigen(body.getBodyOriginLocation(w.state));
    for (int axis = 0; axis < 6; ++axis) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
      (axis < 3 ? v : omega)[axis % 3] = 1.0;
      const Eigen::Vector3d velocity = v + omega.cross(p_GoMo_G);
      lin.base_motion.block<3, 1>(Eigen::Index(k), axis) = R_FG * omega;
      lin.base_motion.block<3, 1>(Eigen::Index(k) + 3, axis) = R_FG * velocity;
    }
    for (int j = 0; j < 6; ++j) lin.leg_of[k + std::size_t(j)] = leg;
    k += 6;
  };
  freeBody(m.platform, -1);
  for (std::size_t leg = 0; leg < 6; ++leg) {
    freeBody(m.housings[leg], int(leg));
    lin.leg_of[k++] = int(leg);  // the nut
    if (m.rods[leg].isInSubsystem()) lin.leg_of[k++] = int(leg);
  }
  for (const int leg : servo_legs) lin.leg_of[k++] = leg;  // the servo screws
  // The platform's F is the home pose, its axes B's: [w; v] of the pivot, reordered.
  lin.pivot_motion = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n);
  const Eigen::Matrix3d R_GF = toEigen(m.platform.getInboardFrame(w.state).R());
  lin.pivot_motion.block<3, 3>(0, 3) = R_GF;
  lin.pivot_motion.block<3, 3>(3, 0) = R_GF;
  lin.pivot = toEigen(m.platform.getInboardFrame(w.state).p());
  // Every body's spatial velocity per unit generalized speed (the system Jacobian, column by
  // column), with its mass properties in B: the mode shapes body by body.
  std::vector<SimTK::MobilizedBodyIndex> index;
  const auto body = [&](const SimTK::MobilizedBody& b, const char* name, int leg) {
    index.push_back(b.getMobilizedBodyIndex());
    Linearization::Body out;
    out.name = name;
    out.leg = leg;
    out.origin = toEigen(b.getBodyOriginLocation(w.state));
    out.R_BF = toEigen(b.getBodyRotation(w.state));
    const SimTK::MassProperties& mp = b.getBodyMassProperties(w.state);
    out.mass = mp.getMass();
    out.p_origin_com = out.R_BF * toEigen(mp.getMassCenter());
    const SimTK::Mat33 central = mp.calcCentralInertia().toMat33();
    Eigen::Matrix3d I;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) I(r, c) = central(r, c);
    out.central_inertia = out.R_BF * I * out.R_BF.transpose();
    out.motion.resize(6, n);
    lin.bodies.push_back(std::move(out));
  };
  body(m.platform, "platform", -1);
  for (std::size_t leg = 0; leg < 6; ++leg) {
    body(m.housings[leg], "housing", int(leg));
    body(m.screws[leg], "screw", int(leg));
    body(m.nuts[leg], "nut", int(leg));
    if (m.rods[leg].isInSubsystem()) body(m.rods[leg], "rod", int(leg));
  }
  for (Eigen::Index c = 0; c < n; ++c) {
    SimTK::Vector u(w.state.getNU(), 0.0);
    u[coords[std::size_t(c)]] = 1.0;
    SimTK::Vector_<SimTK::SpatialVec> V;
    m.matter.multiplyBySystemJacobian(w.state, u, V);
    for (std::size_t b = 0; b < index.size(); ++b) {
      const SimTK::SpatialVec& v = V[index[b]];
      lin.bodies[b].motion.col(c) << v[1][0], v[1][1], v[1][2], v[0][0], v[0][1], v[0][2];
    }
  }
  return lin;
}

kinematics::Matrix6d ModelWorkspace::poseSensitivity(bool rebuild, double step) {
  Data& w = *data_;
  const CompliantModel::Impl& m = w.m;
  if (rebuild || !w.have_jacobian) {  // the last solve failed, or the Jacobian was forgotten: build it here
    if (const std::optional<std::string> problem = w.buildJacobian(w.unknowns(), w.options))
      throw std::runtime_error("no pose sensitivity: " + *problem);
  }
  m.system.realize(w.state, SimTK::Stage::Position);
  const SimTK::Vector q0 = w.state.getQ();
  const kinematics::Pose pose0 = poseOf(m.platform, w.state);
  kinematics::Matrix6d S;
  for (int j = 0; j < kinematics::kNumLegs; ++j) {
    const int screw_q = int(m.screws[std::size_t(j)].getFirstQIndex(w.state));
    w.state.updQ()[screw_q] = q0[screw_q] + step;
    const Eigen::VectorXd plus = w.residual();
    w.state.updQ()[screw_q] = q0[screw_q] - step;
    const Eigen::VectorXd minus = w.residual();
    w.state.updQ() = q0;
    const Eigen::VectorXd dr = (plus - minus) / (2.0 * step);
    const Eigen::VectorXd dq = -w.lu.solve(dr);  // the unknowns' change per rad of screw j
    // The pivot's pose along that direction, by central differences of the kinematics with a
    // step of 1e-6 m (rad) along it: the poses are rounded at 1e-16 m, so a step of the size of
    // the residual's (dq is about 1e-4 m per rad) would leave only a few digits.
    const double along = 1e-6 / std::max(dq.cwiseAbs().maxCoeff(), 1e-300);
    const auto poseAt = [&](double sign) {
      SimTK::Vector q = q0;
      for (std::size_t k = 0; k < m.q_index.size(); ++k) q[m.q_index[k]] += sign * along * dq[Eigen::Index(k)];
      w.state.updQ() = q;
      m.system.realize(w.state, SimTK::Stage::Position);
      return kinematics::poseError(poseOf(m.platform, w.state), pose0);
    };
    S.col(j) = (poseAt(1.0) - poseAt(-1.0)) / (2.0 * along);
  }
  w.state.updQ() = q0;
  m.system.realize(w.state, SimTK::Stage::Position);
  return S;
}

Eigen::VectorXd ModelWorkspace::configuration() const {
  const SimTK::Vector& q = data_->state.getQ();
  return Eigen::Map<const Eigen::VectorXd>(&q[0], q.size());
}

void ModelWorkspace::setConfiguration(const Eigen::VectorXd& q) {
  Data& w = *data_;
  if (q.size() != w.state.getNQ())
    throw std::logic_error("a configuration of " + std::to_string(q.size()) + " coordinates for a model of " +
                           std::to_string(w.state.getNQ()));
  for (Eigen::Index k = 0; k < q.size(); ++k) w.state.updQ()[int(k)] = q[k];
  w.m.system.realize(w.state, SimTK::Stage::Position);
}

ModelWorkspace::ParameterSensitivity ModelWorkspace::parameterSensitivity(const std::vector<VariedModel>& varied) {
  Data& w = *data_;
  const CompliantModel::Impl& m = w.m;
  if (const std::optional<std::string> problem = w.buildJacobian(w.unknowns(), w.options))
    throw std::runtime_error("no parameter sensitivity: " + *problem);
  const Eigen::VectorXd q0 = configuration();
  m.system.realize(w.state, SimTK::Stage::Position);
  const kinematics::Pose pose0 = poseOf(m.platform, w.state);
  ParameterSensitivity out;
  out.pose.resize(6, Eigen::Index(varied.size()));
  out.configuration = Eigen::MatrixXd::Zero(q0.size(), Eigen::Index(varied.size()));
  // The residual and the pose of a varied model at this configuration.
  const auto at = [&](ModelWorkspace& other) {
    other.setConfiguration(q0);
    Data& o = *other.data_;
    std::pair<Eigen::VectorXd, kinematics::Pose> r{o.residual(), poseOf(o.m.platform, o.state)};
    if (r.first.size() != Eigen::Index(m.u_index.size()))
      throw std::logic_error("a varied model with other unknowns than the workspace's");
    return r;
  };
  for (std::size_t k = 0; k < varied.size(); ++k) {
    const VariedModel& v = varied[k];
    const auto [r_plus, pose_plus] = at(*v.plus);
    const auto [r_minus, pose_minus] = at(*v.minus);
    const Eigen::VectorXd dr = (r_plus - r_minus) / (2.0 * v.step);
    const Eigen::VectorXd dx = -w.lu.solve(dr);  // the unknowns' change per unit of the parameter
    // The pose along dx by central differences of the kinematics with a step of 1e-6 m (rad),
    // as in poseSensitivity; plus the pose's own change at this configuration.
    const double along = 1e-6 / std::max(dx.cwiseAbs().maxCoeff(), 1e-300);
    Eigen::VectorXd dq = Eigen::VectorXd::Zero(q0.size());
    for (std::size_t j = 0; j < m.q_index.size(); ++j) dq[m.q_index[j]] = dx[Eigen::Index(j)];
    const auto poseAt = [&](double sign) {
      setConfiguration(q0 + sign * along * dq);
      return kinematics::poseError(poseOf(m.platform, w.state), pose0);
    };
    out.pose.col(Eigen::Index(k)) = (poseAt(1.0) - poseAt(-1.0)) / (2.0 * along) +
                                    kinematics::poseError(pose_plus, pose_minus) / (2.0 * v.step);
    out.configuration.col(Eigen::Index(k)) = dq;
  }
  setConfiguration(q0);
  return out;
}

}  // namespace hexbench::sim
