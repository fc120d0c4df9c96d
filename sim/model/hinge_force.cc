#include "sim/model/hinge_force.h"

#include <Eigen/LU>
#include <cmath>

#include "sim/model/simbody_conversions.h"

namespace hexbench::sim {

HingeForce::HingeForce(const hinge::HingeModel& model, const SimTK::MobilizedBody& body_1, const SimTK::Transform& X_B1F,
                       const SimTK::MobilizedBody& body_2, const SimTK::Transform& X_B2M)
    : model_(model),
      drifts_(model.parameters().pivot.along != 0.0 || model.parameters().pivot.across != 0.0),
      body_1_(body_1),
      body_2_(body_2),
      X_B1F_(X_B1F),
      X_B2M_(X_B2M) {}

::Eigen::Matrix3d bodyXyzRateMatrix(double theta_x, double theta_y) {
  const double s1 = std::sin(theta_x), c1 = std::cos(theta_x), s2 = std::sin(theta_y), c2 = std::cos(theta_y);
  ::Eigen::Matrix3d E;
  E << 1.0, 0.0, s2,
       0.0, c1, -s1 * c2,
       0.0, s1, c1 * c2;
  return E;
}

SimTK::Transform HingeForce::X_FM(const SimTK::State& state) const {
  return ~(body_1_.getBodyTransform(state) * X_B1F_) * (body_2_.getBodyTransform(state) * X_B2M_);
}

hinge::Vector6d HingeForce::coordinates(const SimTK::State& state) const {
  const SimTK::Transform X = X_FM(state);
  const SimTK::Vec3 angles = X.R().convertRotationToBodyFixedXYZ();
  hinge::Vector6d q;
  q << angles[0], angles[1], angles[2], X.p()[0], X.p()[1], X.p()[2];
  return q;
}

hinge::Vector6d HingeForce::elastic(const hinge::Vector6d& q) const {
  if (!drifts_) return q;
  hinge::Vector6d d = q;
  d.tail<3>() -= hinge::pivotPosition(model_.parameters().pivot, q[hinge::kBendX], q[hinge::kBendY]);
  return d;
}

hinge::Vector6d HingeForce::deformation(const SimTK::State& state) const { return elastic(coordinates(state)); }

hinge::Vector6d HingeForce::generalizedForce(const hinge::Vector6d& q) const {
  hinge::Vector6d tau = model_.evaluate(elastic(q)).force;
  if (drifts_) {
    // G = ∂d/∂q = [I 0; −C I] with C = ∂c/∂θ (no torsion column), so Gᵀ·f adds −Cᵀ·f_trans.
    const ::Eigen::Matrix<double, 3, 2> C =
        hinge::pivotJacobian(model_.parameters().pivot, q[hinge::kBendX], q[hinge::kBendY]);
    tau.head<2>() -= C.transpose() * tau.tail<3>();
  }
  return tau;
}

void HingeForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                           SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const SimTK::Transform X_GF = body_1_.getBodyTransform(state) * X_B1F_;
  const hinge::Vector6d q = coordinates(state);
  const hinge::Vector6d tau = generalizedForce(q);
  const SimTK::Vec3 p_FoMo_F(q[3], q[4], q[5]);
  const ::Eigen::Vector3d moment_F = bodyXyzRateMatrix(q[0], q[1]).transpose().lu().solve(tau.head<3>());
  const SimTK::Vec3 moment_G = X_GF.R() * toVec3(moment_F);
  const SimTK::Vec3 force_G = X_GF.R() * toVec3(tau.tail<3>());
  body_2_.applyForceToBodyPoint(state, X_B2M_.p(), force_G, body_forces);
  body_2_.applyBodyTorque(state, moment_G, body_forces);
  body_1_.applyForceToBodyPoint(state, X_B1F_ * p_FoMo_F, -force_G, body_forces);
  body_1_.applyBodyTorque(state, -moment_G, body_forces);
}

SimTK::Real HingeForce::calcPotentialEnergy(const SimTK::State& state) const {
  return model_.potentialEnergy(deformation(state));
}

}  // namespace hexbench::sim
