// One flexure hinge, completely: stiffness, damping, the mechanical stop, stress and safety,
// material and pivot. This is what the compliant Simbody model evaluates at each hinge.
//
// Frame, coordinate order and sign law as in hinge_stiffness.h: for a deformation d the hinge
// returns the restoring generalized force f = −(K·d + stop moments) and its tangent
// ∂(−f)/∂d. Cost: a 6×6 matrix–vector product and two square roots.
#pragma once

#include "hinge_model/hinge_stiffness.h"
#include "hinge_model/hinge_stress.h"
#include "hinge_model/material.h"
#include "hinge_model/mechanical_stop.h"
#include "hinge_model/pivot.h"

namespace hexbench::hinge {

struct HingeResponse {
  Vector6d force = Vector6d::Zero();    // restoring moments (N·m) and forces (N), = −(K·d + stop)
  Matrix6d tangent = Matrix6d::Zero();  // ∂(−force)/∂d
  StopState stop_x, stop_y;             // the grooves of the two bending axes
  double von_mises = 0.0;               // Pa
  double safety_factor = 0.0;           // eq. 2
  bool meetsRequiredSafety() const { return safety_factor >= kRequiredSafetyFactor; }
  bool stopEngaged() const { return stop_x.engaged || stop_y.engaged; }
};

struct HingeModelParameters {
  HingeStiffness stiffness;
  HingeDamping damping;
  MechanicalStop stop;
  StressModel stress;
  Material material;
  PivotDrift pivot;
};

class HingeModel {
 public:
  explicit HingeModel(HingeModelParameters parameters) : p_(std::move(parameters)) {}

  /// The paper's hinge: axial 3.15e8 N/m and bending 1.17e3 N·m/rad (FEA), stop at 2.5°,
  /// 574 MPa at 2.5°, 17-4 PH; torsion, shear, stop stiffness, throat section and damping are
  /// the assumptions listed in hinge_model.cc.
  static HingeModel paperDefault();

  /// The same geometry in another material: stiffness, stop stiffness and bending stress at a
  /// given angle scale with the Young's modulus; loads-to-stress do not.
  HingeModel withMaterial(const Material& material) const;

  HingeResponse evaluate(const Vector6d& deformation) const;
  /// Elastic energy of the deformation, J: ½·dᵀ·K·d plus the stop's ½·k_stop·(|θ| − limit)²
  /// per engaged bending axis, so that evaluate().force = −∂U/∂d.
  double potentialEnergy(const Vector6d& deformation) const;
  Matrix6d dampingMatrix() const { return p_.damping.matrix(p_.stiffness); }
  /// Stress and safety factor at the stop, bending about one axis only, no other load.
  double vonMisesAtStop() const;

  const HingeModelParameters& parameters() const { return p_; }

 private:
  HingeModelParameters p_;
};

}  // namespace hexbench::hinge
