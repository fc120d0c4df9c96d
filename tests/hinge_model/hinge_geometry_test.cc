// Hinges by their geometry (issue 27): the checks before meshing and the 1-D beam model, against
// the notch formulas and beam theory.
#include "hinge_model/hinge_geometry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "common/units.h"
#include "hinge_model/notch_flexure.h"
#include "hinge_model/warping_torsion.h"
#include "tests/hinge_model/test_geometries.h"

namespace hexbench::hinge {
namespace {

using ::testing::HasSubstr;
using testing::defaultNotch;
using testing::twoAxisRod;
constexpr double kMm = units::kMm;

std::string problems(const HingeGeometry& g) {
  std::string all;
  for (const std::string& p : geometryProblems(g)) all += p + "\n";
  return all;
}

// What cannot be meshed is refused before meshing, each problem with its value and unit.
TEST(HingeGeometry, WhatCannotBeMeshedIsRefusedWithItsValue) {
  EXPECT_EQ(problems(defaultNotch()), "");
  EXPECT_EQ(problems(twoAxisRod()), "");
  HingeGeometry g = defaultNotch();
  g.throat = 0.0;
  EXPECT_THAT(problems(g), HasSubstr("throat = 0 mm: must be positive"));
  g = defaultNotch();
  g.land = 0.0;
  EXPECT_THAT(problems(g), HasSubstr("land = 0 mm: must be positive"));
  g = defaultNotch();
  g.throat = 12 * kMm;
  EXPECT_THAT(problems(g), HasSubstr("throat = 12 mm: must be thinner than the blank's thickness 11 mm"));
  g = defaultNotch();
  g.thickness = 12 * kMm;
  EXPECT_THAT(problems(g), HasSubstr("a hole, not a notch"));
  g = twoAxisRod();
  g.notch_distance = 9 * kMm;
  EXPECT_THAT(problems(g), HasSubstr("notch distance = 9 mm: the notches cross; at least 2 radius = 10 mm"));
  EXPECT_THROW(validate(g), InvalidHinge);
  EXPECT_NEAR(twoAxisRod().length(), (12 + 10 + 14) * kMm, 1e-15);
}

// The single notch's compliance is the notch formulas' (Paros & Weisbord's bending and axial,
// the shear with the throat's S-bending) plus the two lands as prisms at their lever arms; its
// torsion is the notch's with warping held plus the lands' Saint-Venant twist, less the one
// boundary layer per end that the held end faces cost.
TEST(HingeGeometry, TheBeamModelOfASingleNotchIsTheNotchFormulasPlusItsLands) {
  const HingeGeometry g = defaultNotch();
  const Material m = material17_4PH();
  const Matrix6d C = beamCompliance(g, m);
  const CircularNotch notch{g.radius, g.throat, g.width};
  const double E = m.youngs_modulus, G = m.shearModulus(), b = g.width, H = g.thickness;
  const double inertia = b * H * H * H / 12.0, kGA = rectangleShearCoefficient(m.poisson_ratio) * G * b * H;
  const double land_bending = 2.0 * g.land / (E * inertia);
  const double land_axial = 2.0 * g.land / (E * b * H);
  // ∫ z² over both lands, |z| from R to R + land.
  const double lever = 2.0 * (std::pow(g.radius + g.land, 3) - std::pow(g.radius, 3)) / 3.0;
  const double land_shear = lever / (E * inertia) + 2.0 * g.land / kGA;
  // Both sides are quadratures of the same integrals: agreement to 1e-9 (measured 2e-15).
  EXPECT_NEAR(C(kBendX, kBendX) / (1.0 / notchBendingStiffness(notch, m) + land_bending), 1.0, 1e-9);
  EXPECT_NEAR(C(kAxial, kAxial) / (1.0 / notchAxialStiffness(notch, m) + land_axial), 1.0, 1e-9);
  EXPECT_NEAR(C(kShearY, kShearY) / (1.0 / notchShearStiffness(notch, m) + land_shear), 1.0, 1e-9);
  // Torsion: the same held-warping model solved over the whole part against the notch's own
  // construction (a long blank beyond each end) plus the lands: measured 1.1e-5 (the two grids;
  // the blank's boundary layer is 0.63 mm, the lands 5 mm).
  const double GJ = G * rectangleTorsionConstant(b, H), layer = std::sqrt(E * rectangleWarpingConstant(b, H) / GJ);
  EXPECT_NEAR(C(kTorsion, kTorsion) / (1.0 / notchTorsionStiffness(notch, m) + 2.0 * (g.land - layer) / GJ), 1.0, 1e-4);
  // Symmetric about O: no coupling of bending about x with shear along y.
  EXPECT_NEAR(C(kBendX, kShearY) / std::sqrt(C(kBendX, kBendX) * C(kShearY, kShearY)), 0.0, 1e-12);
  EXPECT_TRUE(C.isApprox(C.transpose(), 1e-14));
}

// The two-notch hinge's coupled 6×6 at its centre from the notch formulas, against the beam
// model of a square bar whose side is t + 2R and whose notches touch (d = 2R): the bar is then
// the two notches and its lands, the same integrals in other hands, except for torsion, where
// the notch formula's blank beyond each notch stands in for the other notch.
TEST(HingeGeometry, TheTwoNotchFormulasGiveTheSquareBarsCoupledCompliance) {
  HingeGeometry g;
  g.kind = HingeGeometry::Kind::kTwoAxisSquare;
  g.radius = 5 * kMm;
  g.throat = 1 * kMm;
  g.thickness = g.throat + 2.0 * g.radius;
  g.notch_distance = 2.0 * g.radius;
  g.land = 5 * kMm;
  const Material m = material17_4PH();
  const CircularNotch notch{g.radius, g.throat, g.thickness};
  Matrix6d formulas = notchHingeCompliance({notch, notch, m}, g.notch_distance);
  // The lands, a × a prisms from |z| = 2R to 2R + land, at their lever arms.
  const double E = m.youngs_modulus, a = g.thickness, inertia = a * a * a * a / 12.0;
  const double kGA = rectangleShearCoefficient(m.poisson_ratio) * m.shearModulus() * a * a;
  const double inner = 0.5 * g.notch_distance + g.radius, outer = inner + g.land;
  const double lever = 2.0 * (std::pow(outer, 3) - std::pow(inner, 3)) / 3.0;
  for (const int k : {int(kBendX), int(kBendY)}) formulas(k, k) += 2.0 * g.land / (E * inertia);
  for (const int k : {int(kShearX), int(kShearY)}) formulas(k, k) += lever / (E * inertia) + 2.0 * g.land / kGA;
  formulas(kAxial, kAxial) += 2.0 * g.land / (E * a * a);
  const Matrix6d beam = beamCompliance(g, m);
  // Measured within 3.9e-15 of each term's scale, the coupling of bending about x with shear along
  // y (the notch 5 mm from O) included.
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c) {
      if (r == kTorsion || c == kTorsion) continue;
      EXPECT_NEAR(formulas(r, c) / std::sqrt(beam(r, r) * beam(c, c)), beam(r, c) / std::sqrt(beam(r, r) * beam(c, c)), 4e-14)
          << coordinateName(r) << ", " << coordinateName(c);
    }
  EXPECT_LT(beam(kBendX, kShearY), -0.5 * std::sqrt(beam(kBendX, kBendX) * beam(kShearY, kShearY)));  // strongly coupled
  // Torsion: the formulas' compliance 4.2 % below the beam's (figure as printed; measured 0.9580).
  EXPECT_NEAR(formulas(kTorsion, kTorsion) / beam(kTorsion, kTorsion), 0.958, 0.001);
}

// A two-axis hinge bends about x mostly at its first notch, at z = −d/2: a moment about x turns
// it about the compliance-weighted mean of z, c = ∫ z/(E·Ix) / ∫ 1/(E·Ix), which moves O by
// −θx·c along y. The other notch and the rod bend a little too, which pulls c toward O: for this
// rod c = −0.887·d/2 (the beam model's own figure, checked here against the weighted mean).
TEST(HingeGeometry, ATwoAxisHingeBendsAtItsNotches) {
  const HingeGeometry g = twoAxisRod();
  const Matrix6d C = beamCompliance(g, material17_4PH());
  const double half = 0.5 * g.notch_distance;
  EXPECT_NEAR(C(kShearY, kBendX) / C(kBendX, kBendX), -0.887 * half, 0.001 * half);
  EXPECT_NEAR(C(kShearX, kBendY) / C(kBendY, kBendY), -0.887 * half, 0.001 * half);  // about y at +d/2: u_x = −θy·c
  // The same by a plain midpoint sum of the weighted mean.
  double weight = 0.0, moment = 0.0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double z = -0.5 * g.length() + (k + 0.5) * g.length() / n;
    const double w = 1.0 / hingeSection(g, z).inertia_x;
    weight += w;
    moment += w * z;
  }
  const double residual = std::abs(C(kShearY, kBendX) / C(kBendX, kBendX) - moment / weight) / half;
  std::printf("bending centre, beam quadrature against a midpoint sum: %.2g of d/2\n", residual);
  EXPECT_LT(residual, 3e-7);  // measured 2.6e-8 (the midpoint sum's own error at 200000 slices)
  EXPECT_NEAR(C(kBendX, kBendX) / C(kBendY, kBendY), 1.0, 1e-9);  // alike notches
  // An uncut rod's section is a circle: its torsion constant is the polar moment.
  const HingeSection s = hingeSection(g, -0.5 * g.length() + 0.5 * g.land);
  EXPECT_NEAR(s.area / (units::kPi * 0.25 * g.thickness * g.thickness), 1.0, 1e-12);
  EXPECT_NEAR(s.torsion_constant / (units::kPi * std::pow(0.5 * g.thickness, 4) / 2.0), 1.0, 1e-12);
  // At the first throat the section is the rod cut to |y| ≤ t/2: nearly a t × D strip.
  const HingeSection throat = hingeSection(g, -half);
  EXPECT_NEAR(throat.extent_y, g.throat, 1e-15);
  EXPECT_NEAR(throat.area / (g.throat * g.thickness), 1.0, 0.01);
}

}  // namespace
}  // namespace hexbench::hinge
