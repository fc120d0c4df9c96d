// Designing a hinge from its geometry: two orthogonal circular notches in series along the leg.
//
// One circular notch: cut radius R, minimum (throat) thickness t, width b, length 2R along the
// leg; thickness h(x) = t + 2R − 2√(R² − x²) for |x| ≤ R. Its compliances at its centre are
// integrals over that profile, the first two as set up by Paros and Weisbord (1965), "How to
// design flexure hinges", Machine Design 37:151–156:
//   bending about the notch axis  θ/M = ∫ 12/(E·b·h³) dx            — Paros & Weisbord, closed form
//   axial                          δ/F = ∫ 1/(E·b·h) dx               — closed form (same family)
//   shear across the throat        δ/V = ∫ 12x²/(E·b·h³) + 1/(κ·G·b·h) dx
//                                  — the throat's S-bending under V at the centre, and Timoshenko
//                                    shear with Cowper's κ
//   torsion about the leg          Vlasov's non-uniform torsion (warping_torsion.h): Saint-Venant's
//                                  G·J(h, b) of a b×h rectangle (Roark) with the throat's warping
//                                  held by the blank beyond x = ±R
// and, about the axis the notch does not weaken, ∫ 12/(E·h·b³) dx and the matching shear.
// Measured against the FEA (single notch R 5 mm, b 10 mm, lands 5 mm; docs/physics.md, "The
// closed forms against the FEA"): bending within 5 % for t/R from 0.05 to 0.2 (9 % stiff at 0.4,
// 20 % at 0.8); shear with S-bending and torsion with warping restraint within 6 % from 0.05 to
// 0.8 (without them, 1.8–11 times too stiff and 1.3–14 times too compliant); axial 8–18 % stiff
// everywhere (the notch's sections do not stay plane; no correction is offered). The torsion's
// warping restraint is validated for b/R from 0.65 to 2 (within 6 %); for wide notches (b/R ≥ 20)
// it makes them 150 times stiffer than Saint-Venant's, which no FEA here has checked.
// The peak bending stress is the beam value at the throat, 6M/(b·t²); the FEA's stress
// concentration for these notches is 1.0–1.1.
//
// In the two-axis hinge the first notch bends about x and the second about y. The coupled 6×6
// at the hinge's centre (notchHingeCompliance) carries each notch's compliance from its own
// centre, d/2 either side, to O: bending at a notch is also a translation at O. The diagonal
// form (notchHingeStiffness) is the same with both notches at O (d = 0).
#pragma once

#include <functional>
#include <string>

#include "hinge_model/hinge_stiffness.h"
#include "hinge_model/hinge_stress.h"
#include "hinge_model/material.h"

