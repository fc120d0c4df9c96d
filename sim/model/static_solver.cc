// The static solver: the equilibrium of the compliant model for six screw angles, by damped
// Newton iteration on the generalized residual force with a grouped central-difference Jacobian
// (ModelWorkspace::solve, compliant_model.h).
//
// Tests: tests/sim/model/compliant_model_test.cc and convergence_test.cc.
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "common/text.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/limits.h"
#include "sim/model/compliant_model.h"
#include "sim/model/model_internals.h"
#include "sim/model/simbody_conversions.h"

namespace hexbench::sim {

const char* toString(StaticStatus status) {
  switch (status) {
    case StaticStatus::kConverged: return "converged";
    case StaticStatus::kMaxIterations: return "not converged (iteration limit)";
    case StaticStatus::kSingular: return "not converged (singular Jacobian)";
    case StaticStatus::kNonFinite: return "not converged (non-finite residual)";
  }
  return "unknown";
}

ModelWorkspace::Data::Data(const CompliantModel& owner, const StaticOptions& solver_options)
    : model(owner), m(*owner.impl_), options(solver_options), state(m.default_state) {
  state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);  // docs/simbody-traps.md trap 3
  m.system.realize(state, SimTK::Stage::Position);
}

// Every body where the rigid kinematics put it for `pose`, screws at `motor_angles`.
void ModelWorkspace::Data::setRigidConfiguration(const kinematics::Pose& pose, const kinematics::Vector6d& motor_angles) {
  using namespace SimTK;
  const kinematics::Transform X = kinematics::transformFromPose(pose);
  const Transform X_GF = toTransform(kinematics::transformFromPose(m.geometry.homePose()));
  m.platform.setQToFitTransform(state, ~X_GF * toTransform(X));
  const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(m.geometry, pose);
  const auto angles = kinematics::hingeAngles(m.geometry, pose);
  for (std::size_t leg = 0; leg < 6; ++leg) {
    const Rotation R_FH = Rotation(angles[leg].base.about_first_axis, XAxis) *
                                 Rotation(angles[leg].base.about_second_axis, YAxis);
    m.housings[leg].setQToFitTransform(state, Transform(R_FH, Vec3(0)));
    m.screws[leg].setOneQ(state, 0, motor_angles[int(leg)]);
    m.nuts[leg].setOneQ(state, 0, (ik.legs[leg].delta_length - m.config.legLengthOffset(int(leg))) / m.signed_pitch[leg]);
    if (m.rods[leg].isInSubsystem()) m.rods[leg].setOneQ(state, 0, 0.0);
  }
}

// Jᵀ·F + mobility forces for every mobility (docs/simbody-traps.md: the negative of Simbody's
// residual force ignoring constraints).
SimTK::Vector ModelWorkspace::Data::generalizedForces() {
  ++counters.residual_evaluations;
  m.system.realize(state, SimTK::Stage::Dynamics);
  SimTK::Vector f;
  m.matter.multiplyBySystemJacobianTranspose(state, m.system.getRigidBodyForces(state, SimTK::Stage::Dynamics), f);
  f += m.system.getMobilityForces(state, SimTK::Stage::Dynamics);
  return f;
}

// The generalized forces on the unknown mobilities (everything but the screws).
Eigen::VectorXd ModelWorkspace::Data::residual() {
  const SimTK::Vector f = generalizedForces();
  Eigen::VectorXd r(m.u_index.size());
  for (std::size_t k = 0; k < m.u_index.size(); ++k) r[Eigen::Index(k)] = f[m.u_index[k]];
  return r;
}

Eigen::VectorXd ModelWorkspace::Data::unknowns() const {
  Eigen::VectorXd x(m.q_index.size());
  for (std::size_t k = 0; k < m.q_index.size(); ++k) x[Eigen::Index(k)] = state.getQ()[m.q_index[k]];
  return x;
}

void ModelWorkspace::Data::setUnknowns(const Eigen::VectorXd& x) {
  SimTK::Vector& q = state.updQ();
  for (std::size_t k = 0; k < m.q_index.size(); ++k) q[m.q_index[k]] = x[Eigen::Index(k)];
}

// ∂r/∂x_k by a central difference of step h about x0 (the unknowns are left perturbed).
Eigen::VectorXd ModelWorkspace::Data::column(const Eigen::VectorXd& x0, Eigen::Index k, double h) {
  Eigen::VectorXd x = x0;
  x[k] = x0[k] + h;
  setUnknowns(x);
  const Eigen::VectorXd plus = residual();
  x[k] = x0[k] - h;
  setUnknowns(x);
  return (plus - residual()) / (2.0 * h);
}

