#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "hinge_model/notch_design.h"
#include "hinge_model/notch_flexure.h"

namespace hexbench::hinge {
namespace {

constexpr double kDeg = M_PI / 180.0;
using ::testing::HasSubstr;

TEST(CircularNotch, ClosedFormsEqualTheProfileIntegrals) {
  const Material m = material17_4PH();
  double worst = 0.0;
  for (double R : {1e-3, 5e-3, 20e-3, 50e-3}) {
    for (double t : {0.1e-3, 1e-3, 3.4e-3, 10e-3}) {
      const CircularNotch n{R, t, 10e-3};
      const double bending = 1.0 / profileIntegral(n, [&](double h) { return 12.0 / (m.youngs_modulus * n.width * h * h * h); });
      const double axial = 1.0 / profileIntegral(n, [&](double h) { return 1.0 / (m.youngs_modulus * n.width * h); });
      worst = std::max({worst, std::abs(notchBendingStiffness(n, m) / bending - 1.0),
                        std::abs(notchAxialStiffness(n, m) / axial - 1.0)});
    }
  }
  // Both are exact; the residual is the quadrature's rounding (measured 4.4e-15).
  EXPECT_LT(worst, 4e-14);
}

TEST(CircularNotch, ThinNotchesApproachTheSimplifiedParosWeisbordFormula) {
  // Paros & Weisbord (1965) give k ≈ 2·E·b·t^(5/2) / (9π·√R) for t ≪ R. The exact form
  // approaches it from above as t/R falls (measured ratio 1.0264 at t/R = 0.2, 1.0025 at 0.02,
  // 1.0006 at 0.005).
  const Material m = material17_4PH();
  double previous = INFINITY;
  for (double ratio : {0.2, 0.05, 0.02, 0.005}) {
    const CircularNotch n{20e-3, ratio * 20e-3, 10e-3};
    const double simplified = 2.0 * m.youngs_modulus * n.width * std::pow(n.min_thickness, 2.5) /
                              (9.0 * M_PI * std::sqrt(n.radius));
    const double excess = notchBendingStiffness(n, m) / simplified - 1.0;
    EXPECT_GT(excess, 0.0);
    EXPECT_LT(excess, previous);
    previous = excess;
  }
  EXPECT_LT(previous, 1e-3);  // a stated bound; measured 6.3e-4
}

TEST(CircularNotch, TorsionConstantOfASquareAndAThinStrip) {
  // Exact values: 0.1406·a⁴ for a square, b·h³/3 for a thin strip. Roark's fit is within 0.2 %.
  EXPECT_NEAR(rectangleTorsionConstant(1.0, 1.0) / 0.1406, 1.0, 2e-3);
  EXPECT_NEAR(rectangleTorsionConstant(1.0, 1e-3) / (1e-9 / 3.0), 1.0, 1e-3);
  EXPECT_EQ(rectangleTorsionConstant(2.0, 1.0), rectangleTorsionConstant(1.0, 2.0));
}

TEST(CircularNotch, TorsionModulusFollowsTheRectangleTable) {
  // τ_max = T/(α·b·h²) for a b×h rectangle, b ≥ h: α from Timoshenko & Goodier's table (three
  // digits) for b/h = 1 ... 10, and 1/3 for a thin strip. Roark's fit is within 0.34 % of the
  // table (worst at b/h = 6), about what the table's rounding allows; 1 % catches a wrong
  // coefficient or a half-side taken for a side (a factor of 2 or more).
  const double table[7][2] = {{1, 0.208}, {1.5, 0.231}, {2, 0.246}, {3, 0.267}, {4, 0.282}, {6, 0.299}, {10, 0.312}};
  for (const auto& [ratio, alpha] : table)
    EXPECT_NEAR(rectangleTorsionModulus(ratio, 1.0) / (alpha * ratio), 1.0, 1e-2) << "b/h = " << ratio;
  // Thin strip at h/b = 1e-4: residual 6e-5, the fit's linear term.
  EXPECT_NEAR(rectangleTorsionModulus(1.0, 1e-4) / (1e-8 / 3.0), 1.0, 1e-3);
  EXPECT_EQ(rectangleTorsionModulus(2.0, 1.0), rectangleTorsionModulus(1.0, 2.0));
}

TEST(CircularNotch, StressParametersComeFromTheNotchItself) {
  const CircularNotch n{20e-3, 3.363e-3, 17.76e-3};
  const Material steel = material17_4PH();
  const StressParameters s = notchStressParameters(n, steel, 2.5 * kDeg);
  EXPECT_EQ(s.anchor_stress, notchPeakStress(n, steel, 2.5 * kDeg));
  EXPECT_EQ(s.anchor_youngs_modulus, steel.youngs_modulus);
  EXPECT_NEAR(s.throat_area * 1e6, 59.73, 0.01);  // figure as printed; measured 3.1e-3
  // 58.9 mm³: the throat the default hinge's assumed 60 mm³ torsion modulus comes from.
  EXPECT_NEAR(s.torsion_section_modulus * 1e9, 58.9, 0.1);  // figure as printed; measured 3.1e-2
  // The stress model built on it returns the notch's peak stress at the anchor.
  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_NEAR(StressModel(s).vonMises(2.5 * kDeg, 0.0, 0.0, 0.0, steel) / s.anchor_stress, 1.0, 1e-12);
  EXPECT_THAT([&] { (void)notchStressParameters(n, steel, 0.0); },
              ::testing::ThrowsMessage<InvalidHinge>(::testing::HasSubstr("stress anchor angle = 0 rad: must be positive and finite")));
}

TEST(CircularNotch, StiffnessScalesWithWidthAndModulus) {
  const CircularNotch n{10e-3, 2e-3, 10e-3}, wide{10e-3, 2e-3, 20e-3};
  const Material steel = material17_4PH(), ti = materialTi6Al4V();
  // measured exactly 0; the tolerance allows for rounding of the value
  EXPECT_NEAR(notchBendingStiffness(wide, steel) / notchBendingStiffness(n, steel), 2.0, 1e-12);
  // measured 1.1e-16 (rounding), about a tenth of the tolerance
  EXPECT_NEAR(notchAxialStiffness(n, ti) / notchAxialStiffness(n, steel), 113.8 / 196.5, 2e-15);
  EXPECT_NEAR(notchPeakStress(n, steel, 1.0 * kDeg),
              6.0 * notchBendingStiffness(n, steel) * kDeg / (10e-3 * 4e-6), 1e-3);  // measured exactly 0; the tolerance allows for rounding of the value
}

TEST(CircularNotch, InvalidDimensionsAreReported) {
  try {
    notchBendingStiffness({0.0, -1e-3, 1e-2}, material17_4PH());
    FAIL();
  } catch (const InvalidHinge& e) {
    EXPECT_EQ(e.problems(), (std::vector<std::string>{"notch radius = 0 m: must be positive and finite",
                                                      "notch minimum thickness = -0.001 m: must be positive and finite"}));
  }
}

NotchDesignTarget paperTarget(const Material& m) {
  NotchDesignTarget t;
  t.bending_stiffness = 1.17e3;
  t.axial_stiffness = 3.15e8;
  t.stop_angle = 2.5 * kDeg;
  t.material = m;
  return t;
}

constexpr NotchDesignBounds kBounds{1e-3, 50e-3, 0.2e-3, 20e-3, 1e-3, 100e-3};

TEST(NotchDesign, PaperStiffnessIn17_4PHIsNotReachableSafelyWithCircularNotches) {
  // A circular-notch hinge with the paper's bending and axial stiffness needs a 3.2–3.8 mm
  // throat; bent 2.5° its beam stress is at least 926 MPa (R = 50 mm, the bound), SF 1.19.
  // The paper's FEA hinge reaches 574 MPa, so its shape is not a pair of circular notches.
  const NotchDesign d = designNotchHinge(paperTarget(material17_4PH()), kBounds);
  EXPECT_FALSE(d.found);
  EXPECT_EQ(d.reason, "the best design in bounds reaches a safety factor of 1.19 at the stop, below the required 1.4");
  EXPECT_NEAR(d.stress_at_stop / 1e6, 926.1, 0.5);  // figure as printed; measured 3.5e-2
  EXPECT_NEAR(d.notch.radius, 50e-3, 1e-12);  // measured 0
  EXPECT_NEAR(d.stiffness.axial / 3.15e8, 1.0, 5e-13);  // measured 5.3e-14, about a tenth of the tolerance
}

TEST(NotchDesign, TitaniumMeetsTheSameStiffnessWithWiderNotches) {
  // With the lower modulus the notches get wider for the same stiffness, and the stress at a
  // given angle falls with E: SF 1.64 at R = 50 mm.
  const NotchDesign d = designNotchHinge(paperTarget(materialTi6Al4V()), kBounds);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_NEAR(d.safety_factor, 1.64, 0.005);  // figure as printed; measured 7.0e-4
  EXPECT_NEAR(d.stiffness.bending_x / 1.17e3, 1.0, 3e-15);  // measured 2.2e-16, about a tenth of the tolerance
  EXPECT_NEAR(d.stiffness.axial / 3.15e8, 1.0, 5e-13);  // measured 5.3e-14, about a tenth of the tolerance
  EXPECT_GT(d.notch.width, 0.05);
}

TEST(NotchDesign, DefaultTorsionAndShearComeFromTheTwentyMillimetreDesign) {
  // hinge_model.cc takes its assumed torsion (7.7e2 N·m/rad), shear (1.0e8 N/m) and throat
  // (6.0e-5 m²) from this design; it misses the safety factor, which the stress model's own
  // anchor (the paper's FEA) replaces.
  const NotchDesign d = designNotchHinge(paperTarget(material17_4PH()), {20e-3, 20e-3, 0.2e-3, 20e-3, 1e-3, 100e-3});
  EXPECT_FALSE(d.found);
  EXPECT_NEAR(d.notch.min_thickness * 1e3, 3.363, 0.001);  // figure as printed; measured 1.6e-4
  EXPECT_NEAR(d.notch.width * 1e3, 17.76, 0.01);  // figure as printed; measured 3.0e-3
  EXPECT_NEAR(d.stiffness.torsion, 772.3, 0.1);  // figure as printed; measured 4.3e-2
  EXPECT_NEAR(d.stiffness.shear_x, 1.032e8, 0.001e8);  // figure as printed; measured 1.6e4
  EXPECT_NEAR(d.notch.width * d.notch.min_thickness, 5.97e-5, 0.01e-5);  // figure as printed; measured 2.0e-8
}

TEST(NotchDesign, OneRadiusAgreesWithTheScanAndSaysWhatFails) {
  // At the radius the scan picks, the single-radius design is the same design.
  const NotchDesign best = designNotchHinge(paperTarget(materialTi6Al4V()), kBounds);
  const NotchDesign at = designNotchAtRadius(paperTarget(materialTi6Al4V()), kBounds, best.notch.radius);
  ASSERT_TRUE(at.found) << at.reason;
  EXPECT_EQ(at.notch.min_thickness, best.notch.min_thickness);
  EXPECT_EQ(at.safety_factor, best.safety_factor);
  // 17-4 PH at 20 mm: the stiffness is met (the default hinge's torsion comes from here) but
  // not the safety factor.
  const NotchDesign steel = designNotchAtRadius(paperTarget(material17_4PH()), kBounds, 20e-3);
  EXPECT_FALSE(steel.found);
  EXPECT_THAT(steel.reason, HasSubstr("below the required 1.4"));
  EXPECT_NEAR(steel.stiffness.torsion, 772.3, 0.1);  // figure as printed; measured 4.3e-2
  NotchDesignBounds thick = kBounds;
  thick.thickness_min = 10e-3;
  EXPECT_THAT(designNotchAtRadius(paperTarget(material17_4PH()), thick, 20e-3).reason,
              HasSubstr("axial-to-bending ratio at this radius"));
  EXPECT_THAT([&] { (void)designNotchAtRadius(paperTarget(material17_4PH()), kBounds, -1.0); },
              ::testing::ThrowsMessage<InvalidHinge>(::testing::HasSubstr("notch radius = -1 m: must be positive and finite")));
}

TEST(NotchDesign, ImpossibleBoundsSayWhy) {
  NotchDesignBounds thick = kBounds;
  thick.thickness_min = 10e-3;
  EXPECT_THAT(designNotchHinge(paperTarget(material17_4PH()), thick).reason,
              HasSubstr("no throat thickness within [0.01, 0.02] m gives the wanted axial-to-bending ratio"));
  NotchDesignBounds narrow = kBounds;
  narrow.width_min = 1e-5;
  narrow.width_max = 1e-4;
  EXPECT_THAT(designNotchHinge(paperTarget(material17_4PH()), narrow).reason,
              HasSubstr("the width it needs lies outside [1e-05, 0.0001] m"));
  NotchDesignBounds empty = kBounds;
  empty.radius_max = 0.5e-3;
  try {
    designNotchHinge(paperTarget(material17_4PH()), empty);
    FAIL();
  } catch (const InvalidHinge& e) {
    EXPECT_EQ(e.problems(), std::vector<std::string>{"radius bounds [0.001, 0.0005] m are empty"});
  }
}

}  // namespace
}  // namespace hexbench::hinge
