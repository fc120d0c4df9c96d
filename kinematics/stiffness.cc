#include "kinematics/stiffness.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "kinematics/jacobian.h"

namespace hexbench::kinematics {
namespace {

// Block transform T with [δp_Q; δθ] = T·[δp_Po; δθ]: δp_Q = δp_Po + δθ × p_PoQ.
Matrix6d pointShift(const Eigen::Vector3d& p_PoQ_B) {
  Matrix6d T = Matrix6d::Identity();
  T.topRightCorner<3, 3>() = -skew(p_PoQ_B);
  return T;
}

}  // namespace

double legAxialStiffness(double hinge_axial, double actuator) {
  return legAxialStiffness(hinge_axial, hinge_axial, actuator);
}

double legAxialStiffness(double base_hinge_axial, double platform_hinge_axial, double actuator) {
  return 1.0 / (1.0 / base_hinge_axial + 1.0 / platform_hinge_axial + 1.0 / actuator);
}

Matrix6d stiffnessMatrix(const HexapodGeometry& geometry, const Pose& pose, const Vector6d& k_leg) {
  const Matrix6d J = twistJacobian(geometry, pose);
  return J.transpose() * k_leg.asDiagonal() * J;
}

Matrix6d complianceAt(const Matrix6d& K_Po, const Eigen::Vector3d& p_PoQ_B) {
  // A wrench [F; M_Q] at Q acts at Po as [F; M_Q + p_PoQ × F] = Tᵀ·[F; M_Q], so C_Q = T·C_Po·Tᵀ.
  const Matrix6d T = pointShift(p_PoQ_B);
  const Matrix6d C_Po = K_Po.ldlt().solve(Matrix6d::Identity());
  return T * C_Po * T.transpose();
}

StiffnessSummary stiffnessAt(const HexapodGeometry& geometry, const Pose& pose,
                             const Vector6d& k_leg, const Eigen::Vector3d& p_PoQ_B) {
  const Matrix6d K_Po = stiffnessMatrix(geometry, pose, k_leg);
  StiffnessSummary s;
  s.compliance = complianceAt(K_Po, p_PoQ_B);
  s.lateral_x = 1.0 / s.compliance(0, 0);
  s.lateral_y = 1.0 / s.compliance(1, 1);
  s.vertical = 1.0 / s.compliance(2, 2);
  // K_Q = T⁻ᵀ·K_Po·T⁻¹ and T⁻¹ = pointShift(−p_PoQ).
  const Matrix6d T_inv = pointShift(-p_PoQ_B);
  const Matrix6d K_Q = T_inv.transpose() * K_Po * T_inv;
  s.lateral_x_rotation_held = K_Q(0, 0);
  s.lateral_y_rotation_held = K_Q(1, 1);
  s.vertical_rotation_held = K_Q(2, 2);
  return s;
}

}  // namespace hexbench::kinematics
