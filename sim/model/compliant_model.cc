#include "sim/model/compliant_model.h"

#include <Simbody.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "common/text.h"
#include "kinematics/inverse_kinematics.h"
#include "kinematics/limits.h"
#include "sim/model/hinge_force.h"
#include "sim/model/platform_load.h"
#include "sim/model/simbody_conversions.h"

namespace hexbench::sim {
namespace {

// Leg body layout (assumptions, not in the paper): the housing's centre of mass 0.12 m above the
// base hinge along the leg, the screw's at mid-leg, the nut and rod's 0.15 m below the platform
// hinge; each a solid cylinder (housing Ø100 × 250 mm, screw Ø40 × 250 mm, rod Ø50 × 300 mm).
constexpr double kHousingCom = 0.12, kHousingRadius = 0.05, kHousingLength = 0.25;
constexpr double kScrewRadius = 0.02, kScrewLength = 0.25;
constexpr double kNutCom = -0.15, kNutRadius = 0.025, kNutLength = 0.30;

// A cylinder along z of mass m, centre of mass at (0, 0, z_com), as body mass properties.
SimTK::MassProperties cylinder(double mass, double z_com, double radius, double length) {
  const double axial = 0.5 * mass * radius * radius;
  const double transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  const SimTK::Vec3 com(0, 0, z_com);
  const SimTK::Inertia about_com(SimTK::Vec3(transverse, transverse, axial));
  return SimTK::MassProperties(mass, com, about_com.shiftFromMassCenter(com, mass));
}

// Platform and payload as one body, in the pivot frame C.
SimTK::MassProperties platformBody(const HexapodConfig& c, bool payload) {
  // The model's platform frame is C, the pivot frame (HexapodConfig::pivot).
  const RigidBodyConfig platform = c.inPivotFrame(c.platform), payload_body = c.inPivotFrame(c.payload);
  double mass = platform.mass;
  SimTK::Vec3 first_moment = mass * toVec3(platform.center_of_mass);
  SimTK::Inertia inertia = SimTK::Inertia(toVec3(platform.principal_inertia))
                               .shiftFromMassCenter(toVec3(platform.center_of_mass), platform.mass);
  if (payload) {
    mass += payload_body.mass;
    first_moment += payload_body.mass * toVec3(payload_body.center_of_mass);
    inertia += SimTK::Inertia(toVec3(payload_body.principal_inertia))
                   .shiftFromMassCenter(toVec3(payload_body.center_of_mass), payload_body.mass);
  }
  // A massless platform (allowed: statics need no mass) has its centre of mass at its origin.
  return SimTK::MassProperties(mass, mass > 0.0 ? first_moment / mass : SimTK::Vec3(0), inertia);
}

std::array<double, 6> legPitches(const kinematics::HexapodGeometry& geometry) {
  std::array<double, 6> pitch;
  for (int i = 0; i < kinematics::kNumLegs; ++i) pitch[std::size_t(i)] = kinematics::signedPitch(geometry.actuator(i));
  return pitch;
}

double lengthScale(const kinematics::HexapodGeometry& geometry) {
  double size = 1.0;
  for (int i = 0; i < kinematics::kNumLegs; ++i)
    size = std::max({size, geometry.p_BoBi_B(i).norm(), geometry.p_PoAi_P(i).norm() + geometry.homePose().head<3>().norm()});
  return size;
}

}  // namespace

const char* toString(StaticStatus status) {
  switch (status) {
    case StaticStatus::kConverged: return "converged";
    case StaticStatus::kMaxIterations: return "not converged (iteration limit)";
    case StaticStatus::kSingular: return "not converged (singular Jacobian)";
    case StaticStatus::kNonFinite: return "not converged (non-finite residual)";
  }
  return "unknown";
}

struct CompliantModel::Impl {
  Impl(const HexapodConfig& c, const ModelOptions& o)
      : config(c), options(o), geometry(c.geometry()), signed_pitch(legPitches(geometry)),
        length_scale(lengthScale(geometry)), matter(system), forces(system) {
    using namespace SimTK;
    const kinematics::Transform X_home = kinematics::transformFromPose(geometry.homePose());
    // Platform on a Free mobilizer whose zero is the home pose.
    platform = MobilizedBody::Free(matter.Ground(), toTransform(X_home), Body::Rigid(platformBody(c, o.payload)),
                                   Transform());
    for (std::size_t leg = 0; leg < 6; ++leg) {
      const int i = int(leg);
      const Transform X_G_Hb(toRotation(geometry.R_BHb(i)), toVec3(geometry.p_BoBi_B(i)));
      const double L0 = geometry.homeLength(i);
      housings[leg] = MobilizedBody::Free(matter.Ground(), X_G_Hb,
                                        Body::Rigid(cylinder(c.leg_bodies.housing_mass, kHousingCom, kHousingRadius, kHousingLength)),
                                        Transform());
      screws[leg] = MobilizedBody::Pin(housings[leg], Transform(),
                                     Body::Rigid(cylinder(c.leg_bodies.screw_mass, 0.5 * L0, kScrewRadius, kScrewLength)),
                                     Transform());
      const double actuator_stiffness = c.legActuatorStiffness(i);
      const bool compliant_actuator = std::isfinite(actuator_stiffness);
      const double nut_mass = compliant_actuator ? 0.5 * c.leg_bodies.nut_mass : c.leg_bodies.nut_mass;
      nuts[leg] = MobilizedBody::Screw(screws[leg], Transform(Vec3(0, 0, L0)),
                                       Body::Rigid(cylinder(nut_mass, kNutCom, kNutRadius, kNutLength)), Transform(),
                                       signed_pitch[leg]);
      upper[leg] = nuts[leg];
      if (compliant_actuator) {
        // The actuator's own axial stiffness in series: the rod slides along the leg on the nut
        // against a linear spring (Simbody's Slider moves along x, turned onto the leg's z).
        const Transform along_leg(Rotation(-Pi / 2, YAxis));
        rods[leg] = MobilizedBody::Slider(nuts[leg], along_leg,
                                          Body::Rigid(cylinder(nut_mass, kNutCom, kNutRadius, kNutLength)), along_leg);
        Force::MobilityLinearSpring(forces, rods[leg], MobilizerQIndex(0), actuator_stiffness, 0.0);
        upper[leg] = rods[leg];
      }
      auto* base = new HingeForce(c.baseHinge(i), matter.Ground(), X_G_Hb, housings[leg], Transform());
      Force::Custom(forces, base);  // the force subsystem owns the implementation
      base_hinges[leg] = base;
      // The nut's frame at home is the housing's; the platform hinge frame M on the nut is turned
      // so that it coincides with the platform's hinge frame at home (no preload).
      const ::Eigen::Matrix3d R_nut_M = geometry.R_BHb(i).transpose() * X_home.R_BP * geometry.R_PHp(i);
      auto* top = new HingeForce(c.platformHinge(i), platform, Transform(toRotation(geometry.R_PHp(i)), toVec3(geometry.p_PoAi_P(i))),
                                 upper[leg], Transform(toRotation(R_nut_M)));
      Force::Custom(forces, top);
      platform_hinges[leg] = top;
    }
    if (o.gravity) {
      // Elevation e about the base's y axis: zenith (π/2) puts gravity along −z of B.
      const Vec3 g = o.gravity_magnitude * Vec3(-std::cos(o.elevation), 0.0, -std::sin(o.elevation));
      Force::Gravity(forces, matter, g);
    }
    auto* platform_load = new PlatformLoad(forces, platform);
    Force::Custom(forces, platform_load);
    load = platform_load;
    // Dampers on every mobility but the screws, off unless settle() turns them on (in a State).
    auto damp = [&](const MobilizedBody& body, int count) {
      for (int k2 = 0; k2 < count; ++k2) dampers.push_back(Force::MobilityLinearDamper(forces, body, MobilizerUIndex(k2), 0.0));
    };
    damp(platform, 6);
    for (std::size_t leg = 0; leg < 6; ++leg) {
      damp(housings[leg], 6);
      damp(nuts[leg], 1);
      if (rods[leg].isInSubsystem()) damp(rods[leg], 1);
    }

    default_state = system.realizeTopology();
    matter.setUseEulerAngles(default_state, true);
    system.realizeModel(default_state);
    // The dampers are for settle() alone: disabled, they cost nothing in the residual evaluations.
    for (const auto& damper : dampers) damper.disable(default_state);
    auto add = [&](const MobilizedBody& body) {
      for (int k2 = 0; k2 < body.getNumQ(default_state); ++k2) q_index.push_back(int(body.getFirstQIndex(default_state)) + k2);
      for (int k2 = 0; k2 < body.getNumU(default_state); ++k2) u_index.push_back(int(body.getFirstUIndex(default_state)) + k2);
    };
    add(platform);
    for (std::size_t leg = 0; leg < 6; ++leg) {
      leg_first[leg] = q_index.size();
      add(housings[leg]);
      add(nuts[leg]);
      if (rods[leg].isInSubsystem()) add(rods[leg]);
      leg_count[leg] = q_index.size() - leg_first[leg];
    }
  }

