// The hinge geometries the hinge_model tests share (issue 27): the default single notch of the
// FEA tests and a two-axis rod.
#pragma once

#include "common/units.h"
#include "hinge_model/hinge_geometry.h"

namespace hexbench::hinge::testing {

/// R 5 mm, t 1 mm, a 10 × 11 mm blank (11 = t + 2R: the notch open to both sides), lands 5 mm.
inline HingeGeometry defaultNotch() {
  HingeGeometry g;
  g.kind = HingeGeometry::Kind::kSingleNotch;
  g.radius = 5 * units::kMm;
  g.throat = 1 * units::kMm;
  g.width = 10 * units::kMm;
  g.thickness = 11 * units::kMm;
  g.land = 5 * units::kMm;
  return g;
}

/// A rod of 8 mm, R 5 mm, t 1.2 mm, notches 14 mm apart, lands 6 mm.
inline HingeGeometry twoAxisRod() {
  HingeGeometry g;
  g.kind = HingeGeometry::Kind::kTwoAxisRod;
  g.radius = 5 * units::kMm;
  g.throat = 1.2 * units::kMm;
  g.thickness = 8 * units::kMm;
  g.notch_distance = 14 * units::kMm;
  g.land = 6 * units::kMm;
  return g;
}

}  // namespace hexbench::hinge::testing
