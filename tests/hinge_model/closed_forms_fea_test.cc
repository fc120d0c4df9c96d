// The notch formulas (notch_flexure.h) against the FEA over t/R from 0.05 to 0.8, from FE results
// stored here: the whole range costs minutes of FEA at a level fine enough to compare with (level
// 4: 48000 nodes and 68 s at t/R = 0.05). fea_test's FeaHinge.TheStoredLevelFourResultsAreWhatThe
// PipelineGives solves one of them again, so that these numbers stay the pipeline's.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "hinge_model/hinge_geometry.h"
#include "hinge_model/notch_flexure.h"
#include "hinge_model/warping_torsion.h"
#include "tests/hinge_model/closed_forms_references.h"

namespace hexbench::hinge {
namespace {

using testing::FeReference;

// A straight a × b blank (a along x, b along y) from z0 to z1, added to C at O: its bending,
// shear at its lever arms and the coupling between them, axial, and Saint-Venant twist, less a
// boundary layer for each end that is a held end face.
void addBlank(Matrix6d& C, const Material& m, double a, double b, double z0, double z1, int held_faces) {
  const double E = m.youngs_modulus, G = m.shearModulus(), length = z1 - z0;
  const double Ix = a * b * b * b / 12.0, Iy = b * a * a * a / 12.0, kGA = rectangleShearCoefficient(m.poisson_ratio) * G * a * b;
  const double z1_moment = 0.5 * (z1 * z1 - z0 * z0), z2_moment = (z1 * z1 * z1 - z0 * z0 * z0) / 3.0;
  const double GJ = G * rectangleTorsionConstant(a, b), layer = std::sqrt(E * rectangleWarpingConstant(a, b) / GJ);
  C(kBendX, kBendX) += length / (E * Ix);
  C(kBendY, kBendY) += length / (E * Iy);
  C(kShearY, kShearY) += z2_moment / (E * Ix) + length / kGA;
  C(kShearX, kShearX) += z2_moment / (E * Iy) + length / kGA;
  C(kBendX, kShearY) += z1_moment / (E * Ix);
  C(kShearY, kBendX) += z1_moment / (E * Ix);
  C(kBendY, kShearX) -= z1_moment / (E * Iy);
  C(kShearX, kBendY) -= z1_moment / (E * Iy);
  C(kAxial, kAxial) += length / (E * a * b);
  C(kTorsion, kTorsion) += (length - held_faces * layer) / GJ;
}

// The closed forms of a part: the notches' compliance at O and the straight blank between them
// and the end faces.
Matrix6d closedForms(const HingeGeometry& g, const Material& m) {
  const double end = 0.5 * g.length();
  if (!g.twoAxis()) {
    Matrix6d C = notchCompliance({g.radius, g.throat, g.width}, m);
    addBlank(C, m, g.width, g.thickness, -end, -g.radius, 1);
    addBlank(C, m, g.width, g.thickness, g.radius, end, 1);
    return C;
  }
  const CircularNotch notch{g.radius, g.throat, g.thickness};
  Matrix6d C = notchHingeCompliance({notch, notch, m}, g.notch_distance);
  const double inner = 0.5 * g.notch_distance - g.radius, outer = 0.5 * g.notch_distance + g.radius;
  addBlank(C, m, g.thickness, g.thickness, -end, -outer, 1);
  if (inner > 0.0) addBlank(C, m, g.thickness, g.thickness, -inner, inner, 0);
  addBlank(C, m, g.thickness, g.thickness, outer, end, 1);
  return C;
}

// FE over closed form, term by term.
Vector6d ratio(const FeReference& fe, const Matrix6d& C) {
  Vector6d r;
  for (int k = 0; k < 6; ++k) r(k) = fe.compliance(k) / C(k, k);
  return r;
}

// What docs/physics.md states, term by term, for the single notch (FE over closed form at t/R =
// 0.05, 0.1, 0.2, 0.4, 0.8):
//   bending             0.953 0.976 1.019 1.094 1.204  within 5 % up to t/R = 0.2
//   torsion, warping    1.033 1.059 1.048 0.991 0.991  within 6 % everywhere
//   shear across        0.987 1.021 1.052 1.053 1.011  within 5.3 % everywhere
//   shear along b       1.080 1.114 1.143 1.162 1.163  8 to 17 % stiff
//   axial               1.082 1.117 1.152 1.175 1.177  8 to 18 % stiff
// and what the uncorrected forms gave: Saint-Venant's torsion 1.3 to 14 times too compliant,
// Timoshenko's shear without S-bending 1.8 to 11 times too stiff. Each bound sits at the
// measured range's edge plus the FE's own discretisation error at level 4 (0.3 %), rounded up;
// the stored FE values are fixed, so the bounds catch a change in the formulas.
TEST(ClosedFormsAgainstTheFea, EachNotchTermIsWithinItsMeasuredRange) {
  const Material m = material17_4PH();
  for (const FeReference& fe : testing::notchReferences()) {
    const double t_over_R = fe.throat_over_radius;
    const HingeGeometry g = testing::notchAtRatio(t_over_R);
    const Vector6d r = ratio(fe, closedForms(g, m));
    if (t_over_R <= 0.2 + 1e-12) {
      EXPECT_NEAR(r(kBendX), 1.0, 0.05) << t_over_R;
    }
    EXPECT_THAT(r(kBendX), ::testing::AllOf(::testing::Gt(0.95), ::testing::Lt(1.21))) << t_over_R;
    EXPECT_NEAR(r(kTorsion), 1.0, 0.063) << t_over_R;
    EXPECT_NEAR(r(kShearY), 1.0, 0.056) << t_over_R;
    EXPECT_THAT(r(kShearX), ::testing::AllOf(::testing::Gt(1.07), ::testing::Lt(1.17))) << t_over_R;
    EXPECT_THAT(r(kAxial), ::testing::AllOf(::testing::Gt(1.07), ::testing::Lt(1.18))) << t_over_R;
    // The forms without the corrections, and the lands as above.
    const CircularNotch notch{g.radius, g.throat, g.width};
    const double G = m.shearModulus();
    const double saint_venant = 1.0 / notchSaintVenantTorsionStiffness(notch, m) +
                                2.0 * g.land / (G * rectangleTorsionConstant(g.width, g.thickness));
    const double timoshenko = profileIntegral(notch, [&](double h) { return 1.0 / (rectangleShearCoefficient(m.poisson_ratio) * G * g.width * h); }) +
                              2.0 * g.land / (rectangleShearCoefficient(m.poisson_ratio) * G * g.width * g.thickness);
    std::printf("t/R %.2f, FE over closed form: bending %.4f, torsion %.4f (Saint-Venant's %.4f), shear across %.4f "
                "(Timoshenko's alone %.4f), along %.4f, axial %.4f\n",
                t_over_R, r(kBendX), r(kTorsion), fe.compliance(kTorsion) / saint_venant, r(kShearY), fe.compliance(kShearY) / timoshenko,
                r(kShearX), r(kAxial));
    EXPECT_LT(fe.compliance(kTorsion) / saint_venant, 1.0 / 1.25) << t_over_R;
    EXPECT_GT(fe.compliance(kShearY) / timoshenko, 1.6) << t_over_R;
  }
}

// The two-notch hinge's coupled 6×6 at its centre (notchHingeCompliance and the blank between
// and beside the notches) against the FE of a square bar of side t + 2R, notches touching and
// 20 mm apart. FE over closed form, measured: bending 1.031 and 1.019, shear 1.026 and 1.021,
// the coupling of bending about x with shear along y 1.017 and 1.014, torsion 1.100 and 1.067,
// axial 1.32 and 1.16 (the single notch's axial error, larger where the notches crowd).
TEST(ClosedFormsAgainstTheFea, TheTwoNotchHingesCoupledCompliance) {
  const Material m = material17_4PH();
  const double distances[2] = {10 * units::kMm, 20 * units::kMm};
  const std::vector<FeReference> references = testing::squareReferences();
  for (std::size_t i = 0; i < 2; ++i) {
    const FeReference& fe = references[i];
    const Matrix6d C = closedForms(testing::squareBar(distances[i]), m);
    const Vector6d r = ratio(fe, C);
    const double coupling = fe.coupling / C(kBendX, kShearY);
    std::printf("d = %.0f mm, FE over closed form: bending %.4f, torsion %.4f, shear %.4f, coupling %.4f, axial %.4f\n",
                distances[i] / units::kMm, r(kBendX), r(kTorsion), r(kShearY), coupling, r(kAxial));
    for (const int k : {int(kBendX), int(kBendY), int(kShearX), int(kShearY)}) EXPECT_NEAR(r(k), 1.0, 0.035) << coordinateName(k);
    EXPECT_NEAR(coupling, 1.0, 0.02);
    EXPECT_NEAR(r(kTorsion), 1.0, 0.11);
    EXPECT_THAT(r(kAxial), ::testing::AllOf(::testing::Gt(1.14), ::testing::Lt(1.34)));
    // The coupling is strong: most of the bending at a notch is a translation at O.
    EXPECT_LT(C(kBendX, kShearY), -0.5 * std::sqrt(C(kBendX, kBendX) * C(kShearY, kShearY)));
  }
}

}  // namespace
}  // namespace hexbench::hinge