  const HexapodConfig config;
  const ModelOptions options;
  const kinematics::HexapodGeometry geometry;
  // Each leg's screw mobilizer pitch, m per rad of the nut relative to the screw: lead/2π,
  // negative for a left-hand thread.
  const std::array<double, 6> signed_pitch;
  // m: at least 1 m and at least the size of the hexapod; positions are rounded relative to it.
  const double length_scale;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::MobilizedBody::Free platform;
  std::array<SimTK::MobilizedBody::Free, 6> housings;
  std::array<SimTK::MobilizedBody::Pin, 6> screws;
  std::array<SimTK::MobilizedBody::Screw, 6> nuts;
  std::array<SimTK::MobilizedBody::Slider, 6> rods;  // only with a finite actuator stiffness
  std::array<SimTK::MobilizedBody, 6> upper;         // what the platform hinge holds: rod or nut
  std::array<const HingeForce*, 6> base_hinges{}, platform_hinges{};  // owned by the force subsystem
  const PlatformLoad* load = nullptr;                                  // owned by the force subsystem
  std::vector<SimTK::Force::MobilityLinearDamper> dampers;  // in the order of u_index
  SimTK::State default_state;  // realized to Model, Euler angles on; copied into each workspace
  std::vector<int> q_index, u_index;  // the unknowns: every mobility but the screw pins
  // Where each leg's unknowns are among them (the platform's six come first) and how many.
  std::array<std::size_t, 6> leg_first{}, leg_count{};
};

CompliantModel::CompliantModel(const HexapodConfig& config, const ModelOptions& options)
    : impl_(std::make_unique<const Impl>(config, options)) {}

CompliantModel::~CompliantModel() = default;

const kinematics::HexapodGeometry& CompliantModel::geometry() const { return impl_->geometry; }
const HexapodConfig& CompliantModel::config() const { return impl_->config; }
const ModelOptions& CompliantModel::options() const { return impl_->options; }

kinematics::Vector6d CompliantModel::motorAngles(const kinematics::Pose& pose, bool passive_spiral_correction) const {
  const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(impl_->geometry, pose);
  kinematics::Vector6d angles;
  for (int i = 0; i < kinematics::kNumLegs; ++i) {
    const kinematics::LegState& leg = ik.legs[std::size_t(i)];
    // The nut's advance is pitch × (its turn relative to the screw) = pitch × (twist − motor
    // angle): the motor supplies δL1 = −pitch·θ (eq. 6), the twist supplies δL2 (eq. 13).
    const double active = passive_spiral_correction ? leg.active_length : leg.delta_length;
    angles[i] = -active / impl_->signed_pitch[std::size_t(i)];
  }
  return angles;
}

struct ModelWorkspace::Data {
  Data(const CompliantModel& owner, const StaticOptions& solver_options)
      : model(owner), m(*owner.impl_), options(solver_options), state(m.default_state) {
    state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);  // SIMBODY-NOTES trap 3
    m.system.realize(state, SimTK::Stage::Position);
  }

