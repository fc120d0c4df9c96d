#include "sim/model/compliant_model.h"

#include <Simbody.h>

#include <Eigen/LU>
#include <cmath>
#include <vector>

#include "kinematics/inverse_kinematics.h"
#include "kinematics/limits.h"
#include "common/text.h"

namespace hexbench::sim {
namespace {

// Leg body layout (assumptions, not in the paper): the housing's centre of mass 0.12 m above the
// base hinge along the leg, the screw's at mid-leg, the nut and rod's 0.15 m below the platform
// hinge; each a solid cylinder (housing Ø100 × 250 mm, screw Ø40 × 250 mm, rod Ø50 × 300 mm).
constexpr double kHousingCom = 0.12, kHousingRadius = 0.05, kHousingLength = 0.25;
constexpr double kScrewRadius = 0.02, kScrewLength = 0.25;
constexpr double kNutCom = -0.15, kNutRadius = 0.025, kNutLength = 0.30;

SimTK::Vec3 toVec3(const Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

SimTK::Rotation toRotation(const Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
  return SimTK::Rotation(m, true);
}

Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R.asMat33()(r, c);
  return m;
}

// X_BP of the platform body as a pose.
kinematics::Pose poseOf(const SimTK::MobilizedBody& platform, const SimTK::State& state) {
  const SimTK::Transform& X_GP = platform.getBodyTransform(state);
  kinematics::Transform X;
  X.R_BP = toEigen(X_GP.R());
  X.p_BoPo_B = Eigen::Vector3d(X_GP.p()[0], X_GP.p()[1], X_GP.p()[2]);
  return kinematics::poseFromTransform(X);
}

// A cylinder along z of mass m, centre of mass at (0, 0, z_com), as body mass properties.
SimTK::MassProperties cylinder(double mass, double z_com, double radius, double length) {
  const double axial = 0.5 * mass * radius * radius;
  const double transverse = mass * (3.0 * radius * radius + length * length) / 12.0;
  const SimTK::Vec3 com(0, 0, z_com);
  const SimTK::Inertia about_com(SimTK::Vec3(transverse, transverse, axial));
  return SimTK::MassProperties(mass, com, about_com.shiftFromMassCenter(com, mass));
}

// Platform and payload as one body in frame P.
SimTK::MassProperties platformBody(const HexapodConfig& c, bool payload) {
  double mass = c.platform.mass;
  SimTK::Vec3 first_moment = mass * toVec3(c.platform.center_of_mass);
  SimTK::Inertia inertia = SimTK::Inertia(toVec3(c.platform.principal_inertia))
                               .shiftFromMassCenter(toVec3(c.platform.center_of_mass), c.platform.mass);
  if (payload) {
    mass += c.payload.mass;
    first_moment += c.payload.mass * toVec3(c.payload.center_of_mass);
    inertia += SimTK::Inertia(toVec3(c.payload.principal_inertia))
                   .shiftFromMassCenter(toVec3(c.payload.center_of_mass), c.payload.mass);
  }
  return SimTK::MassProperties(mass, first_moment / mass, inertia);
}

// An external force at a platform point and a moment, re-evaluated at every configuration.
class PlatformLoad : public SimTK::Force::Custom::Implementation {
 public:
  explicit PlatformLoad(const SimTK::MobilizedBody& platform) : platform_(platform) {}
  void set(const SimTK::Vec3& force, const SimTK::Vec3& moment, const SimTK::Vec3& station) {
    force_ = force;
    moment_ = moment;
    station_ = station;
  }
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    platform_.applyForceToBodyPoint(state, station_, force_, body_forces);
    platform_.applyBodyTorque(state, moment_, body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  SimTK::MobilizedBody platform_;
  SimTK::Vec3 force_{0}, moment_{0}, station_{0};
};

// One flexure hinge between frame F on body 1 and frame M on body 2, evaluated by the hinge model
// (hinge_model/hinge_model.h) in Simbody's bushing coordinates: d = [body-fixed x-y-z angles of M
// in F, position of Mo from Fo in F]. The model returns the restoring generalized force τ; the
// moment on M is E⁻ᵀ·τ_rot (E maps the angle rates to the angular velocity of M in F, in F) and
// the force on M at Mo is τ_trans in F; body 1 gets the opposite at the same point. This is
// Force::LinearBushing's law with the hinge model's full 6×6 stiffness and mechanical stop.
class HingeForce : public SimTK::Force::Custom::Implementation {
 public:
  HingeForce(const hinge::HingeModel& model, const SimTK::MobilizedBody& body_F, const SimTK::Transform& X_B1F,
             const SimTK::MobilizedBody& body_M, const SimTK::Transform& X_B2M)
      : model_(model), body_F_(body_F), body_M_(body_M), X_B1F_(X_B1F), X_B2M_(X_B2M) {}

