#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <tuple>

#include "hinge_model/hinge_geometry.h"
#include "hinge_model/notch_design.h"
#include "hinge_model/notch_flexure.h"
#include "hinge_model/quadrature.h"
#include "hinge_model/warping_torsion.h"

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

// Saint-Venant's warping function of a b × h rectangle, the series rectangleWarpingConstant sums
// in closed form, and its x and y derivatives, evaluated here term by term.
struct Warping {
  double omega = 0.0, d_dx = 0.0, d_dy = 0.0;
};
Warping rectangleWarping(double b, double h, double x, double y) {
  const double a = 0.5 * b, c = 0.5 * h;
  Warping w{-x * y, -y, -x};
  for (int n = 0; n < 60; ++n) {
    const double k = (2 * n + 1) * M_PI / (2.0 * c);
    const double A = 4.0 * (n % 2 == 0 ? 1.0 : -1.0) / (k * k * k * c);
    // sinh(kx)/cosh(ka) and cosh(kx)/cosh(ka) without overflow: |x| ≤ a.
    const double s = 0.5 * (std::exp(k * (x - a)) - std::exp(-k * (x + a))) / (0.5 * (1.0 + std::exp(-2.0 * k * a)));
    const double ch = 0.5 * (std::exp(k * (x - a)) + std::exp(-k * (x + a))) / (0.5 * (1.0 + std::exp(-2.0 * k * a)));
    w.omega += A * s * std::sin(k * y);
    w.d_dx += A * k * ch * std::sin(k * y);
    w.d_dy += A * k * s * std::cos(k * y);
  }
  return w;
}

// ∫∫ over the rectangle by Gauss–Legendre in 10 × 10 equal panels of 24 × 24 points.
template <typename F>
double overRectangle(double b, double h, F f) {
  static const GaussLegendre rule;
  double sum = 0.0;
  const int panels = 10;
  for (int i = 0; i < panels; ++i)
    for (int j = 0; j < panels; ++j) {
      const double x0 = -0.5 * b + b * i / panels, y0 = -0.5 * h + h * j / panels;
      for (int p = 0; p < GaussLegendre::kOrder; ++p)
        for (int q = 0; q < GaussLegendre::kOrder; ++q) {
          const double x = x0 + 0.5 * b / panels * (1.0 + rule.node[p]), y = y0 + 0.5 * h / panels * (1.0 + rule.node[q]);
          sum += rule.weight[p] * rule.weight[q] * 0.25 * b * h / (panels * panels) * f(x, y);
        }
    }
  return sum;
}

TEST(WarpingTorsion, TheRectangleWarpingFunctionGivesTheExactTorsionConstant) {
  // Checks the warping function itself, from which Γ is built: J = ∫(x² + y² + x·∂ω/∂y −
  // y·∂ω/∂x) dA must be the exact torsion constant, 0.1406·a⁴ for a square and 0.229·b·h³ at
  // b/h = 2 (Timoshenko & Goodier's table, three digits; measured within 1.6e-4 and 1.4e-3, the
  // latter the table's rounding of 0.2287). Then Γ = ∫ω² dA by the same quadrature against the
  // closed-form sum: measured 9.9e-10 and 1.3e-11 (this series' 60 terms); and the warping
  // constant does not depend on which side the series runs along.
  for (const auto& [b, h, exact] : {std::tuple{1.0, 1.0, 0.1406}, std::tuple{2.0, 1.0, 0.229 * 2.0}}) {
    const double J = overRectangle(b, h, [&](double x, double y) {
      const Warping w = rectangleWarping(b, h, x, y);
      return x * x + y * y + x * w.d_dy - y * w.d_dx;
    });
    EXPECT_NEAR(J / exact, 1.0, 2e-3) << b << " x " << h;
    const double gamma = overRectangle(b, h, [&](double x, double y) { return std::pow(rectangleWarping(b, h, x, y).omega, 2); });
    EXPECT_NEAR(rectangleWarpingConstant(b, h) / gamma, 1.0, 1e-8) << b << " x " << h;
  }
  for (const double ratio : {1.5, 3.0, 10.0})  // measured within 7.6e-13 (rounding in the sum at 1:10)
    EXPECT_NEAR(rectangleWarpingConstant(ratio, 1.0) / rectangleWarpingConstant(1.0, ratio), 1.0, 1e-11) << ratio;
  // A thin strip's b³h³/144 (measured 1 − 4.8e-4 at 1:100: the layer along the short sides).
  EXPECT_NEAR(rectangleWarpingConstant(1.0, 0.01) / (1e-6 / 144.0), 1.0, 5e-3);
  EXPECT_NEAR(rectangleWarpingConstant(1.0, 1.0) * 144.0, 0.01935, 1e-5);  // figure as printed; measured 0.0193539
}

