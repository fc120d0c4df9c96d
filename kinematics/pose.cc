#include "kinematics/pose.h"

#include <cmath>

namespace hexbench::kinematics {

Eigen::Matrix3d rotationFromAngles(double alpha, double beta, double gamma) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  Eigen::Matrix3d R;
  // eq. 4
  R << cg * cb, cg * sa * sb - sg * ca, ca * sb * cg + sa * sg,
       sg * cb, sa * sb * sg + ca * cg, sg * sb * ca - cg * sa,
       -sb,     cb * sa,                cb * ca;
  return R;
}

Transform transformFromPose(const Pose& pose) {
  Transform X;
  X.p_BoPo_B = pose.head<3>();
  X.R_BP = rotationFromAngles(pose[3], pose[4], pose[5]);
  return X;
}

Pose poseFromTransform(const Transform& X_BP) {
  const Eigen::Matrix3d& R = X_BP.R_BP;
  Pose pose;
  pose.head<3>() = X_BP.p_BoPo_B;
  // From eq. 4: R(2,0) = −sβ, R(2,1) = cβ·sα, R(2,2) = cβ·cα, R(1,0) = sγ·cβ, R(0,0) = cγ·cβ.
  const double cb = std::hypot(R(0, 0), R(1, 0));
  pose[4] = std::atan2(-R(2, 0), cb);
  if (cb > 1e-12) {
    pose[3] = std::atan2(R(2, 1), R(2, 2));
    pose[5] = std::atan2(R(1, 0), R(0, 0));
  } else {
    // Gimbal lock: only α ∓ γ is defined; put it all into γ.
    pose[3] = 0.0;
    pose[5] = std::atan2(-R(0, 1), R(1, 1));
  }
  return pose;
}

Eigen::Matrix3d angularVelocityMap(double /*alpha*/, double beta, double gamma) {
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  Eigen::Matrix3d E;
  E << cg * cb, -sg, 0.0,
       sg * cb,  cg, 0.0,
       -sb,     0.0, 1.0;
  return E;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(),
       v.z(), 0.0, -v.x(),
       -v.y(), v.x(), 0.0;
  return S;
}

Vector6d poseError(const Pose& actual, const Pose& desired) {
  Vector6d e;
  e.head<3>() = actual.head<3>() - desired.head<3>();
  const Eigen::Matrix3d R_error = rotationFromAngles(actual[3], actual[4], actual[5]) *
                                  rotationFromAngles(desired[3], desired[4], desired[5]).transpose();
  const Eigen::AngleAxisd rotation(R_error);
  e.tail<3>() = rotation.angle() * rotation.axis();
  return e;
}

}  // namespace hexbench::kinematics
