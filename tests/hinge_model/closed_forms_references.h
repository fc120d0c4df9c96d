// FE results of the notch and square-bar hinges that the closed-form tests compare with: the
// compliance diagonal [θx, θy, θz, ux, uy, uz] per unit load at O (rad/(N·m), m/N) and the peak
// von Mises per N·m about x, from hexbench's pipeline at level 4 in the quarter model (gmsh 4.8.4,
// CalculiX 2.20; measured 2026-12-21 by solveLevel).
#pragma once

#include <vector>

#include "hinge_model/hinge_stiffness.h"
#include "tests/hinge_model/test_geometries.h"

namespace hexbench::hinge::testing {

struct FeReference {
  double throat_over_radius = 0.0;
  Vector6d compliance;
  double coupling = 0.0;       // C(θx, uy), rad/N: for the two-axis hinges
  double stress_per_moment = 0.0;  // Pa/(N·m)
};

inline FeReference reference(double ratio, std::initializer_list<double> diagonal, double coupling, double stress) {
  FeReference r;
  r.throat_over_radius = ratio;
  int k = 0;
  for (const double value : diagonal) r.compliance(k++) = value;
  r.coupling = coupling;
  r.stress_per_moment = stress;
  return r;
}

/// The tests' single notch (R 5 mm, b 10 mm, lands 5 mm) with the throat at t/R and the blank t + 2R.
inline HingeGeometry notchAtRatio(double ratio) {
  HingeGeometry g = defaultNotch();
  g.throat = ratio * g.radius;
  g.thickness = g.throat + 2.0 * g.radius;
  return g;
}

inline std::vector<FeReference> notchReferences() {
  return {
      reference(0.05, {4.875014e-01, 8.479454e-04, 2.412697e-02, 2.669080e-08, 2.186870e-07, 6.995351e-09}, 0.0, 9.587430e+09),
      reference(0.10, {8.772583e-02, 5.947552e-04, 8.467396e-03, 2.028601e-08, 8.395127e-08, 4.928896e-09}, 0.0, 2.395403e+09),
      reference(0.20, {1.601729e-02, 4.117008e-04, 2.947170e-03, 1.538218e-08, 3.410208e-08, 3.426801e-09}, 0.0, 6.052829e+08),
      reference(0.40, {2.990609e-03, 2.781941e-04, 1.025576e-03, 1.147477e-08, 1.482206e-08, 2.324643e-09}, 0.0, 1.549478e+08),
      reference(0.80, {5.717056e-04, 1.802725e-04, 3.661168e-04, 8.230599e-09, 6.804494e-09, 1.511813e-09}, 0.0, 4.087248e+07),
  };
}

/// A square bar of side t + 2R = 11 mm (R 5 mm, t 1 mm, lands 5 mm), notches `distance` apart.
inline HingeGeometry squareBar(double distance) {
  HingeGeometry g;
  g.kind = HingeGeometry::Kind::kTwoAxisSquare;
  g.radius = 5 * units::kMm;
  g.throat = 1 * units::kMm;
  g.thickness = 11 * units::kMm;
  g.notch_distance = distance;
  g.land = 5 * units::kMm;
  return g;
}

/// The square bar with its notches touching (d = 2R = 10 mm) and 20 mm apart, in that order.
inline std::vector<FeReference> squareReferences() {
  return {
      reference(0.2, {1.496989e-02, 1.497033e-02, 4.708292e-03, 4.138265e-07, 4.138225e-07, 6.593022e-09}, -7.129686e-05, 5.467555e+08),
      reference(0.2, {1.484186e-02, 1.484164e-02, 4.631717e-03, 1.527762e-06, 1.527758e-06, 6.273655e-09}, -1.421917e-04, 5.505023e+08),
  };
}

}  // namespace hexbench::hinge::testing