TEST(WarpingTorsion, APrismaticBarHasTheClosedForm) {
  // Constant G·J and E·Γ with both ends' warping held: φ/T = (L − 2·tanh(μL/2)/μ)/(G·J), μ² =
  // G·J/(E·Γ). The finite differences are second order: measured 1.7e-7 at 4001 nodes for μL = 8;
  // a quarter of that at twice the nodes.
  const double GJ = 2.0, EG = 0.5, L = 4.0, mu = std::sqrt(GJ / EG);
  const double exact = (L - 2.0 * std::tanh(0.5 * mu * L) / mu) / GJ;
  const auto section = [&](double) { return TorsionSection{GJ, EG}; };
  const double coarse = std::abs(warpingRestrainedTwist(0.0, L, section) / exact - 1.0);
  const double fine = std::abs(warpingRestrainedTwist(0.0, L, section, 8001) / exact - 1.0);
  EXPECT_LT(coarse, 1.5e-6);
  EXPECT_NEAR(coarse / fine, 4.0, 0.1);
  // Towards free warping: at μL = 200 the held ends cost 1 % of Saint-Venant's L/(G·J), and the
  // boundary layers, 20 steps deep, are still resolved (measured 3.2e-6).
  const double EG_thin = GJ * L * L / (200.0 * 200.0), mu_thin = 200.0 / L;
  const double exact_thin = (L - 2.0 * std::tanh(0.5 * mu_thin * L) / mu_thin) / GJ;
  EXPECT_NEAR(warpingRestrainedTwist(0.0, L, [&](double) { return TorsionSection{GJ, EG_thin}; }) / exact_thin, 1.0, 3e-5);
}

TEST(WarpingTorsion, TheNotchIsStifferThanSaintVenantSaysByMoreTheThinnerItsThroat) {
  // Warping held by the blank stiffens a thin throat most: 14.3 times at t/R = 0.05 and 1.24
  // at 0.8 for the FEA tests' notch (R 5 mm, b 10 mm); docs/physics.md gives the FEA's.
  const Material m = material17_4PH();
  double previous = INFINITY;
  for (const double ratio : {0.05, 0.1, 0.2, 0.4, 0.8}) {
    const CircularNotch n{5e-3, ratio * 5e-3, 10e-3};
    const double gain = notchTorsionStiffness(n, m) / notchSaintVenantTorsionStiffness(n, m);
    EXPECT_GT(gain, 1.0);
    EXPECT_LT(gain, previous);
    if (ratio == 0.05) {
      EXPECT_NEAR(gain, 14.27, 0.01);  // figure as printed; measured 14.269
    }
    if (ratio == 0.8) {
      EXPECT_NEAR(gain, 1.243, 0.001);  // figure as printed; measured 1.2426
    }
    previous = gain;
  }
  // The finite differences on a notch held at x = ±R, default 4001 nodes against 32001 at t/R =
  // 0.05: measured 6.1e-7.
  const CircularNotch thin{5e-3, 0.25e-3, 10e-3};
  const auto section = [&](double x) {
    const double h = notchThickness(thin, x);
    return TorsionSection{m.shearModulus() * rectangleTorsionConstant(thin.width, h), m.youngs_modulus * rectangleWarpingConstant(thin.width, h)};
  };
  EXPECT_NEAR(warpingRestrainedTwist(-thin.radius, thin.radius, section) / warpingRestrainedTwist(-thin.radius, thin.radius, section, 32001),
              1.0, 6e-6);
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
  // throat; bent 2.5° its beam stress is at least 931 MPa (R = 50 mm, the bound), SF 1.18.
  // The paper's FEA hinge reaches 574 MPa, so its shape is not a pair of circular notches.
  const NotchDesign d = designNotchHinge(paperTarget(material17_4PH()), kBounds);
  EXPECT_FALSE(d.found);
  EXPECT_EQ(d.reason, "the best design in bounds reaches a safety factor of 1.18 at the stop, below the required 1.4");
  EXPECT_NEAR(d.stress_at_stop / 1e6, 931.5, 0.5);  // figure as printed; measured 4.1e-2
  EXPECT_NEAR(d.notch.radius, 50e-3, 1e-12);  // measured 0
  // The width is set by the axial target (measured 0) and the throat bisected to 1e-12 of itself
  // for the bending (measured 2.5e-13, the bending going as about t²).
  EXPECT_NEAR(d.stiffness.axial / 3.15e8, 1.0, 5e-15);
  EXPECT_NEAR(d.stiffness.bending_x / 1.17e3, 1.0, 3e-12);
}

