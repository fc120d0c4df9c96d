// Platform poses and the paper's rotation convention.
//
// A pose is the 6-vector [x, y, z, α, β, γ] of the platform frame P in the base frame B:
// p_BoPo_B = [x, y, z] in metres and α, β, γ in radians, rotations about the FIXED x, y and z
// axes of B applied in that order, so that R_BP = Rz(γ)·Ry(β)·Rx(α) (eq. 4).
// Note for data exchange: some hexapod tools (e.g. Rubin's hexapod code) use Rx·Ry·Rz; their
// angles are not interchangeable with ours beyond first order.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace hexbench::kinematics {

using Pose = Eigen::Matrix<double, 6, 1>;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// The names of the six pose coordinates, in order: translations along and rotations about the
/// fixed x, y, z axes of B.
inline constexpr std::array<const char*, 6> kPoseAxisNames{"x", "y", "z", "alpha", "beta", "gamma"};
/// The same coordinates as the rows of a stiffness matrix: x, y, z, then rx, ry, rz.
inline constexpr std::array<const char*, 6> kTwistAxisNames{"x", "y", "z", "rx", "ry", "rz"};

/// Rigid transform X_BP: rotation R_BP and translation p_BoPo_B.
struct Transform {
  Eigen::Matrix3d R_BP = Eigen::Matrix3d::Identity();
  Eigen::Vector3d p_BoPo_B = Eigen::Vector3d::Zero();
};

/// R_BP = Rz(γ)·Ry(β)·Rx(α), written out term by term as eq. 4.
Eigen::Matrix3d rotationFromAngles(double alpha, double beta, double gamma);

/// The pose as a rigid transform (eqs. 3–4).
Transform transformFromPose(const Pose& pose);

/// The inverse of transformFromPose for |β| < 90°. R must be a rotation matrix; near β = ±90°
/// (gimbal lock of the convention) α and γ are not separable and α is returned as 0.
Pose poseFromTransform(const Transform& X_BP);

/// E(α, β, γ) with ω_BP_B = E·[α̇, β̇, γ̇]: the columns are Rz(γ)Ry(β)·x, Rz(γ)·y and z.
Eigen::Matrix3d angularVelocityMap(double alpha, double beta, double gamma);

/// Skew-symmetric matrix [v]× with [v]×·w = v × w.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);

/// The error of pose `actual` against `desired`, both parts in B: the translation actual −
/// desired and the rotation vector log(R_actual·R_desiredᵀ), i.e. the small rotation about B's
/// fixed x, y, z axes that takes the desired platform orientation to the actual one. Unlike a
/// difference of angle triples it does not depend on the angle convention.
Vector6d poseError(const Pose& actual, const Pose& desired);

}  // namespace hexbench::kinematics
