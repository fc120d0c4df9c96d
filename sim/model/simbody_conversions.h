// Conversions between Eigen and SimTK types, for the model's own translation units. Includes
// Simbody: never include it from a header that Eigen-only code sees (docs/simbody-traps.md, trap 2).
#pragma once

#include <Simbody.h>

#include <Eigen/Core>

#include "kinematics/pose.h"

namespace hexbench::sim {

inline SimTK::Vec3 toVec3(const ::Eigen::Vector3d& v) { return SimTK::Vec3(v.x(), v.y(), v.z()); }

inline ::Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return ::Eigen::Vector3d(v[0], v[1], v[2]); }

inline SimTK::Rotation toRotation(const ::Eigen::Matrix3d& R) {
  SimTK::Mat33 m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R(r, c);
  return SimTK::Rotation(m, true);
}

inline ::Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
  ::Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m(r, c) = R.asMat33()(r, c);
  return m;
}

inline SimTK::Transform toTransform(const kinematics::Transform& X) {
  return SimTK::Transform(toRotation(X.R_BP), toVec3(X.p_BoPo_B));
}

/// The pose of a body's frame in Ground, as [x, y, z, α, β, γ] (eq. 4).
inline kinematics::Pose poseOf(const SimTK::MobilizedBody& body, const SimTK::State& state) {
  const SimTK::Transform& X_GB = body.getBodyTransform(state);
  kinematics::Transform X;
  X.R_BP = toEigen(X_GB.R());
  X.p_BoPo_B = toEigen(X_GB.p());
  return kinematics::poseFromTransform(X);
}

}  // namespace hexbench::sim
