#include "sim/config/hexapod_config.h"

namespace hexbench::sim {

kinematics::HexapodGeometry HexapodConfig::geometry() const {
  kinematics::ActuatorParameters a = actuator;
  a.hinge_angle_limit = hinge.parameters().stop.limit();  // the kinematic limit is the hinge's stop
  return kinematics::HexapodGeometry::fromSymmetric(symmetric, a);
}

}  // namespace hexbench::sim