  hinge::Vector6d deformation(const SimTK::State& state) const {
    const SimTK::Transform X_FM = ~(body_F_.getBodyTransform(state) * X_B1F_) * (body_M_.getBodyTransform(state) * X_B2M_);
    const SimTK::Vec3 angles = X_FM.R().convertRotationToBodyFixedXYZ();
    hinge::Vector6d d;
    d << angles[0], angles[1], angles[2], X_FM.p()[0], X_FM.p()[1], X_FM.p()[2];
    return d;
  }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    const SimTK::Transform X_GF = body_F_.getBodyTransform(state) * X_B1F_;
    const SimTK::Transform X_FM = ~X_GF * (body_M_.getBodyTransform(state) * X_B2M_);
    const hinge::Vector6d d = deformation(state);
    const hinge::HingeResponse r = model_.evaluate(d);
    const double s1 = std::sin(d[0]), c1 = std::cos(d[0]), s2 = std::sin(d[1]), c2 = std::cos(d[1]);
    Eigen::Matrix3d E;
    E << 1.0, 0.0, s2,
         0.0, c1, -s1 * c2,
         0.0, s1, c1 * c2;
    const Eigen::Vector3d moment_F = E.transpose().lu().solve(r.force.head<3>());
    const SimTK::Vec3 moment_G = X_GF.R() * toVec3(moment_F);
    const SimTK::Vec3 force_G = X_GF.R() * toVec3(r.force.tail<3>());
    body_M_.applyForceToBodyPoint(state, X_B2M_.p(), force_G, body_forces);
    body_M_.applyBodyTorque(state, moment_G, body_forces);
    body_F_.applyForceToBodyPoint(state, X_B1F_ * X_FM.p(), -force_G, body_forces);
    body_F_.applyBodyTorque(state, -moment_G, body_forces);
  }

  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override {
    const hinge::Vector6d d = deformation(state);
    return 0.5 * d.dot(model_.parameters().stiffness.matrix() * d);
  }

  const hinge::HingeModel& model() const { return model_; }

