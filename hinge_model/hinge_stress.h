// Stress in the hinge and its safety factor (eq. 2).
//
// Anchored to the paper's FEA point: 574 MPa von Mises at 2.5° of bending (section 3, Fig. 4),
// for 17-4 PH. The model scales linearly from it, as linear elasticity allows for small angles:
//  - bending stress at the throat of the notch that carries the bending, σ_b = σ_FEA·|θ|/θ_FEA,
//    times E/E_FEA when the same geometry is made of another material;
//  - axial stress σ_a = F/A over the throat section A;
//  - torsional shear τ = T/W_t with the throat's torsion section modulus W_t.
// The two bending axes are carried by two notches at different places, so each notch is
// checked on its own with the axial and torsional loads that both carry:
// σ_vm = max over notches of √((σ_b + σ_a)² + 3τ²). Bending and shear peaks are taken to
// coincide, which is conservative.
#pragma once

#include "common/paper.h"
#include "hinge_model/material.h"

namespace hexbench::hinge {

/// The safety factor the paper requires at the stop.
inline constexpr double kRequiredSafetyFactor = paper::kRequiredSafetyFactor.value;

struct StressParameters {
  double anchor_angle = 0.0;         // rad, FEA bending angle (2.5°)
  double anchor_stress = 0.0;        // Pa, FEA von Mises stress at that angle (574 MPa)
  double anchor_youngs_modulus = 0.0;  // Pa, modulus of the material the FEA used
  double throat_area = 0.0;          // m², for the axial stress
  double torsion_section_modulus = 0.0;  // m³, for the torsional shear
};

class StressModel {
 public:
  /// Throws InvalidHinge for non-positive or non-finite parameters.
  explicit StressModel(const StressParameters& parameters);

  /// von Mises stress (Pa) for bending angles θx, θy (rad), torque T (N·m) and axial force F
  /// (N, tension positive) in a hinge of the given material.
  double vonMises(double bend_x, double bend_y, double torque, double axial_force,
                  const Material& material) const;
  /// Safety factor against yield, eq. 2: σ_yield / σ_max (infinite for zero stress).
  static double safetyFactor(double von_mises, const Material& material);

  const StressParameters& parameters() const { return p_; }

 private:
  StressParameters p_;
};

}  // namespace hexbench::hinge
