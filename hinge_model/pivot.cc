// Tests: tests/hinge_model/hinge_model_test.cc (Pivot) and tests/sim/model/hinge_force_test.cc.
#include "hinge_model/pivot.h"

#include <Eigen/Geometry>
#include <cmath>

namespace hexbench::hinge {

Eigen::Matrix3d hingeRotation(double bend_x, double bend_y) {
  return (Eigen::AngleAxisd(bend_x, Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(bend_y, Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

Eigen::Vector3d pivotPosition(const PivotDrift& drift, double bend_x, double bend_y) {
  const double magnitude = std::hypot(bend_x, bend_y);
  return Eigen::Vector3d(drift.across * bend_y, -drift.across * bend_x, drift.along * magnitude);
}

Eigen::Matrix<double, 3, 2> pivotJacobian(const PivotDrift& drift, double bend_x, double bend_y) {
  const double magnitude = std::hypot(bend_x, bend_y);
  Eigen::Matrix<double, 3, 2> J;
  J << 0.0, drift.across,
       -drift.across, 0.0,
       magnitude > 0.0 ? drift.along * bend_x / magnitude : 0.0, magnitude > 0.0 ? drift.along * bend_y / magnitude : 0.0;
  return J;
}

Eigen::Vector3d checkPointPosition(const PivotDrift& drift, double bend_x, double bend_y,
                                   const Eigen::Vector3d& p_OF_H) {
  return pivotPosition(drift, bend_x, bend_y) + hingeRotation(bend_x, bend_y) * p_OF_H;
}

}  // namespace hexbench::hinge