namespace hexbench::hinge {

struct CircularNotch {
  double radius = 0.0;         // m, R
  double min_thickness = 0.0;  // m, t at the throat
  double width = 0.0;          // m, b, along the bending axis
};

/// Throws InvalidHinge for non-positive or non-finite dimensions.
void validate(const CircularNotch& notch);

/// Thickness h(x) of the notch at x ∈ [−R, R] from its centre.
double notchThickness(const CircularNotch& notch, double x);

/// ∫_{−R}^{R} f(h(x)) dx by graded Gauss–Legendre quadrature (relative error ~1e-15 for the
/// smooth integrands used here).
double profileIntegral(const CircularNotch& notch, const std::function<double(double)>& f);
/// ∫_{−R}^{R} f(x, h(x)) dx, the same quadrature, for integrands that depend on x as well.
double profileIntegralAt(const CircularNotch& notch, const std::function<double(double x, double h)>& f);

/// Bending stiffness about the notch axis, N·m/rad (Paros & Weisbord 1965, exact form).
double notchBendingStiffness(const CircularNotch& notch, const Material& material);
/// Bending compliance about the axis the notch does not weaken, ∫ 12/(E·h·b³) dx, rad/(N·m).
double notchStiffAxisCompliance(const CircularNotch& notch, const Material& material);
/// Axial stiffness along the leg, N/m.
double notchAxialStiffness(const CircularNotch& notch, const Material& material);
/// Shear stiffness across the throat at the notch's centre, S-bending included, N/m.
double notchShearStiffness(const CircularNotch& notch, const Material& material);
/// Torsion stiffness about the leg with the throat's warping held by the blank either side (a
/// long b × (t + 2R) bar beyond x = ±R), N·m/rad.
double notchTorsionStiffness(const CircularNotch& notch, const Material& material);
/// Saint-Venant's torsion stiffness ∫ dx/(G·J) alone (warping free), N·m/rad: the form the
/// FEA shows 1.3 to 14 times too compliant, kept as the lower bound.
double notchSaintVenantTorsionStiffness(const CircularNotch& notch, const Material& material);
/// The notch's compliance at its centre, in hinge_stiffness.h's order, bending about x (its
/// throat thin along y): diagonal, since the notch is symmetric about its centre.
Matrix6d notchCompliance(const CircularNotch& notch, const Material& material);
/// Cowper's (1966) shear coefficient of a rectangle, 10(1 + ν)/(12 + 11ν).
double rectangleShearCoefficient(double poisson_ratio);
/// Torsion constant of a b×h rectangle (Roark): β·long·short³ with
/// β = 1/3 − 0.21·(s/l)·(1 − (s/l)⁴/12).
double rectangleTorsionConstant(double b, double h);

/// Torsion section modulus W_t = T/τ_max of a b×h rectangle (Roark, Formulas for Stress and
/// Strain, table 10.1 case 4): with half-sides a ≥ c, τ_max = 3T/(8ac²)·(1 + 0.6095(c/a) +
/// 0.8865(c/a)² − 1.8023(c/a)³ + 0.9100(c/a)⁴).
double rectangleTorsionModulus(double b, double h);

/// Peak bending stress at the throat for a bending angle θ, Pa: 6·k_b·θ / (b·t²).
double notchPeakStress(const CircularNotch& notch, const Material& material, double angle);

/// The stress model (hinge_stress.h) of a hinge made of two notches like `notch`: anchored at
/// `angle` to the notch's own peak bending stress in `material`, with the throat b·t for the
/// axial stress and the throat rectangle's torsion modulus. Throws InvalidHinge for a bad notch
/// or a non-positive angle.
StressParameters notchStressParameters(const CircularNotch& notch, const Material& material, double angle);

/// A two-axis hinge: `first` bends about x, `second` about y.
struct NotchHinge {
  CircularNotch first, second;
  Material material;
};

/// Both notches at the hinge's centre, every term the two in series: bending about x the first
/// notch's about its axis and the second's about its stiff one (2 to 7 % of the compliance for the
/// designs of notch_design), and so on (shear with S-bending).
DiagonalStiffness notchHingeStiffness(const NotchHinge& hinge);

/// The coupled compliance at the centre O of a hinge whose notches are `notch_distance` apart
/// (the first at z = −d/2, the second at +d/2; z from the fixed end to the loaded one), in
/// hinge_stiffness.h's order: Σ Bᵀ(z)·C_notch·B(z) with B(z) = wrenchAtSection(z). d = 0 gives
/// notchHingeStiffness's coupling-free case. Throws InvalidHinge for a bad notch or a distance
/// that is neither 0 nor at least the two radii (notches that cross).
Matrix6d notchHingeCompliance(const NotchHinge& hinge, double notch_distance);

/// The hinge's stiffness as the compliant model takes it: with notch_distance = 0 the diagonal
/// notchHingeStiffness (both notches at the centre), else the inverse of notchHingeCompliance,
/// coupled. Throws InvalidHinge as notchHingeCompliance.
HingeStiffness notchHingeStiffnessMatrix(const NotchHinge& hinge, double notch_distance);

}  // namespace hexbench::hinge
