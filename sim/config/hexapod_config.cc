#include "sim/config/hexapod_config.h"

#include <limits>

#include <algorithm>
#include <cmath>

#include "common/text.h"

namespace hexbench::sim {

kinematics::ExplicitParameters HexapodConfig::coordinates() const {
  kinematics::ExplicitParameters e;
  if (!joints) {
    e = kinematics::symmetricCoordinates(symmetric);
  } else {
    const JointCoordinates& j = *joints;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : j.platform) origin += p / double(kinematics::kNumLegs);
    if (j.platform_origin) origin = *j.platform_origin;
    e.home_pose << origin, 0.0, 0.0, 0.0;  // P's axes are B's at home
    std::vector<kinematics::GeometryProblem> problems;
    for (std::size_t i = 0; i < j.base.size(); ++i) {
      e.p_BoBi_B[i] = j.base[i];
      e.p_PoAi_P[i] = j.platform[i] - origin;
      const Eigen::Vector3d leg = j.platform[i] - j.base[i];
      const std::optional<Eigen::Vector3d> axis = kinematics::horizontalHingeAxis(leg);
      if (!axis && (!j.base_axes || !j.platform_axes))
        problems.push_back({j.base_axes ? kinematics::GeometryProblem::Part::kPlatformAxis
                                        : kinematics::GeometryProblem::Part::kBaseAxis,
                            kinematics::GeometryProblem::Check::kVerticalLeg, int(i) + 1,
                            std::numeric_limits<double>::quiet_NaN(),
                            "leg " + std::to_string(i + 1) +
                                " is vertical at home, so the default hinge axes (horizontal, perpendicular to the leg) "
                                "are not defined: give base_axes and platform_axes"});
      const Eigen::Vector3d fallback = axis.value_or(Eigen::Vector3d::UnitX());
      e.n_B[i] = j.base_axes ? (*j.base_axes)[i] : fallback;
      e.j_P[i] = j.platform_axes ? (*j.platform_axes)[i] : fallback;
    }
    if (!problems.empty()) throw kinematics::InvalidGeometry(problems);
  }
  // The pivot frame C: P moved to the pivot, axes unchanged (R_BP at home is the identity in
  // both forms, so the pivot's offset in B at home is the pivot itself).
  e.home_pose.head<3>() += pivot;
  for (Eigen::Vector3d& p : e.p_PoAi_P) p -= pivot;
  return e;
}

kinematics::ActuatorParameters HexapodConfig::legActuator(int leg) const {
  const LegOverrides& own = legs[std::size_t(leg)];
  kinematics::ActuatorParameters a = actuator;
  a.screw_lead = own.screw_lead.value_or(a.screw_lead);
  a.screw_hand = own.screw_hand.value_or(a.screw_hand);
  a.stroke_min = own.stroke_min.value_or(a.stroke_min);
  a.stroke_max = own.stroke_max.value_or(a.stroke_max);
  // The kinematic limits are the hinges' stops.
  a.hinge_angle_limit = baseHinge(leg).parameters().stop.limit();
  a.platform_hinge_angle_limit = platformHinge(leg).parameters().stop.limit();
  return a;
}

namespace {

bool sameDrive(const DriveTrainParameters& a, const DriveTrainParameters& b) {
  return a.pitch == b.pitch && a.harmonic_ratio == b.harmonic_ratio && a.encoder_counts_per_rev == b.encoder_counts_per_rev &&
         a.dead_band_counts == b.dead_band_counts && a.transmission_error == b.transmission_error &&
         a.lost_motion == b.lost_motion && a.smallest_step == b.smallest_step &&
         a.lead_error_periodic == b.lead_error_periodic && a.lead_error_cumulative == b.lead_error_cumulative &&
         a.thermal_expansion == b.thermal_expansion && a.servo_stiffness == b.servo_stiffness &&
         a.rotor_inertia == b.rotor_inertia;
}

bool sameHinge(const hinge::HingeModel& a, const hinge::HingeModel& b) {
  const hinge::HingeModelParameters &p = a.parameters(), &q = b.parameters();
  const hinge::StressParameters &s = p.stress.parameters(), &t = q.stress.parameters();
  return p.stiffness.matrix() == q.stiffness.matrix() && a.dampingMatrix() == b.dampingMatrix() &&
         p.stop.limit() == q.stop.limit() && p.stop.stopStiffness() == q.stop.stopStiffness() &&
         s.anchor_angle == t.anchor_angle && s.anchor_stress == t.anchor_stress &&
         s.anchor_youngs_modulus == t.anchor_youngs_modulus && s.throat_area == t.throat_area &&
         s.torsion_section_modulus == t.torsion_section_modulus && p.material.name == q.material.name &&
         p.pivot.along == q.pivot.along && p.pivot.across == q.pivot.across;
}

}  // namespace

bool HexapodConfig::legDiffers(int leg) const {
  const kinematics::ActuatorParameters a = legActuator(leg);
  return a.screw_lead != actuator.screw_lead || a.screw_hand != actuator.screw_hand || a.stroke_min != actuator.stroke_min ||
         a.stroke_max != actuator.stroke_max || legActuatorStiffness(leg) != actuator_stiffness ||
         legLengthOffset(leg) != length_offset ||
         !sameDrive(legDrive(leg), drive) || !sameHinge(baseHinge(leg), hinge) || !sameHinge(platformHinge(leg), sharedPlatformHinge());
}

bool HexapodConfig::legsDiffer() const {
  for (int i = 0; i < kinematics::kNumLegs; ++i)
    if (legDiffers(i)) return true;
  return false;
}

kinematics::HexapodGeometry HexapodConfig::geometry() const {
  kinematics::LegActuators a;
  for (int i = 0; i < kinematics::kNumLegs; ++i) a[std::size_t(i)] = legActuator(i);
  return kinematics::HexapodGeometry::fromCoordinates(coordinates(), a);
}

kinematics::Vector6d HexapodConfig::legAxialStiffness() const {
  const auto axial = [](const hinge::HingeModel& h) { return h.parameters().stiffness(hinge::kAxial, hinge::kAxial); };
  kinematics::Vector6d k;
  for (int i = 0; i < kinematics::kNumLegs; ++i)
    k[i] = kinematics::legAxialStiffness(axial(baseHinge(i)), axial(platformHinge(i)), legActuatorStiffness(i));
  return k;
}

Eigen::Vector3d HexapodConfig::gravityDirection(double elevation) const {
  const Eigen::Vector3d horizon = elevation_axis.cross(Eigen::Vector3d::UnitZ());  // x for the axis y
  return -(std::cos(elevation) * horizon + std::sin(elevation) * Eigen::Vector3d::UnitZ());
}

std::string HexapodConfig::payloadLabel() const { return formatNumber(payload.mass / 1000.0, 4) + " t payload"; }

RigidBodyConfig HexapodConfig::inPivotFrame(const RigidBodyConfig& body) const {
  RigidBodyConfig moved = body;
  moved.center_of_mass -= pivot;
  return moved;
}

}  // namespace hexbench::sim