TEST(NotchDesign, TitaniumMeetsTheSameStiffnessWithWiderNotches) {
  // With the lower modulus the notches get wider for the same stiffness, and the stress at a
  // given angle falls with E: SF 1.64 at R = 50 mm.
  const NotchDesign d = designNotchHinge(paperTarget(materialTi6Al4V()), kBounds);
  ASSERT_TRUE(d.found) << d.reason;
  EXPECT_NEAR(d.safety_factor, 1.64, 0.005);  // figure as printed; measured 2.4e-3
  EXPECT_NEAR(d.stiffness.bending_x / 1.17e3, 1.0, 3e-12);  // measured 3.0e-13 (the bisection's 1e-12 in the throat)
  EXPECT_NEAR(d.stiffness.axial / 3.15e8, 1.0, 5e-15);  // measured 2.2e-16
  EXPECT_GT(d.notch.width, 0.05);
}

TEST(NotchDesign, DefaultTorsionAndShearComeFromTheTwentyMillimetreDesign) {
  // hinge_model.cc takes its assumed torsion (7.7e2 N·m/rad), shear (1.0e8 N/m) and throat
  // (6.0e-5 m²) from the 20 mm design as it was before issue 27: t = 3.363 mm, b = 17.76 mm, its
  // bending each notch's own (without the other's stiff-axis share), its torsion Saint-Venant's
  // and its shear Timoshenko's alone. The design now, with the stiff-axis share in the bending,
  // is t = 3.506 mm, b = 17.28 mm; with the throat's warping held and its S-bending the earlier
  // notch gives 1196 N·m/rad and 3.43e7 N/m. It misses the safety factor either way, which the
  // stress model's own anchor (the paper's FEA) replaces.
  const NotchDesign d = designNotchHinge(paperTarget(material17_4PH()), {20e-3, 20e-3, 0.2e-3, 20e-3, 1e-3, 100e-3});
  EXPECT_FALSE(d.found);
  EXPECT_NEAR(d.notch.min_thickness * 1e3, 3.506, 0.001);  // figure as printed; measured 1.2e-4
  EXPECT_NEAR(d.notch.width * 1e3, 17.28, 0.01);  // figure as printed; measured 6.9e-4
  EXPECT_NEAR(d.stiffness.torsion, 1216.1, 0.1);  // figure as printed; measured 8.9e-3
  EXPECT_NEAR(d.stiffness.shear_x, 3.473e7, 0.001e7);  // figure as printed; measured 4.3e2
  const Material m = material17_4PH();
  const double G = m.shearModulus();
  const CircularNotch earlier{20e-3, 3.363e-3, 17.76e-3};
  EXPECT_NEAR(notchBendingStiffness(earlier, m) / 1.17e3, 1.0, 1e-3);  // rounded dimensions; measured 4.8e-5
  EXPECT_NEAR(0.5 * notchSaintVenantTorsionStiffness(earlier, m), 772.3, 0.1);  // figure as printed; measured 4.3e-2
  const double timoshenko = profileIntegral(earlier, [&](double h) { return 1.2 / (G * earlier.width * h); });
  EXPECT_NEAR(0.5 / timoshenko, 1.032e8, 0.001e8);  // figure as printed; measured 1.6e4
  EXPECT_NEAR(earlier.width * earlier.min_thickness, 5.97e-5, 0.01e-5);  // figure as printed; measured 2.7e-8
  const DiagonalStiffness now = notchHingeStiffness({earlier, earlier, m});
  EXPECT_NEAR(now.torsion, 1196.1, 0.1);  // figure as printed; measured 3.0e-2
  EXPECT_NEAR(now.shear_x, 3.428e7, 0.001e7);  // figure as printed; measured 1.0e3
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
  EXPECT_NEAR(steel.stiffness.torsion, 1216.1, 0.1);  // figure as printed; measured 8.9e-3
  NotchDesignBounds thick = kBounds;
  thick.thickness_min = 10e-3;
  EXPECT_THAT(designNotchAtRadius(paperTarget(material17_4PH()), thick, 20e-3).reason,
              HasSubstr("gives the wanted bending at the width the axial stiffness sets at this radius"));
  EXPECT_THAT([&] { (void)designNotchAtRadius(paperTarget(material17_4PH()), kBounds, -1.0); },
              ::testing::ThrowsMessage<InvalidHinge>(::testing::HasSubstr("notch radius = -1 m: must be positive and finite")));
}

