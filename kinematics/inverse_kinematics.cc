#include "kinematics/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace hexbench::kinematics {
namespace {

double wrapToPi(double angle) {
  return std::remainder(angle, 2.0 * units::kPi);
}

HingeBending bendingFromDirection(const Eigen::Vector3d& u_H) {
  // u_H = Rx(a)·Ry(b)·z = (sin b, −sin a·cos b, cos a·cos b)
  HingeBending h;
  h.about_first_axis = std::atan2(-u_H.y(), u_H.z());
  h.about_second_axis = std::asin(std::clamp(u_H.x(), -1.0, 1.0));
  h.total = std::atan2(std::hypot(u_H.x(), u_H.y()), u_H.z());
  return h;
}

}  // namespace

Vector6d legLengths(const HexapodGeometry& geometry, const Pose& pose) {
  const Transform X_BP = transformFromPose(pose);
  Vector6d lengths;
  for (int i = 0; i < kNumLegs; ++i) {
    // eqs. 3 and 5
    lengths[i] = (X_BP.p_BoPo_B + X_BP.R_BP * geometry.p_PoAi_P(i) - geometry.p_BoBi_B(i)).norm();
  }
  return lengths;
}

double passiveLength(const ActuatorParameters& actuator, double passive_rotation) {
  // eq. 13: δL2 = (−1)^n·Δθ/(2π)·P. Δθ turns the screw relative to the nut about l_i; the nut
  // then turns by −Δθ relative to the screw, which for a right-hand thread (right-hand rule
  // about l_i, see ScrewHand) moves it by −P·Δθ/2π. So n = 1 for a right-hand thread and n = 2
  // for a left-hand one. The paper states the opposite assignment; with eq. 12's sign
  // convention it would move a right-hand nut the wrong way; the independent universal-joint
  // construction in tests/kinematics/inverse_kinematics_test.cc checks the assignment used here.
  return -signedPitch(actuator) * passive_rotation;
}

InverseKinematics solveInverseKinematics(const HexapodGeometry& geometry, const Pose& pose) {
  const Transform X_BP = transformFromPose(pose);
  InverseKinematics ik;
  for (int i = 0; i < kNumLegs; ++i) {
    LegState& leg = ik.legs[static_cast<std::size_t>(i)];
    leg.l_B = X_BP.p_BoPo_B + X_BP.R_BP * geometry.p_PoAi_P(i) - geometry.p_BoBi_B(i);  // eq. 3
    leg.length = leg.l_B.norm();                                                       // eq. 5
    leg.delta_length = leg.length - geometry.homeLength(i);
    const Eigen::Vector3d u = leg.l_B / leg.length;
    const Eigen::Vector3d j_B = X_BP.R_BP * geometry.j_P(i);  // eq. 7
    // eqs. 8–9 scale by 1/|l_i|, which leaves k_i and m_i slightly shorter than unit once the
    // leg leaves the plane normal to the axis; eq. 10's arccos of their dot product then mixes
    // that shortening into the angle. Only directions matter, so neither vector is normalised
    // here and the angle is taken with atan2, which is also exact near θ = 0 where arccos is not.
    const Eigen::Vector3d k = j_B.cross(u);               // eq. 8
    const Eigen::Vector3d m = geometry.n_B(i).cross(u);   // eq. 9
    // eqs. 10 and 12: θ_i with the sign of (k_i × m_i)·l_i; n_i was normalised by eq. 11 when
    // the geometry was built. Subtracting the signed home angle equals eq. 12's
    // (θ_i − θ_i0)·sign while the sign does not change, and stays correct when it does.
    const double theta = std::atan2(k.cross(m).dot(u), k.dot(m));
    leg.passive_rotation = wrapToPi(theta - geometry.homeTwist(i));
    leg.passive_length = passiveLength(geometry.actuator(i), leg.passive_rotation);  // eq. 13
    leg.active_length = leg.delta_length - leg.passive_length;                     // eq. 6
  }
  return ik;
}

std::array<LegHingeAngles, kNumLegs> hingeAngles(const HexapodGeometry& geometry, const Pose& pose) {
  const Transform X_BP = transformFromPose(pose);
  std::array<LegHingeAngles, kNumLegs> angles;
  for (int i = 0; i < kNumLegs; ++i) {
    const Eigen::Vector3d l_B =
        X_BP.p_BoPo_B + X_BP.R_BP * geometry.p_PoAi_P(i) - geometry.p_BoBi_B(i);  // eq. 3
    const Eigen::Vector3d u_B = l_B.normalized();
    auto& a = angles[static_cast<std::size_t>(i)];
    a.base = bendingFromDirection(geometry.R_BHb(i).transpose() * u_B);
    a.platform = bendingFromDirection(geometry.R_PHp(i).transpose() * (X_BP.R_BP.transpose() * u_B));
  }
  return angles;
}

}  // namespace hexbench::kinematics
