#include "sim/config/hexapod_config.h"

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
    std::vector<std::string> problems;
    for (std::size_t i = 0; i < j.base.size(); ++i) {
      e.p_BoBi_B[i] = j.base[i];
      e.p_PoAi_P[i] = j.platform[i] - origin;
      const Eigen::Vector3d leg = j.platform[i] - j.base[i];
      const std::optional<Eigen::Vector3d> axis = kinematics::horizontalHingeAxis(leg);
      if (!axis && (!j.base_axes || !j.platform_axes))
        problems.push_back("leg " + std::to_string(i + 1) +
                           " is vertical at home, so the default hinge axes (horizontal, perpendicular to the leg) "
                           "are not defined: give base_axes and platform_axes");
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

kinematics::HexapodGeometry HexapodConfig::geometry() const {
  kinematics::ActuatorParameters a = actuator;
  a.hinge_angle_limit = hinge.parameters().stop.limit();  // the kinematic limit is the hinge's stop
  return kinematics::HexapodGeometry::fromCoordinates(coordinates(), a);
}

bool HexapodConfig::isDefaultHexapod() const {
  using units::kDeg;
  using units::kMm;
  const auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
  const hinge::Matrix6d& k = hinge.parameters().stiffness.matrix();
  // DESIGN.md's reference layout (Table 2 of the paper is not available).
  return !joints && pivot.isZero() && same(symmetric.base_radius, 550 * kMm) && same(symmetric.platform_radius, 400 * kMm) &&
         same(symmetric.base_pair_separation, 20 * kDeg) && same(symmetric.platform_pair_separation, 20 * kDeg) &&
         same(symmetric.height, 541.3 * kMm) && symmetric.azimuth_offset == 0.0 &&
         same(actuator.screw_lead, paper::kScrewLead.value * kMm) &&
         same(k(hinge::kAxial, hinge::kAxial), paper::kHingeAxialStiffness.value) &&
         same(k(hinge::kBendX, hinge::kBendX), paper::kHingeBendingStiffness.value) &&
         same(payload.mass, paper::kPayloadMass.value * 1000.0) &&
         !std::isfinite(actuator_stiffness) &&
         std::none_of(leg_actuator_stiffness.begin(), leg_actuator_stiffness.end(),
                      [](const std::optional<double>& own) { return own.has_value(); });
}

kinematics::Vector6d HexapodConfig::legAxialStiffness() const {
  const double hinge_axial = hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial);
  kinematics::Vector6d k;
  for (int i = 0; i < kinematics::kNumLegs; ++i)
    k[i] = kinematics::legAxialStiffness(hinge_axial, legActuatorStiffness(i));
  return k;
}

std::string HexapodConfig::payloadLabel() const { return formatNumber(payload.mass / 1000.0, 4) + " t payload"; }

RigidBodyConfig HexapodConfig::inPivotFrame(const RigidBodyConfig& body) const {
  RigidBodyConfig moved = body;
  moved.center_of_mass -= pivot;
  return moved;
}

}  // namespace hexbench::sim
