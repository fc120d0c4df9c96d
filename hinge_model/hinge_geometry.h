// A flexure hinge given by its geometry: the part an engineer draws, for the finite-element
// pipeline (fea_hinge.h) and for a 1-D beam model of the same part.
//
// Two kinds, both straight blanks along z with rigid end faces at z = ±length/2 and the hinge
// centre O at z = 0 (docs/physics.md, "Hinges from their geometry", draws them):
// - a single right-circular notch: a rectangular blank, `width` b along x (the notch axis, about
//   which it bends) and `thickness` H along y, cut from both sides by two cylinders of radius R
//   along x centred at y = ±(t/2 + R), z = 0, leaving the throat t at O;
// - the two-axis hinge: a rod of diameter D (or a square bar of side a) with two such notch
//   pairs, the first at z = −d/2 cut in y (bending about x), the second at z = +d/2 cut in x
//   (bending about y): `notch_distance` d between their centres.
// Two plain bars, without notches, are the pipeline's reference checks against beam theory (not
// offered in the hexapod file): a prism (width b along x, thickness H along y) and a cylinder
// (diameter in `thickness`), each of length 2·land.
// `land` is the straight blank between each end face and the nearest notch. The end at −z (the
// side of the first notch) is the side the compliant model's hinge frame is fixed to (the base
// for a base hinge: its first axis n_i); the stiffness is that of the +z face, referred to O,
// relative to the −z face, in hinge_stiffness.h's coordinates [θx, θy, θz, ux, uy, uz].
#pragma once

#include <string>
#include <vector>

#include "hinge_model/hinge_stiffness.h"
#include "hinge_model/material.h"

namespace hexbench::hinge {

struct HingeGeometry {
  enum class Kind { kSingleNotch, kTwoAxisRod, kTwoAxisSquare, kPlainPrism, kPlainCylinder };
  Kind kind = Kind::kSingleNotch;
  double radius = 0.0;          // m, R of every notch
  double throat = 0.0;          // m, t: the thinnest section
  double width = 0.0;           // m, a single notch's blank along x (b); unused for two-axis hinges
  double thickness = 0.0;       // m, a single notch's blank along y (H); a rod's diameter or a bar's side
  double notch_distance = 0.0;  // m, d between the two notches' centres (two-axis hinges)
  double land = 0.0;            // m, straight blank between an end face and the nearest notch

  bool twoAxis() const { return kind == Kind::kTwoAxisRod || kind == Kind::kTwoAxisSquare; }
  bool plain() const { return kind == Kind::kPlainPrism || kind == Kind::kPlainCylinder; }
  /// Round in section: a rod or a cylinder (`thickness` its diameter).
  bool round() const { return kind == Kind::kTwoAxisRod || kind == Kind::kPlainCylinder; }
  /// Bends about y as a hinge does (all but the single notch, which is stiff about y).
  bool bendsAboutY() const { return kind != Kind::kSingleNotch; }
  /// The blank's length along z: 2·land + 2R, plus d for a two-axis hinge; 2·land for a plain bar.
  double length() const;
  /// z of each notch's centre: {0}, {−d/2, +d/2}, or none for a plain bar.
  std::vector<double> notchCentres() const;
  /// Where the part is thinnest about x and about y: the first and the last notch, z = 0 for a
  /// plain bar.
  double thinnestAboutX() const;
  double thinnestAboutY() const;
  /// The blank's smaller side (a rod's or cylinder's diameter).
  double smallerSide() const;
  /// "single notch", "two-axis rod", "two-axis square bar", "plain prism", "plain cylinder".
  const char* kindName() const;
};

/// What makes a geometry impossible to mesh, each with its value and unit: a throat ≤ 0 or not
/// thinner than the blank, notches that cross (d < 2R) or overlap the ends, lands of zero length,
/// a notch whose cut does not reach the blank's side (H > t + 2R: a hole, not a notch).
std::vector<std::string> geometryProblems(const HingeGeometry& geometry);
/// Throws InvalidHinge with geometryProblems() when there are any.
void validate(const HingeGeometry& geometry);

/// The cross-section at height z: area, second moments about x and y through its centroid (which
/// is on the axis by symmetry), torsion constant, and the thickness along y and x.
struct HingeSection {
  double area = 0.0, inertia_x = 0.0, inertia_y = 0.0, torsion_constant = 0.0;
  double warping_constant = 0.0;  // m⁶, Γ (warping_torsion.h); approximate for a cut rod's section
  double extent_y = 0.0, extent_x = 0.0;  // m: the section's size along y and along x
};
HingeSection hingeSection(const HingeGeometry& geometry, double z);
/// The part's volume, ∫ A(z) dz, m³.
double partVolume(const HingeGeometry& geometry);

/// The 1-D beam model of the part: Timoshenko sections h(z) integrated from the clamped end to the
/// loaded one, C = ∫ Bᵀ(z) D(z)⁻¹ B(z) dz, where B(z) takes a wrench at O to the section's
/// moments, torque, shears and axial force, and D = diag(E·Ix, E·Iy, G·J, κGA, κGA, E·A). It
/// includes the throat's S-bending under a shear force and the coupling of a two-axis hinge's
/// bending at its notches with shear at O. Torsion is Vlasov's, with each section's warping
/// constant and the warping held at both end faces (warping_torsion.h). It omits the notch's
/// stress concentration and the sections' departure from plane under axial load.
/// Compliance, in hinge_stiffness.h's order; κ is Cowper's (a rectangle's, or a circle's for round
/// sections).
Matrix6d beamCompliance(const HingeGeometry& geometry, const Material& material);

/// The peak bending stress at the throat that beam theory gives for a bend `angle` about x (the
/// first notch) at the beam model's bending stiffness: σ = M·(t/2)/I_throat with M = angle/C_θxθx.
double beamPeakStress(const HingeGeometry& geometry, const Material& material, double angle);

}  // namespace hexbench::hinge