// The spatial force (moment about the platform body's origin, the pivot C; force; in Ground) each leg's platform
// hinge applies to the platform, at the current configuration (realized to Position).
std::array<SimTK::SpatialVec, 6> ModelWorkspace::Data::platformHingeForces() {
  std::array<SimTK::SpatialVec, 6> on_platform;
  for (std::size_t leg = 0; leg < 6; ++leg) {
    scratch_body_forces = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
    m.platform_hinges[leg]->calcForce(state, scratch_body_forces, scratch_particle_forces, scratch_mobility_forces);
    on_platform[leg] = scratch_body_forces[m.platform.getMobilizedBodyIndex()];
  }
  return on_platform;
}

// ∂r/∂x by central differences in 12 + 2·max(n_leg) residual evaluations instead of 2n (26
// instead of 96 for rigid actuators), grouping columns Curtis–Powell–Reid style. The structure:
// leg i's residual depends on the platform's unknowns and its own only, the platform's on
// everything. So the platform's six columns are differenced one by one, and the j-th unknown of
// every leg together: each leg's rows see only its own perturbation. The platform's rows of a
// grouped column would mix the legs, but they are a sum over the legs' platform hinges, each
// depending on the platform (not perturbed then) and its own leg only: each hinge's force on the
// platform is differenced on its own and mapped to the platform's rows by the platform
// mobilizer's Jacobian transpose (constant while the platform is not perturbed).
Eigen::MatrixXd ModelWorkspace::Data::jacobian(double h) {
  const Eigen::VectorXd x0 = unknowns();
  const Eigen::Index n = x0.size();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(n, n);
  Eigen::VectorXd x = x0;
  for (Eigen::Index k = 0; k < 6; ++k) J.col(k) = column(x0, k, h);
  setUnknowns(x0);
  m.system.realize(state, SimTK::Stage::Position);
  // Column c of `to_rows`: the platform's generalized forces for a unit spatial force c.
  Eigen::Matrix<double, 6, 6> to_rows;
  SimTK::Vector_<SimTK::SpatialVec> unit(m.matter.getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  for (int c = 0; c < 6; ++c) {
    unit[m.platform.getMobilizedBodyIndex()][c / 3][c % 3] = 1.0;
    SimTK::Vector f;
    m.matter.multiplyBySystemJacobianTranspose(state, unit, f);
    for (int r = 0; r < 6; ++r) to_rows(r, c) = f[m.u_index[std::size_t(r)]];
    unit[m.platform.getMobilizedBodyIndex()][c / 3][c % 3] = 0.0;
  }
  const std::size_t groups = *std::max_element(m.leg_count.begin(), m.leg_count.end());
  for (std::size_t j = 0; j < groups; ++j) {
    const auto perturbed = [&](double sign) {
      for (std::size_t leg = 0; leg < 6; ++leg)
        if (j < m.leg_count[leg]) x[Eigen::Index(m.leg_first[leg] + j)] = x0[Eigen::Index(m.leg_first[leg] + j)] + sign * h;
      setUnknowns(x);
      std::pair<Eigen::VectorXd, std::array<SimTK::SpatialVec, 6>> out;
      out.first = residual();
      out.second = platformHingeForces();
      return out;
    };
    const auto plus = perturbed(1.0), minus = perturbed(-1.0);
    x = x0;
    for (std::size_t leg = 0; leg < 6; ++leg) {
      if (j >= m.leg_count[leg]) continue;
      const Eigen::Index column = Eigen::Index(m.leg_first[leg] + j), first = Eigen::Index(m.leg_first[leg]),
                         count = Eigen::Index(m.leg_count[leg]);
      J.block(first, column, count, 1) = (plus.first.segment(first, count) - minus.first.segment(first, count)) / (2.0 * h);
      Eigen::Matrix<double, 6, 1> dF;
      for (int c = 0; c < 6; ++c) dF[c] = (plus.second[leg][c / 3][c % 3] - minus.second[leg][c / 3][c % 3]) / (2.0 * h);
      J.block<6, 1>(0, column) = to_rows * dF;
    }
  }
  setUnknowns(x0);
  return J;
}

// Factors the Jacobian at x (the current configuration) and sets the tolerances from it;
// says why not when it is not finite or singular.
//
// Tolerances on the problem's own scale: every coordinate is known only to its rounding,
// about ε·max(|x_j|, L) with L the size of the hexapod, so each residual component carries a
// rounding noise of about ε·Σ_j |J_kj|·max(|x_j|, L) (1e-5 N for a 1e11 N/m hinge, 1e-7 N for
// the paper's), and that noise moves the solution by up to |J⁻¹|·noise. A component's tolerance
// is the user's absolute tolerance or kNoiseFactor times its noise, whichever is larger, so a
// stiff hexapod converges to its rounding floor instead of failing above it, and a soft one is
// still held to the absolute tolerances.
std::optional<std::string> ModelWorkspace::Data::buildJacobian(const Eigen::VectorXd& x, const StaticOptions& solver) {
  ++counters.jacobian_builds;
  have_jacobian = false;
  const Eigen::MatrixXd J = jacobian(solver.jacobian_step);
  if (!J.allFinite()) return std::string("the equilibrium Jacobian is not finite (a hinge force became non-finite)");
  lu.compute(J);
  // The reciprocal condition estimate, not the determinant, which over- or underflows for a
  // 48×48 matrix with entries from 1e-6 to 1e9.
  if (!(lu.rcond() > 1e-18))
    return "singular equilibrium Jacobian (reciprocal condition " + formatNumber(lu.rcond()) + ")";
  constexpr double kNoiseFactor = 4.0;
  const Eigen::VectorXd scale = x.cwiseAbs().cwiseMax(m.length_scale);
  const Eigen::VectorXd noise = std::numeric_limits<double>::epsilon() * (J.cwiseAbs() * scale);
  residual_tolerance = (kNoiseFactor * noise).cwiseMax(solver.residual_tolerance);
  step_tolerance = (kNoiseFactor * (lu.inverse().cwiseAbs() * noise)).cwiseMax(solver.step_tolerance);
  have_jacobian = true;
  return std::nullopt;
}

double ModelWorkspace::Data::scaledResidual(const Eigen::VectorXd& r) const {
  return r.cwiseAbs().cwiseQuotient(residual_tolerance).maxCoeff();
}

bool ModelWorkspace::Data::stepWithinTolerance(const Eigen::VectorXd& step) const {
  return (step.cwiseAbs().array() <= step_tolerance.array()).all();
}

ModelWorkspace::ModelWorkspace(const CompliantModel& model, const StaticOptions& options)
    : data_(std::make_unique<Data>(model, options)) {}

StaticSolution ModelWorkspace::solve(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess) {
  return solve(motor_angles, guess, data_->options);
}

ModelWorkspace::~ModelWorkspace() = default;

const ModelWorkspace::Counters& ModelWorkspace::counters() const { return data_->counters; }
const CompliantModel& ModelWorkspace::model() const { return data_->model; }

void ModelWorkspace::forgetJacobian() { data_->have_jacobian = false; }

void ModelWorkspace::setExternalLoad(const Eigen::Vector3d& force_B, const Eigen::Vector3d& moment_B,
                                     const Eigen::Vector3d& p_CoQ_C) {
  data_->m.load->set(data_->state, toVec3(force_B), toVec3(moment_B), toVec3(p_CoQ_C));
}

StaticSolution ModelWorkspace::solve(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                                     const StaticOptions& options) {
  Data& w = *data_;
  const CompliantModel::Impl& m = w.m;
  ++w.counters.solves;
  w.setRigidConfiguration(guess, motor_angles);
  StaticSolution s;
  const auto fail = [&](StaticStatus status, std::string message) {
    w.have_jacobian = false;  // whatever led here, the next solve starts with a fresh Jacobian
    s.status = status;
    s.message = std::move(message);
    ++w.counters.failed_solves;
    return s;
  };
  // Damped Newton on the generalized residual. The factored Jacobian is kept between solves
  // (chord Newton across nearby commands). A step is taken only if it lowers the scaled residual
  // ρ = max_k |r_k| / tol_k (or leaves it within tolerance); a kept Jacobian that fails this is
  // rebuilt at the current point, a fresh one has its step halved (up to kMaxHalvings times).
  constexpr int kMaxHalvings = 12;
  // The first full Newton step is the linearized deflection from the rigid configuration; when
  // a solve fails, a large one says why: the structure is too soft for its load.
  double first_step = 0.0;
  const auto farFromLinear = [&]() -> std::string {
    if (!(first_step > 1e-2)) return "";
    return "; the linearized deflection from the rigid configuration is " + formatNumber(first_step) +
           " m or rad, far beyond the small deflections of the hinge model (too soft for the load?)";
  };
  Eigen::VectorXd x = w.unknowns();
  Eigen::VectorXd r;
  bool fresh = false;  // the Jacobian was built at x
  double lambda = 1.0;
  Eigen::VectorXd step;
  // An iterate far outside the small deflections (a structure too soft for its load) can make
  // Simbody refuse the state itself (a NaN in a body's inertia in ground): the solve did not
  // converge, which is said as such, from the last good point.
  try {
  r = w.residual();
  for (s.iterations = 0;; ++s.iterations) {
    ++w.counters.iterations;
    s.residual = r.cwiseAbs().maxCoeff();
    if (!std::isfinite(s.residual)) return fail(StaticStatus::kNonFinite, "the residual force became non-finite");
    if (!w.have_jacobian) {
      if (const std::optional<std::string> problem = w.buildJacobian(x, options)) return fail(StaticStatus::kSingular, *problem);
      ++s.jacobian_builds;
      fresh = true;
    }
    const double rho = w.scaledResidual(r);
    if (s.iterations > 0 && rho <= 1.0 && w.stepWithinTolerance(step * lambda)) {
      s.status = StaticStatus::kConverged;
      break;
    }
    if (s.iterations == options.max_iterations)
      return fail(StaticStatus::kMaxIterations,
                  "no convergence in " + std::to_string(options.max_iterations) + " iterations: residual " +
                      formatNumber(s.residual) + " (tolerance " + formatNumber(w.residual_tolerance.minCoeff()) +
                      " to " + formatNumber(w.residual_tolerance.maxCoeff()) + "), last step " +
                      formatNumber(s.last_step) + farFromLinear());
    step = w.lu.solve(-r);
    if (!step.allFinite()) return fail(StaticStatus::kNonFinite, "the Newton step became non-finite" + farFromLinear());
    if (s.iterations == 0) first_step = step.cwiseAbs().maxCoeff();
    lambda = 1.0;
    for (int halving = 0;; ++halving) {
      w.setUnknowns(x + lambda * step);
      const Eigen::VectorXd trial = w.residual();
      const double trial_rho = w.scaledResidual(trial);
      if (trial_rho < rho || trial_rho <= 1.0) {
        x += lambda * step;
        r = trial;
        // A kept Jacobian that only creeps toward the solution is rebuilt at the new point.
        if (!fresh && trial_rho > 1.0 && trial_rho > 0.5 * rho) w.have_jacobian = false;
        break;
      }
      if (!fresh) {  // a kept Jacobian that no longer fits: rebuild it here and step again
        w.setUnknowns(x);
        if (const std::optional<std::string> problem = w.buildJacobian(x, options)) return fail(StaticStatus::kSingular, *problem);
        ++s.jacobian_builds;
        fresh = true;
        step = w.lu.solve(-r);
        halving = -1;
        continue;
      }
      if (halving == kMaxHalvings || !std::isfinite(trial_rho)) {
        w.setUnknowns(x);
        return fail(StaticStatus::kMaxIterations,
                    "no step along the Newton direction lowers the residual " + formatNumber(s.residual) +
                        " after " + std::to_string(s.iterations) + " iterations" + farFromLinear());
      }
      lambda *= 0.5;
    }
    s.last_step = (lambda * step).cwiseAbs().maxCoeff();
    fresh = false;
  }
  } catch (const SimTK::Exception::Base& e) {
    // Simbody's text is "SimTK Exception thrown at FILE:LINE:" and then the message.
    std::string why = e.what();
    why = why.substr(why.find('\n') == std::string::npos ? 0 : why.find('\n') + 1);
    why = why.substr(why.find_first_not_of(" \t") == std::string::npos ? 0 : why.find_first_not_of(" \t"));
    why = why.substr(0, why.find('\n'));
    // (A NaN in a state is what has been seen; said in words, as no output writes nan.)
    if (why.find("NaN") != std::string::npos) why = "Simbody refused a state whose numbers are not finite";
    w.setUnknowns(x);
    return fail(StaticStatus::kNonFinite, "the model cannot be evaluated at an iterate (" + why + ")" + farFromLinear());
  }
  s.pose = poseOf(m.platform, w.state);
  // The motor holds what the screw pin's generalized residual force would otherwise accelerate.
  const SimTK::Vector f = w.generalizedForces();
  for (std::size_t leg = 0; leg < 6; ++leg) {
    const hinge::Vector6d d_base = m.base_hinges[leg]->deformation(w.state);
    const hinge::Vector6d d_top = m.platform_hinges[leg]->deformation(w.state);
    const hinge::HingeResponse base = m.base_hinges[leg]->model().evaluate(d_base);
    const hinge::HingeResponse top = m.platform_hinges[leg]->model().evaluate(d_top);
    s.leg_axial_force[leg] = -base.force[hinge::kAxial];  // tension when the hinge is stretched
    s.motor_torque[leg] = -f[int(m.screws[leg].getFirstUIndex(w.state))];
    s.hinges[leg] = {d_base[0], d_base[1], d_base[2], base.von_mises, base.safety_factor, base.stopEngaged()};
    s.hinges[leg + 6] = {d_top[0], d_top[1], d_top[2], top.von_mises, top.safety_factor, top.stopEngaged()};
  }
  for (const kinematics::LimitCheck& v : kinematics::checkLimits(m.geometry, s.pose).violations)
    s.limit_violations.push_back(v.describe());
  return s;
}

}  // namespace hexbench::sim
