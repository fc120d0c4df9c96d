// Finding notch dimensions for a wanted hinge (notch_flexure.h): both notches alike, the
// hinge's bending stiffness about each axis (one notch about its axis in series with the other
// about its stiff one) and the axial stiffness of the two in series on target, and the throat
// stress at the stop below yield / required safety factor.
//
// The axial stiffness is proportional to the width b, so the axial target gives b for each
// throat t; the bending then grows with t, and t is bisected for the bending target at each
// radius R. The search scans R over its bounds (log-spaced) and keeps the feasible design with
// the largest safety factor. If none exists in the bounds, the result says which condition
// failed. The stress takes the whole bend in the notch (the other notch's stiff-axis share, 2 to
// 7 %, is left out: the stress comes out that much high).
#pragma once

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "hinge_model/fea_hinge.h"
#include "hinge_model/hinge_stress.h"
#include "hinge_model/notch_flexure.h"

namespace hexbench::hinge {

struct NotchDesignTarget {
  double bending_stiffness = 0.0;  // N·m/rad, about each hinge axis
  double axial_stiffness = 0.0;    // N/m, of the whole hinge (two notches in series)
  double stop_angle = 0.0;         // rad, bending angle at which the stress is checked
  double required_safety = kRequiredSafetyFactor;
  Material material;
};

struct NotchDesignBounds {
  double radius_min = 0.0, radius_max = 0.0;        // m
  double thickness_min = 0.0, thickness_max = 0.0;  // m
  double width_min = 0.0, width_max = 0.0;          // m
};

/// The best design found. When found is false but a candidate met the stiffness targets, the
/// fields describe that candidate (the one with the highest safety factor) so that the
/// shortfall can be reported; otherwise they are zero.
struct NotchDesign {
  bool found = false;
  std::string reason;  // why nothing was found; empty when found
  CircularNotch notch;
  DiagonalStiffness stiffness;   // of the two-notch hinge
  double stress_at_stop = 0.0;   // Pa
  double safety_factor = 0.0;    // yield / stress_at_stop
};

/// Throws InvalidHinge for an empty or non-positive bound or a non-positive target.
NotchDesign designNotchHinge(const NotchDesignTarget& target, const NotchDesignBounds& bounds);

/// The design at one notch radius (the radius bounds are not used): the throat and width that
/// meet both stiffness targets, with its stress and safety factor, or found = false and the
/// reason (no throat in bounds for the stiffness ratio, the width out of bounds, or the safety
/// factor short). Throws like designNotchHinge, and for a non-positive radius.
NotchDesign designNotchAtRadius(const NotchDesignTarget& target, const NotchDesignBounds& bounds, double radius);

/// How close the FEA's bending must come to the target for a refined design.
inline constexpr double kFeaRefinementTolerance = 0.005;

/// A design's notch as the FEA meshes it: a single notch (fea_hinge.h) of the design's radius,
/// `throat` and width in a blank t + 2R thick, with straight `land`s to its end faces.
HingeGeometry notchPart(const CircularNotch& notch, double throat, double land);

/// A design refined by FEA: the throat iterated until the FEA's bending stiffness of the hinge,
/// two notch parts in series (lands included), meets the target within kFeaRefinementTolerance,
/// the width held; and what the FEA gives for it.
struct NotchFeaRefinement {
  bool converged = false;
  std::string reason;  // why not, when not converged
  HingeGeometry part;  // the last geometry solved
  int solves = 0;
  std::vector<double> throats, bending;  // each solve's throat (m) and bending_stiffness (N·m/rad)
  double bending_stiffness = 0.0;  // N·m/rad, 1/(C_θxθx + C_θyθy) of one part: one part about its
                                   // axis in series with the other about its stiff axis
  double axial_stiffness = 0.0;    // N/m, two parts in series: 1/(2·C_zz)
  double torsion_stiffness = 0.0;  // N·m/rad, two in series: 1/(2·C_θzθz)
  double shear_stiffness = 0.0;    // N/m, two parts at the centre, one across its throat and one along
                                   // its width (as notchHingeStiffness): 1/(C_uxux + C_uyuy)
  double stress_at_stop = 0.0;     // Pa, the FEA's peak von Mises bent to the target's stop about x
  double stress_concentration = 0.0;  // that over the beam's throat stress
  double safety_factor = 0.0;      // yield over stress_at_stop
  double error = std::nan("");     // the result's discretisation error in bending (its convergence study)
};

/// Refines `design` (its notch, from designNotchHinge or designNotchAtRadius) with `analyse`, the
/// FEA of a part bent to target.stop_angle. The throat's next value comes from a power law
/// k ∝ t^p through the last two solves (p = 2.5, Paros & Weisbord's thin-notch exponent, after
/// the first), by at most a factor of 2 a step, at most `max_solves` solves. Unconverged, with the
/// reason, when the throat would leave the bounds' thickness range, when `analyse` refuses a part
/// (InvalidHinge: over the node limit), and when the target is met but the FEA's own error in
/// bending (its convergence study's) is over kFeaRefinementTolerance or not given. Throws
/// InvalidHinge for a design without a notch, a non-positive land or max_solves below 1, and what
/// else `analyse` throws (FeaFailed, FeaUnavailable).
NotchFeaRefinement refineNotchByFea(const NotchDesign& design, const NotchDesignTarget& target, const NotchDesignBounds& bounds,
                                    double land, const std::function<FeaHingeResult(const HingeGeometry&)>& analyse, int max_solves = 8);

}  // namespace hexbench::hinge
