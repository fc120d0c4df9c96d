// One flexure hinge as a Simbody force element: Force::LinearBushing's coordinates with the
// hinge model's law (hinge_model/hinge_model.h): the full 6×6 stiffness, the mechanical stop and
// the drift of the rotation centre.
//
// Frames: F is fixed on body 1 (x along the hinge's first bending axis, z along the leg), M on
// body 2, coincident with F when the hinge is undeformed. Coordinates, as LinearBushing's,
// rotations first: q = [θx, θy, θz, px, py, pz] with θ the body-fixed x-y-z angles of M in F
// (θx, θy the bends about the two hinge axes, θz the torsion) and p the position of Mo from Fo
// in F. With the third angle zero the first two are exactly the Hooke joint of the paper.
//
// Pivot drift (hinge_model/pivot.h) moves the rotation centre to c(θx, θy) in F, so the elastic
// deformation is d = [θ, p − c(θx, θy)]. Energy U = hinge.potentialEnergy(d) (stop included);
// the generalized force is τ = −∂U/∂q = Gᵀ·f(d), G = ∂d/∂q, f the hinge's restoring force. It
// is applied as the moment E⁻ᵀ·τ_rot on M (E maps the angle rates to the angular velocity of M in
// F, expressed in F) and the force τ_trans at Mo, both in F, and their opposites on body 1 at the
// same point. With no stop engaged, no drift and a diagonal K this is LinearBushing's law.
//
// Valid away from the Euler singularity θy = ±90° (the stop keeps the bends below a few degrees).
// Cost: one 6×6 product and one 3×3 solve per evaluation. Like every Simbody force, it belongs
// to one System; it keeps no state of its own.
#pragma once

#include <Simbody.h>

#include "hinge_model/hinge_model.h"

namespace hexbench::sim {

class HingeForce : public SimTK::Force::Custom::Implementation {
 public:
  HingeForce(const hinge::HingeModel& model, const SimTK::MobilizedBody& body_1, const SimTK::Transform& X_B1F,
             const SimTK::MobilizedBody& body_2, const SimTK::Transform& X_B2M);

  /// The bushing coordinates q of M in F.
  hinge::Vector6d coordinates(const SimTK::State& state) const;
  /// The elastic deformation d: q with the drifted rotation centre taken out of the translation.
  hinge::Vector6d deformation(const SimTK::State& state) const;
  /// The hinge model's response (force, stop, stress) at the current deformation.
  hinge::HingeResponse response(const SimTK::State& state) const { return model_.evaluate(deformation(state)); }
  /// τ = −∂U/∂q at q (the generalized force conjugate to the bushing coordinates).
  hinge::Vector6d generalizedForce(const hinge::Vector6d& q) const;

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces, SimTK::Vector& mobility_forces) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

  const hinge::HingeModel& model() const { return model_; }

 private:
  SimTK::Transform X_FM(const SimTK::State& state) const;
  hinge::Vector6d elastic(const hinge::Vector6d& q) const;

  hinge::HingeModel model_;
  bool drifts_;
  SimTK::MobilizedBody body_1_, body_2_;
  SimTK::Transform X_B1F_, X_B2M_;
};

/// The matrix E of the body-fixed x-y-z angles (θx, θy): ω_FM in F = E·θ̇.
::Eigen::Matrix3d bodyXyzRateMatrix(double theta_x, double theta_y);

}  // namespace hexbench::sim
