// The compliant model's construction: the Simbody system of one hexapod (bodies, mobilizers,
// hinges, gravity, the platform load), built once and never changed (compliant_model.h).
#include "sim/model/compliant_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "kinematics/inverse_kinematics.h"
#include "sim/model/model_internals.h"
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

CompliantModel::Impl::Impl(const HexapodConfig& c, const ModelOptions& o)
    : config(c), options(o), geometry(c.geometry()), signed_pitch(legPitches(geometry)),
      length_scale(lengthScale(geometry)), matter(system), forces(system) {
  using namespace SimTK;
  const kinematics::Transform X_BC_home = kinematics::transformFromPose(geometry.homePose());
  // Platform on a Free mobilizer whose zero is the home pose.
  platform = MobilizedBody::Free(matter.Ground(), toTransform(X_BC_home), Body::Rigid(platformBody(c, o.payload)),
                                 Transform());
  for (std::size_t leg = 0; leg < 6; ++leg) {
    const int i = int(leg);
    const Transform X_BHb(toRotation(geometry.R_BHb(i)), toVec3(geometry.p_BoBi_B(i)));
    const double L0 = geometry.homeLength(i);
    housings[leg] = MobilizedBody::Free(matter.Ground(), X_BHb,
                                      Body::Rigid(cylinder(c.leg_bodies.housing_mass, kHousingCom, kHousingRadius, kHousingLength)),
                                      Transform());
    screws[leg] = MobilizedBody::Pin(housings[leg], Transform(),
                                   Body::Rigid(cylinder(c.leg_bodies.screw_mass, 0.5 * L0, kScrewRadius, kScrewLength)),
                                   Transform());
    const double actuator_stiffness = c.legActuatorStiffness(i);
    const bool compliant_actuator = std::isfinite(actuator_stiffness);
    const double nut_mass = compliant_actuator ? 0.5 * c.leg_bodies.nut_mass : c.leg_bodies.nut_mass;
    // A leg whose home zero is off (actuator.length_offset_mm) is longer by it at every command.
    nuts[leg] = MobilizedBody::Screw(screws[leg], Transform(Vec3(0, 0, L0 + c.legLengthOffset(i))),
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
    auto* base = new HingeForce(c.baseHinge(i), matter.Ground(), X_BHb, housings[leg], Transform());
    Force::Custom(forces, base);  // the force subsystem owns the implementation
    base_hinges[leg] = base;
    // The nut's frame N at home has the housing's orientation (its origin is L0 up the leg); the
    // platform hinge frame M on the nut is turned (R_NM) so that it coincides with the platform's
    // hinge frame at home (no preload).
    const ::Eigen::Matrix3d R_NM = geometry.R_BHb(i).transpose() * X_BC_home.R_BP * geometry.R_PHp(i);
    // The geometry's platform frame is the pivot frame C (HexapodConfig::geometry), the platform
    // body's frame: its p_PoAi_P is p_CoAi_C.
    const ::Eigen::Vector3d p_CoAi_C = geometry.p_PoAi_P(i);
    auto* top = new HingeForce(c.platformHinge(i), platform, Transform(toRotation(geometry.R_PHp(i)), toVec3(p_CoAi_C)),
                               upper[leg], Transform(toRotation(R_NM)));
    Force::Custom(forces, top);
    platform_hinges[leg] = top;
  }
  if (o.gravity) {
    // Elevation e about the hexapod's elevation axis (default B's y): zenith (π/2) puts gravity
    // along −z of B.
    const Vec3 g = o.gravity_magnitude * toVec3(c.gravityDirection(o.elevation));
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
    // The length offset is the leg's own; the command takes it back.
    const double active = (passive_spiral_correction ? leg.active_length : leg.delta_length) - impl_->config.legLengthOffset(i);
    angles[i] = -active / impl_->signed_pitch[std::size_t(i)];
  }
  return angles;
}

}  // namespace hexbench::sim