 private:
  hinge::HingeModel model_;
  SimTK::MobilizedBody body_F_, body_M_;
  SimTK::Transform X_B1F_, X_B2M_;
};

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
  explicit Impl(const HexapodConfig& c, const ModelOptions& options)
      : config(c), geometry(c.geometry()), matter(system), forces(system) {
    using namespace SimTK;
    const kinematics::Transform X_home = kinematics::transformFromPose(geometry.homePose());
    // Platform on a Free mobilizer whose zero is the home pose.
    platform = MobilizedBody::Free(matter.Ground(), Transform(toRotation(X_home.R_BP), toVec3(X_home.p_BoPo_B)),
                                   Body::Rigid(platformBody(c, options.payload)), Transform());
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
      const bool compliant_actuator = std::isfinite(c.actuator_stiffness);
      const double nut_mass = compliant_actuator ? 0.5 * c.leg_bodies.nut_mass : c.leg_bodies.nut_mass;
      nuts[leg] = MobilizedBody::Screw(screws[leg], Transform(Vec3(0, 0, L0)),
                                       Body::Rigid(cylinder(nut_mass, kNutCom, kNutRadius, kNutLength)), Transform(),
                                       signed_pitch);
      upper[leg] = nuts[leg];
      if (compliant_actuator) {
        // The actuator's own axial stiffness in series: the rod slides along the leg on the nut
        // against a linear spring (Simbody's Slider moves along x, turned onto the leg's z).
        const Transform along_leg(Rotation(-Pi / 2, YAxis));
        rods[leg] = MobilizedBody::Slider(nuts[leg], along_leg,
                                          Body::Rigid(cylinder(nut_mass, kNutCom, kNutRadius, kNutLength)), along_leg);
        Force::MobilityLinearSpring(forces, rods[leg], MobilizerQIndex(0), c.actuator_stiffness, 0.0);
        upper[leg] = rods[leg];
      }
      base_hinges[leg] = new HingeForce(c.hinge, matter.Ground(), X_G_Hb, housings[leg], Transform());
      Force::Custom(forces, base_hinges[leg]);
      // The nut's frame at home is the housing's; the platform hinge frame M on the nut is turned
      // so that it coincides with the platform's hinge frame at home (no preload).
      const ::Eigen::Matrix3d R_nut_M = geometry.R_BHb(i).transpose() * X_home.R_BP * geometry.R_PHp(i);
      platform_hinges[leg] = new HingeForce(c.hinge, platform, Transform(toRotation(geometry.R_PHp(i)), toVec3(geometry.p_PoAi_P(i))),
                                            upper[leg], Transform(toRotation(R_nut_M)));
      Force::Custom(forces, platform_hinges[leg]);
    }
    if (options.gravity) {
      // Elevation e about the base's y axis: zenith (π/2) puts gravity along −z of B.
      const Vec3 g = options.gravity_magnitude * Vec3(-std::cos(options.elevation), 0.0, -std::sin(options.elevation));
      Force::Gravity(forces, matter, g);
    }
    load = new PlatformLoad(platform);
    Force::Custom(forces, load);  // the force subsystem owns the implementation
    // Dampers on every mobility but the screws, off unless settle() turns them on.
    auto damp = [&](const MobilizedBody& body, int count) {
      for (int k2 = 0; k2 < count; ++k2) dampers.push_back(Force::MobilityLinearDamper(forces, body, MobilizerUIndex(k2), 0.0));
    };
    damp(platform, 6);
    for (std::size_t leg = 0; leg < 6; ++leg) {
      damp(housings[leg], 6);
      damp(nuts[leg], 1);
      if (rods[leg].isInSubsystem()) damp(rods[leg], 1);
    }

    state = system.realizeTopology();
    matter.setUseEulerAngles(state, true);
    system.realizeModel(state);
    auto add = [&](const MobilizedBody& body) {
      for (int k2 = 0; k2 < body.getNumQ(state); ++k2) q_index.push_back(int(body.getFirstQIndex(state)) + k2);
      for (int k2 = 0; k2 < body.getNumU(state); ++k2) u_index.push_back(int(body.getFirstUIndex(state)) + k2);
    };
    add(platform);
    for (std::size_t leg = 0; leg < 6; ++leg) {
      add(housings[leg]);
      add(nuts[leg]);
      if (rods[leg].isInSubsystem()) add(rods[leg]);
    }
    system.realize(state, Stage::Position);
  }