TEST(NotchDesign, ImpossibleBoundsSayWhy) {
  NotchDesignBounds thick = kBounds;
  thick.thickness_min = 10e-3;
  EXPECT_THAT(designNotchHinge(paperTarget(material17_4PH()), thick).reason,
              HasSubstr("no throat thickness within [0.01, 0.02] m gives the wanted bending at the width the axial stiffness sets"));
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

// A stand-in for the FEA: the part's beam model with its bending made `softer` times as compliant
// (the FE of a thick notch is more compliant than the integrals) and the beam's throat stress
// times 1.05.
FeaHingeResult beamAsFea(const HingeGeometry& part, double softer, double stop_angle) {
  FeaHingeResult r;
  r.geometry = part;
  r.material = material17_4PH();
  r.compliance = beamCompliance(part, r.material);
  r.compliance(kBendX, kBendX) *= softer;
  r.stop_stress_x = 1.05 * beamPeakStress(part, r.material, stop_angle) / softer;
  r.stress_concentration_x = 1.05;
  r.convergence.push_back(FeaConvergence{"bending x stiffness", "N m/rad", {}, 2.0, 0.0, 1e-3, 0.0, true});
  return r;
}

TEST(NotchDesign, RefinedByFeaTheThroatMeetsTheBendingTarget) {
  const NotchDesignTarget target = paperTarget(material17_4PH());
  const NotchDesign design = designNotchAtRadius(target, kBounds, 20e-3);
  const double land = 5e-3;
  int calls = 0;
  const NotchFeaRefinement r = refineNotchByFea(design, target, kBounds, land, [&](const HingeGeometry& part) {
    ++calls;
    return beamAsFea(part, 1.2, target.stop_angle);
  });
  ASSERT_TRUE(r.converged) << r.reason;
  std::printf("refined in %d solves: throat %.4f -> %.4f mm\n", r.solves, design.notch.min_thickness * 1e3, r.part.throat * 1e3);
  EXPECT_EQ(r.solves, calls);
  EXPECT_LE(r.solves, 4);  // measured 2: 2.5 is near the exponent of this notch
  EXPECT_NEAR(r.bending_stiffness / target.bending_stiffness, 1.0, kFeaRefinementTolerance);
  // A softer part needs a thicker throat; the width stays the design's.
  EXPECT_GT(r.part.throat, design.notch.min_thickness);
  EXPECT_EQ(r.part.width, design.notch.width);
  EXPECT_NEAR(r.part.thickness, r.part.throat + 2.0 * r.part.radius, 1e-15);
  EXPECT_EQ(r.part.land, land);
  // What is reported is the last solve's, two parts in series for axial and torsion.
  const FeaHingeResult last = beamAsFea(r.part, 1.2, target.stop_angle);
  EXPECT_DOUBLE_EQ(r.bending_stiffness, 1.0 / (last.compliance(kBendX, kBendX) + last.compliance(kBendY, kBendY)));
  EXPECT_DOUBLE_EQ(r.axial_stiffness, 0.5 / last.compliance(kAxial, kAxial));
  EXPECT_DOUBLE_EQ(r.torsion_stiffness, 0.5 / last.compliance(kTorsion, kTorsion));
  EXPECT_DOUBLE_EQ(r.shear_stiffness, 1.0 / (last.compliance(kShearX, kShearX) + last.compliance(kShearY, kShearY)));
  EXPECT_DOUBLE_EQ(r.safety_factor, target.material.yield_strength / last.stop_stress_x);
  EXPECT_EQ(r.error, 1e-3);
}

TEST(NotchDesign, ARefinementThatCannotMeetTheTargetSaysSo) {
  const NotchDesignTarget target = paperTarget(material17_4PH());
  const NotchDesign design = designNotchAtRadius(target, kBounds, 20e-3);
  // An "FEA" whose bending does not follow the throat never gets there.
  const auto stuck = [&](const HingeGeometry& part) {
    FeaHingeResult fea = beamAsFea(part, 1.0, target.stop_angle);
    fea.compliance(kBendX, kBendX) = 1.0 / 500.0;
    fea.compliance(kBendY, kBendY) = 0.0;
    return fea;
  };
  const NotchFeaRefinement r = refineNotchByFea(design, target, kBounds, 5e-3, stuck, 3);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.solves, 3);
  EXPECT_THAT(r.reason, HasSubstr("did not meet the target 1170 N·m/rad within 0.5 % in 3 solves (the last: 500 N·m/rad"));
  EXPECT_EQ(r.bending_stiffness, 0.0);
  // Given more solves, the throat leaves the bounds (20 mm) first: it grows by (1170/500)^(1/2.5)
  // a step, from 3.506 mm: 19.3 mm at the sixth solve, 27.1 mm after it.
  const NotchFeaRefinement out = refineNotchByFea(design, target, kBounds, 5e-3, stuck);
  EXPECT_FALSE(out.converged);
  EXPECT_EQ(out.solves, 6);
  EXPECT_THAT(out.reason, HasSubstr("outside the thickness bounds [0.2 mm, 20 mm]"));
  // A part the FEA refuses (over its node limit), and one whose own error is too large to say.
  const NotchFeaRefinement refused = refineNotchByFea(design, target, kBounds, 5e-3, [&](const HingeGeometry&) -> FeaHingeResult {
    throw InvalidHinge({"the single notch at FEA level 5 would need about 1e+06 nodes"});
  });
  EXPECT_FALSE(refused.converged);
  EXPECT_EQ(refused.solves, 0);
  EXPECT_THAT(refused.reason, HasSubstr("the FEA refuses the part at a throat of 3.5059 mm: invalid hinge model"));
  const NotchFeaRefinement coarse = refineNotchByFea(design, target, kBounds, 5e-3, [&](const HingeGeometry& part) {
    FeaHingeResult fea = beamAsFea(part, 1.2, target.stop_angle);
    fea.convergence[0].error = 0.02;
    return fea;
  });
  EXPECT_FALSE(coarse.converged);
  EXPECT_THAT(coarse.reason, HasSubstr("its own discretisation error there (2 %) is not within the 0.5 % asked"));
  EXPECT_THAT([&] { (void)refineNotchByFea(design, target, kBounds, 5e-3, [](const HingeGeometry&) { return FeaHingeResult{}; }, 0); },
              ::testing::ThrowsMessage<InvalidHinge>(HasSubstr("max solves = 0: at least 1")));
  EXPECT_THAT([&] { (void)refineNotchByFea(NotchDesign{}, target, kBounds, 5e-3, [](const HingeGeometry&) { return FeaHingeResult{}; }); },
              ::testing::ThrowsMessage<InvalidHinge>(HasSubstr("a design without a notch cannot be refined by FEA")));
  EXPECT_THAT([&] { (void)refineNotchByFea(design, target, kBounds, 0.0, [](const HingeGeometry&) { return FeaHingeResult{}; }); },
              ::testing::ThrowsMessage<InvalidHinge>(HasSubstr("land = 0 m: must be positive and finite")));
}

}  // namespace
}  // namespace hexbench::hinge
