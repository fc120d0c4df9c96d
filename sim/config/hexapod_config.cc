#include "sim/config/hexapod_config.h"

namespace hexbench::sim {

kinematics::HexapodGeometry HexapodConfig::geometry() const {
  return kinematics::HexapodGeometry::fromSymmetric(symmetric, actuator);
}

}  // namespace hexbench::sim
