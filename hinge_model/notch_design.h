// Finding notch dimensions for a wanted hinge (notch_flexure.h): both notches alike, the
// bending stiffness of each and the axial stiffness of the two in series on target, and the
// throat stress at the stop below yield / required safety factor.
//
// Both stiffnesses are proportional to the width b, so their ratio fixes the throat thickness t
// for a given radius R; b then follows from the bending target. The search scans R over its
// bounds (log-spaced), solves t by bisection, and keeps the feasible design with the largest
// safety factor. If none exists in the bounds, the result says which condition failed.
#pragma once

#include <string>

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

}  // namespace hexbench::hinge