  // Every body where the rigid kinematics put it for `pose`, screws at `motor_angles`.
  void setRigidConfiguration(const kinematics::Pose& pose, const kinematics::Vector6d& motor_angles) {
    using namespace SimTK;
    const kinematics::Transform X = kinematics::transformFromPose(pose);
    const Transform X_GF = toTransform(kinematics::transformFromPose(m.geometry.homePose()));
    m.platform.setQToFitTransform(state, ~X_GF * toTransform(X));
    const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(m.geometry, pose);
    const auto angles = kinematics::hingeAngles(m.geometry, pose);
    for (std::size_t leg = 0; leg < 6; ++leg) {
      const Rotation R_F_housing = Rotation(angles[leg].base.about_first_axis, XAxis) *
                                   Rotation(angles[leg].base.about_second_axis, YAxis);
      m.housings[leg].setQToFitTransform(state, Transform(R_F_housing, Vec3(0)));
      m.screws[leg].setOneQ(state, 0, motor_angles[int(leg)]);
      m.nuts[leg].setOneQ(state, 0, ik.legs[leg].delta_length / m.signed_pitch[leg]);
      if (m.rods[leg].isInSubsystem()) m.rods[leg].setOneQ(state, 0, 0.0);
    }
  }

  // Jᵀ·F + mobility forces for every mobility (SIMBODY-NOTES: the negative of Simbody's
  // residual force ignoring constraints).
  SimTK::Vector generalizedForces() {
    ++counters.residual_evaluations;
    m.system.realize(state, SimTK::Stage::Dynamics);
    SimTK::Vector f;
    m.matter.multiplyBySystemJacobianTranspose(state, m.system.getRigidBodyForces(state, SimTK::Stage::Dynamics), f);
    f += m.system.getMobilityForces(state, SimTK::Stage::Dynamics);
    return f;
  }