  // Every body where the rigid kinematics put it for `pose`, screws at `motor_angles`.
  void setRigidConfiguration(const kinematics::Pose& pose, const kinematics::Vector6d& motor_angles) {
    using namespace SimTK;
    const kinematics::Transform X_home = kinematics::transformFromPose(geometry.homePose());
    const kinematics::Transform X = kinematics::transformFromPose(pose);
    const Transform X_GF(toRotation(X_home.R_BP), toVec3(X_home.p_BoPo_B));
    platform.setQToFitTransform(state, ~X_GF * Transform(toRotation(X.R_BP), toVec3(X.p_BoPo_B)));
    const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(geometry, pose);
    const auto angles = kinematics::hingeAngles(geometry, pose);
    for (std::size_t leg = 0; leg < 6; ++leg) {
      const Rotation R_F_housing = Rotation(angles[leg].base.about_first_axis, XAxis) *
                                   Rotation(angles[leg].base.about_second_axis, YAxis);
      housings[leg].setQToFitTransform(state, Transform(R_F_housing, Vec3(0)));
      screws[leg].setOneQ(state, 0, motor_angles[int(leg)]);
      nuts[leg].setOneQ(state, 0, ik.legs[leg].delta_length / signed_pitch);
      if (rods[leg].isInSubsystem()) rods[leg].setOneQ(state, 0, 0.0);
    }
  }


  // Jᵀ·F + mobility forces for every mobility (SIMBODY-NOTES: the negative of Simbody's
  // residual force ignoring constraints).
  SimTK::Vector generalizedForces() {
    system.realize(state, SimTK::Stage::Dynamics);
    SimTK::Vector f;
    matter.multiplyBySystemJacobianTranspose(state, system.getRigidBodyForces(state, SimTK::Stage::Dynamics), f);
    f += system.getMobilityForces(state, SimTK::Stage::Dynamics);
    return f;
  }

  // The generalized forces on the unknown mobilities (everything but the screws).
  Eigen::VectorXd residual() {
    const SimTK::Vector f = generalizedForces();
    Eigen::VectorXd r(u_index.size());
    for (std::size_t k = 0; k < u_index.size(); ++k) r[Eigen::Index(k)] = f[u_index[k]];
    return r;
  }

  Eigen::VectorXd unknowns() const {
    Eigen::VectorXd x(q_index.size());
    for (std::size_t k = 0; k < q_index.size(); ++k) x[Eigen::Index(k)] = state.getQ()[q_index[k]];
    return x;
  }

  void setUnknowns(const Eigen::VectorXd& x) {
    SimTK::Vector& q = state.updQ();
    for (std::size_t k = 0; k < q_index.size(); ++k) q[q_index[k]] = x[Eigen::Index(k)];
  }

  Eigen::MatrixXd jacobian(double h) {
    const Eigen::VectorXd x0 = unknowns();
    const Eigen::Index n = x0.size();
    Eigen::MatrixXd J(n, n);
    for (Eigen::Index k = 0; k < n; ++k) {
      Eigen::VectorXd x = x0;
      x[k] = x0[k] + h;
      setUnknowns(x);
      const Eigen::VectorXd plus = residual();
      x[k] = x0[k] - h;
      setUnknowns(x);
      J.col(k) = (plus - residual()) / (2.0 * h);
    }
    setUnknowns(x0);
    return J;
  }

  HexapodConfig config;
  kinematics::HexapodGeometry geometry;
  // Screw mobilizer pitch, m per rad of the nut relative to the screw: lead/2π, negative for a
  // left-hand thread.
  double signed_pitch = geometry.actuator().screw_lead / (2.0 * SimTK::Pi) *
                        (geometry.actuator().screw_hand == kinematics::ScrewHand::kRight ? 1.0 : -1.0);
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::MobilizedBody::Free platform;
  std::array<SimTK::MobilizedBody::Free, 6> housings;
  std::array<SimTK::MobilizedBody::Pin, 6> screws;
  std::array<SimTK::MobilizedBody::Screw, 6> nuts;
  std::array<SimTK::MobilizedBody::Slider, 6> rods;  // only with a finite actuator stiffness
  std::array<SimTK::MobilizedBody, 6> upper;         // what the platform hinge holds: rod or nut
  std::array<HingeForce*, 6> base_hinges{}, platform_hinges{};  // owned by the force subsystem
  PlatformLoad* load = nullptr;  // owned by the force subsystem
  SimTK::State state;
  std::vector<int> q_index, u_index;
  std::vector<SimTK::Force::MobilityLinearDamper> dampers;  // in the order of u_index
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool have_jacobian = false;
};

