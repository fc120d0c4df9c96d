// Where the hinge rotates about, and the check point F of the paper's Fig. 5.
//
// The paper puts the rotation centre (the Hooke joint's shaft) at the hinge's geometric centre
// O and checks it with a point F on the hinge axis, OF = 64.1 mm, under rotations about the two
// bending axes (section 3, Figs. 3b and 5). A real notch hinge's centre of rotation moves a
// little as it bends; PivotDrift models that shift as linear in the bending angle:
//   c(θx, θy) = along·|θ|·z + across·(θy·x − θx·y),   |θ| = √(θx² + θy²),
// i.e. `along` moves the centre along the leg and `across` toward the side the leg tilts to.
// Both zero is the paper's ideal pivot. Frame and angles as in hinge_stiffness.h.
#pragma once

#include <Eigen/Core>

#include "common/paper.h"
#include "common/units.h"

namespace hexbench::hinge {

/// OF of the paper, m.
inline constexpr double kCheckPointDistance = paper::kCheckPointDistance.value * units::kMm;

struct PivotDrift {
  double along = 0.0;   // m/rad
  double across = 0.0;  // m/rad
};

/// Rotation of the hinge's moving side: Rx(θx)·Ry(θy), the Hooke joint of hinge_stiffness.h.
Eigen::Matrix3d hingeRotation(double bend_x, double bend_y);

/// Centre of rotation c(θx, θy) in H.
Eigen::Vector3d pivotPosition(const PivotDrift& drift, double bend_x, double bend_y);

/// ∂c/∂(θx, θy): the columns are the centre's motion per radian of each bending angle. At
/// θ = 0, where |θ| has no derivative, the along-the-leg part is taken as zero (its one-sided
/// derivatives are ±along).
Eigen::Matrix<double, 3, 2> pivotJacobian(const PivotDrift& drift, double bend_x, double bend_y);

/// Position in H of a point that sits at `p_OF_H` when the hinge is straight, after bending
/// (θx, θy) about the drifting pivot: c + R·p_OF.
Eigen::Vector3d checkPointPosition(const PivotDrift& drift, double bend_x, double bend_y,
                                   const Eigen::Vector3d& p_OF_H = Eigen::Vector3d(0, 0, kCheckPointDistance));

}  // namespace hexbench::hinge