  // The generalized forces on the unknown mobilities (everything but the screws).
  Eigen::VectorXd residual() {
    const SimTK::Vector f = generalizedForces();
    Eigen::VectorXd r(m.u_index.size());
    for (std::size_t k = 0; k < m.u_index.size(); ++k) r[Eigen::Index(k)] = f[m.u_index[k]];
    return r;
  }

  Eigen::VectorXd unknowns() const {
    Eigen::VectorXd x(m.q_index.size());
    for (std::size_t k = 0; k < m.q_index.size(); ++k) x[Eigen::Index(k)] = state.getQ()[m.q_index[k]];
    return x;
  }

  void setUnknowns(const Eigen::VectorXd& x) {
    SimTK::Vector& q = state.updQ();
    for (std::size_t k = 0; k < m.q_index.size(); ++k) q[m.q_index[k]] = x[Eigen::Index(k)];
  }

  // ∂r/∂x by central differences, one column at a time (2n residual evaluations): for
  // comparison with jacobian() only.
  Eigen::MatrixXd denseJacobian(double h) {
    const Eigen::VectorXd x0 = unknowns();
    const Eigen::Index n = x0.size();
    Eigen::MatrixXd J(n, n);
    for (Eigen::Index k = 0; k < n; ++k) J.col(k) = column(x0, k, h);
    setUnknowns(x0);
    return J;
  }

  // ∂r/∂x_k by a central difference of step h about x0 (the unknowns are left perturbed).
  Eigen::VectorXd column(const Eigen::VectorXd& x0, Eigen::Index k, double h) {
    Eigen::VectorXd x = x0;
    x[k] = x0[k] + h;
    setUnknowns(x);
    const Eigen::VectorXd plus = residual();
    x[k] = x0[k] - h;
    setUnknowns(x);
    return (plus - residual()) / (2.0 * h);
  }