CompliantModel::CompliantModel(const HexapodConfig& config, const ModelOptions& options)
    : impl_(std::make_unique<Impl>(config, options)) {}

CompliantModel::~CompliantModel() = default;

const kinematics::HexapodGeometry& CompliantModel::geometry() const { return impl_->geometry; }

kinematics::Vector6d CompliantModel::motorAngles(const kinematics::Pose& pose, bool passive_spiral_correction) const {
  const kinematics::InverseKinematics ik = kinematics::solveInverseKinematics(impl_->geometry, pose);
  kinematics::Vector6d angles;
  for (int i = 0; i < kinematics::kNumLegs; ++i) {
    const kinematics::LegState& leg = ik.legs[std::size_t(i)];
    // The nut's advance is pitch × (its turn relative to the screw) = pitch × (twist − motor
    // angle): the motor supplies δL1 = −pitch·θ (eq. 6), the twist supplies δL2 (eq. 13).
    const double active = passive_spiral_correction ? leg.active_length : leg.delta_length;
    angles[i] = -active / impl_->signed_pitch;
  }
  return angles;
}

void CompliantModel::forgetJacobian() { impl_->have_jacobian = false; }

kinematics::Pose CompliantModel::minimizeEnergy(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                                                double tolerance) {
  Impl& m = *impl_;
  m.setRigidConfiguration(guess, motor_angles);
  try {
    SimTK::LocalEnergyMinimizer::minimizeEnergy(m.system, m.state, tolerance);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("LocalEnergyMinimizer failed: ") + e.what());
  }
  m.system.realize(m.state, SimTK::Stage::Position);
  return poseOf(m.platform, m.state);
}

kinematics::Pose CompliantModel::settle(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                                        double time_limit) {
  Impl& m = *impl_;
  m.setRigidConfiguration(guess, motor_angles);
  // Near-critical damping per mobility from the stiffness and mass diagonals: c = 2·√(k·m).
  const Eigen::MatrixXd K = m.jacobian(1e-7);
  SimTK::Matrix M;
  m.system.realize(m.state, SimTK::Stage::Position);
  m.matter.calcM(m.state, M);
  for (std::size_t k = 0; k < m.u_index.size(); ++k) {
    const int u = m.u_index[k];
    m.dampers[k].setDamping(m.state, 2.0 * std::sqrt(std::abs(K(Eigen::Index(k), Eigen::Index(k))) * M(u, u)));
  }
  for (std::size_t leg = 0; leg < 6; ++leg) m.screws[leg].lock(m.state);
  m.state.updU() = 0.0;
  m.state.setTime(0.0);
  SimTK::RungeKuttaMersonIntegrator integrator(m.system);
  integrator.setAccuracy(1e-6);
  SimTK::TimeStepper stepper(m.system, integrator);
  stepper.initialize(m.state);
  for (double t = 0.01; t <= time_limit + 1e-12; t += 0.01) {
    stepper.stepTo(t);
    if (integrator.getState().getU().normInf() < 1e-9) break;
  }
  m.state = integrator.getState();
  m.state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);  // SIMBODY-NOTES trap 3
  for (std::size_t leg = 0; leg < 6; ++leg) m.screws[leg].unlock(m.state);
  for (auto& d : m.dampers) d.setDamping(m.state, 0.0);
  m.state.updU() = 0.0;
  m.system.realize(m.state, SimTK::Stage::Position);
  return poseOf(m.platform, m.state);
}

void CompliantModel::setExternalLoad(const Eigen::Vector3d& force_B, const Eigen::Vector3d& moment_B,
                                     const Eigen::Vector3d& p_PoQ_P) {
  impl_->load->set(toVec3(force_B), toVec3(moment_B), toVec3(p_PoQ_P));
  impl_->state.invalidateAllCacheAtOrAbove(SimTK::Stage::Position);
}

