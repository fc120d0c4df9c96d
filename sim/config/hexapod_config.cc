#include "sim/config/hexapod_config.h"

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

RigidBodyConfig HexapodConfig::inPivotFrame(const RigidBodyConfig& body) const {
  RigidBodyConfig moved = body;
  moved.center_of_mass -= pivot;
  return moved;
}

}  // namespace hexbench::sim