  // The spatial force (moment about the platform's origin, force; in Ground) each leg's platform
  // hinge applies to the platform, at the current configuration (realized to Position).
  std::array<SimTK::SpatialVec, 6> platformHingeForces() {
    std::array<SimTK::SpatialVec, 6> on_platform;
    for (std::size_t leg = 0; leg < 6; ++leg) {
      scratch_body_forces = SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0));
      m.platform_hinges[leg]->calcForce(state, scratch_body_forces, scratch_particle_forces, scratch_mobility_forces);
      on_platform[leg] = scratch_body_forces[m.platform.getMobilizedBodyIndex()];
    }
    return on_platform;
  }

  // ∂r/∂x by central differences in 6 + 2·max(n_leg) residual evaluations instead of 2n (26
  // instead of 96 for rigid actuators), grouping columns Curtis–Powell–Reid style. The structure:
  // leg i's residual depends on the platform's unknowns and its own only, the platform's on
  // everything. So the platform's six columns are differenced one by one, and the j-th unknown of
  // every leg together: each leg's rows see only its own perturbation. The platform's rows of a
  // grouped column would mix the legs, but they are a sum over the legs' platform hinges, each
  // depending on the platform (not perturbed then) and its own leg only: each hinge's force on the
  // platform is differenced on its own and mapped to the platform's rows by the platform
  // mobilizer's Jacobian transpose (constant while the platform is not perturbed).
  Eigen::MatrixXd jacobian(double h) {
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
  std::optional<std::string> buildJacobian(const Eigen::VectorXd& x, const StaticOptions& solver) {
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

  // ∂q for a perturbation dx of the generalized speeds `coords` (indices into u; the others
  // zero): N·dx, N at the current configuration.
  SimTK::Vector qPerturbation(const std::vector<int>& coords, const Eigen::VectorXd& dx) const {
    SimTK::Vector u(state.getNU(), 0.0);
    for (std::size_t k = 0; k < coords.size(); ++k) u[coords[k]] = dx[Eigen::Index(k)];
    SimTK::Vector dq;
    m.matter.multiplyByN(state, false, u, dq);
    return dq;
  }

  double scaledResidual(const Eigen::VectorXd& r) const { return r.cwiseAbs().cwiseQuotient(residual_tolerance).maxCoeff(); }
  bool stepWithinTolerance(const Eigen::VectorXd& step) const {
    return (step.cwiseAbs().array() <= step_tolerance.array()).all();
  }

  const CompliantModel& model;
  const CompliantModel::Impl& m;
  const StaticOptions options;
  SimTK::State state;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool have_jacobian = false;
  Eigen::VectorXd residual_tolerance, step_tolerance;  // per unknown, set with the Jacobian
  Counters counters;
  // Scratch for platformHingeForces().
  SimTK::Vector_<SimTK::SpatialVec> scratch_body_forces{m.matter.getNumBodies()};
  SimTK::Vector_<SimTK::Vec3> scratch_particle_forces;
  SimTK::Vector scratch_mobility_forces;
};

ModelWorkspace::ModelWorkspace(const CompliantModel& model, const StaticOptions& options)
    : data_(std::make_unique<Data>(model, options)) {}

StaticSolution ModelWorkspace::solve(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess) {
  return solve(motor_angles, guess, data_->options);
}

ModelWorkspace::~ModelWorkspace() = default;

const ModelWorkspace::Counters& ModelWorkspace::counters() const { return data_->counters; }
const CompliantModel& ModelWorkspace::model() const { return data_->model; }

void ModelWorkspace::forgetJacobian() { data_->have_jacobian = false; }

Eigen::MatrixXd ModelWorkspace::equilibriumJacobian(bool grouped, double step) {
  return grouped ? data_->jacobian(step) : data_->denseJacobian(step);
}

void ModelWorkspace::setExternalLoad(const Eigen::Vector3d& force_B, const Eigen::Vector3d& moment_B,
                                     const Eigen::Vector3d& p_PoQ_P) {
  data_->m.load->set(data_->state, toVec3(force_B), toVec3(moment_B), toVec3(p_PoQ_P));
}

kinematics::Pose ModelWorkspace::minimizeEnergy(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                                                double tolerance) {
  Data& d = *data_;
  d.setRigidConfiguration(guess, motor_angles);
  try {
    SimTK::LocalEnergyMinimizer::minimizeEnergy(d.m.system, d.state, tolerance);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("LocalEnergyMinimizer failed: ") + e.what());
  }
  d.m.system.realize(d.state, SimTK::Stage::Position);
  return poseOf(d.m.platform, d.state);
}

kinematics::Pose ModelWorkspace::settle(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                                        double time_limit) {
  Data& d = *data_;
  const CompliantModel::Impl& m = d.m;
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
  d.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);  // SIMBODY-NOTES trap 3
  for (std::size_t leg = 0; leg < 6; ++leg) m.screws[leg].unlock(d.state);
  for (const auto& damper : m.dampers) {
    damper.setDamping(d.state, 0.0);
    damper.disable(d.state);
  }
  d.state.updU() = 0.0;
  m.system.realize(d.state, SimTK::Stage::Position);
  return poseOf(m.platform, d.state);
}

Linearization ModelWorkspace::linearize(double step) {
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
  Linearization lin;
  Eigen::MatrixXd K(n, n);
  // q ← q + N·δx with N at the equilibrium: every column's δq before any perturbation.
  std::vector<SimTK::Vector> dqs;
  for (Eigen::Index k = 0; k < n; ++k) dqs.push_back(w.qPerturbation(coords, step * Eigen::VectorXd::Unit(n, k)));
  for (Eigen::Index k = 0; k < n; ++k) {
    const SimTK::Vector& dq = dqs[std::size_t(k)];
    w.state.updQ() = q0 + dq;
    const Eigen::VectorXd plus = forces();
    w.state.updQ() = q0 - dq;
    K.col(k) = -(plus - forces()) / (2.0 * step);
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
    const Eigen::Vector3d p_GM = toEigen(body.getBodyOriginLocation(w.state));
    for (int axis = 0; axis < 6; ++axis) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero(), omega = Eigen::Vector3d::Zero();
      (axis < 3 ? v : omega)[axis % 3] = 1.0;
      const Eigen::Vector3d velocity = v + omega.cross(p_GM);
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

std::vector<kinematics::Vector6d> ModelWorkspace::freeVibration(const Eigen::VectorXd& dx, double duration,
                                                                double interval) {
  Data& d = *data_;
  const CompliantModel::Impl& m = d.m;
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
  d.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);  // SIMBODY-NOTES trap 3
  m.system.realize(d.state, SimTK::Stage::Position);
  return samples;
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