StaticSolution CompliantModel::solve(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                                     const StaticOptions& options) {
  Impl& m = *impl_;
  m.setRigidConfiguration(guess, motor_angles);
  StaticSolution s;
  // The factored Jacobian is kept between solves (chord Newton across nearby commands) and
  // rebuilt only when a chord step fails to reduce a residual that is still above tolerance
  // (below it, the residual is at its rounding floor and only the step still has to shrink).
  Eigen::PartialPivLU<Eigen::MatrixXd>& lu = m.lu;
  bool& have_jacobian = m.have_jacobian;
  double previous = std::numeric_limits<double>::infinity();
  for (s.iterations = 0; s.iterations <= options.max_iterations; ++s.iterations) {
    const Eigen::VectorXd r = m.residual();
    s.residual = r.cwiseAbs().maxCoeff();
    if (!std::isfinite(s.residual)) {
      have_jacobian = false;  // whatever led here, the next solve starts with a fresh Jacobian
      s.status = StaticStatus::kNonFinite;
      s.message = "the residual force became non-finite";
      return s;
    }
    if (s.iterations > 0 && s.last_step < options.step_tolerance && s.residual < options.residual_tolerance) {
      s.status = StaticStatus::kConverged;
      break;
    }
    if (s.iterations == options.max_iterations) {
      have_jacobian = false;
      s.status = StaticStatus::kMaxIterations;
      s.message = "no convergence in " + std::to_string(options.max_iterations) + " iterations: residual " +
                  hexbench::formatNumber(s.residual) + ", last step " + hexbench::formatNumber(s.last_step);
      return s;
    }
    if (!have_jacobian || (s.residual > 0.999 * previous && s.residual > options.residual_tolerance)) {
      lu.compute(m.jacobian(options.jacobian_step));
      ++s.jacobian_builds;
      have_jacobian = true;
      // The reciprocal condition estimate, not the determinant, which over- or underflows for a
      // 48×48 matrix with entries from 1e-6 to 1e9.
      if (!(lu.rcond() > 1e-18)) {
        have_jacobian = false;
        s.status = StaticStatus::kSingular;
        s.message = "singular equilibrium Jacobian (reciprocal condition " + hexbench::formatNumber(lu.rcond()) + ")";
        return s;
      }
    }
    previous = s.residual;
    const Eigen::VectorXd step = lu.solve(-r);
    s.last_step = step.cwiseAbs().maxCoeff();
    m.setUnknowns(m.unknowns() + step);
  }
  s.pose = poseOf(m.platform, m.state);
  // The motor holds what the screw pin's generalized residual force would otherwise accelerate.
  const SimTK::Vector f = m.generalizedForces();
  for (std::size_t leg = 0; leg < 6; ++leg) {
    const hinge::Vector6d d_base = m.base_hinges[leg]->deformation(m.state);
    const hinge::Vector6d d_top = m.platform_hinges[leg]->deformation(m.state);
    const hinge::HingeResponse base = m.base_hinges[leg]->model().evaluate(d_base);
    const hinge::HingeResponse top = m.platform_hinges[leg]->model().evaluate(d_top);
    s.leg_axial_force[leg] = -base.force[hinge::kAxial];  // tension when the hinge is stretched
    s.motor_torque[leg] = -f[int(m.screws[leg].getFirstUIndex(m.state))];
    s.hinges[leg] = {d_base[0], d_base[1], d_base[2], base.von_mises, base.safety_factor, base.stopEngaged()};
    s.hinges[leg + 6] = {d_top[0], d_top[1], d_top[2], top.von_mises, top.safety_factor, top.stopEngaged()};
  }
  for (const kinematics::LimitCheck& v : kinematics::checkLimits(m.geometry, s.pose).violations)
    s.limit_violations.push_back(v.describe());
  return s;
}

}  // namespace hexbench::sim
