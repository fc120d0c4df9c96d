// Analytic stiffness of the hexapod with ideal (bending-free) hinges: K = J_tᵀ·diag(k_leg)·J_t.
//
// Each leg is a two-force member whose axial stiffness is its two hinges in series with the
// actuator. K maps a small displacement [δp_Po; δθ] of the platform (in B) to the restoring
// wrench [F; M_Po] (in B, moment about Po). Bending and torsion stiffness of the hinges are
// left out; they add a little stiffness that only the compliant model (sim/) includes.
#pragma once

#include <limits>

#include "kinematics/geometry.h"

namespace hexbench::kinematics {

/// Two hinges of axial stiffness `hinge_axial` (N/m) in series with an actuator of stiffness
/// `actuator` (N/m; infinity for a rigid actuator): 1/k = 2/k_h + 1/k_a.
double legAxialStiffness(double hinge_axial,
                         double actuator = std::numeric_limits<double>::infinity());
/// A base and a platform hinge that differ, in series with the actuator: 1/k = 1/k_b + 1/k_p + 1/k_a.
double legAxialStiffness(double base_hinge_axial, double platform_hinge_axial, double actuator);

/// K = J_tᵀ·diag(k_leg)·J_t at `pose`, about Po, in B.
Matrix6d stiffnessMatrix(const HexapodGeometry& geometry, const Pose& pose, const Vector6d& k_leg);

/// Compliance at a point Q of the platform, p_PoQ_B from Po in B: C_Q maps a wrench applied at
/// Q, [F; M_Q], to the displacement of Q and the rotation, [δp_Q; δθ]. K must be invertible.
Matrix6d complianceAt(const Matrix6d& K_Po, const Eigen::Vector3d& p_PoQ_B);

struct StiffnessSummary {
  /// Force over displacement at Q along x, y and z with the platform free to rotate
  /// (1 / C_Q(k,k)), N/m: what a push test at Q measures.
  double lateral_x = 0.0;
  double lateral_y = 0.0;
  double vertical = 0.0;
  /// The same with the platform's rotation held (K_Q(k,k)), N/m.
  double lateral_x_rotation_held = 0.0;
  double lateral_y_rotation_held = 0.0;
  double vertical_rotation_held = 0.0;
  Matrix6d compliance = Matrix6d::Zero();  // C_Q
};

/// Stiffness figures at Q for the given leg stiffness.
StiffnessSummary stiffnessAt(const HexapodGeometry& geometry, const Pose& pose,
                             const Vector6d& k_leg, const Eigen::Vector3d& p_PoQ_B);

}  // namespace hexbench::kinematics
