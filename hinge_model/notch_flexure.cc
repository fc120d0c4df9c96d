// Tests: tests/hinge_model/notch_test.cc (CircularNotch).
#include "hinge_model/notch_flexure.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/units.h"
#include <Eigen/LU>

#include "hinge_model/quadrature.h"
#include "hinge_model/warping_torsion.h"

namespace hexbench::hinge {

void validate(const CircularNotch& n) {
  std::vector<std::string> problems;
  auto positive = [&](const char* name, double value) {
    if (!(std::isfinite(value) && value > 0.0))
      problems.push_back(std::string("notch ") + name + " = " + formatNumber(value) + " m: must be positive and finite");
  };
  positive("radius", n.radius);
  positive("minimum thickness", n.min_thickness);
  positive("width", n.width);
  if (!problems.empty()) throw InvalidHinge(problems);
}

double notchThickness(const CircularNotch& n, double x) {
  return n.min_thickness + 2.0 * n.radius - 2.0 * std::sqrt(std::max(0.0, n.radius * n.radius - x * x));
}

double profileIntegral(const CircularNotch& n, const std::function<double(double)>& f) {
  return profileIntegralAt(n, [&](double, double h) { return f(h); });
}

double profileIntegralAt(const CircularNotch& n, const std::function<double(double x, double h)>& f) {
  static const GaussLegendre rule;
  // x = R·sin φ removes the square-root end behaviour: dx = R·cos φ dφ. The integrand is even
  // in φ and peaks at the throat with a width of about √(t/R) rad, so [0, π/2] is cut into
  // panels that double in size from that width outward, each integrated with 24 points.
  // Even in x, so the integral over [−R, R] is twice that over [0, R].
  const auto g = [&](double phi) {
    return f(n.radius * std::sin(phi), n.min_thickness + 2.0 * n.radius * (1.0 - std::cos(phi))) * n.radius * std::cos(phi);
  };
  const double end = 0.5 * units::kPi;
  double lower = 0.0;
  double upper = std::min(end, 0.25 * std::sqrt(n.min_thickness / n.radius));
  double sum = 0.0;
  while (lower < end) {
    const double half = 0.5 * (upper - lower), mid = 0.5 * (upper + lower);
    for (int i = 0; i < GaussLegendre::kOrder; ++i) sum += rule.weight[i] * half * g(mid + half * rule.node[i]);
    lower = upper;
    upper = std::min(end, 2.0 * upper);
  }
  return 2.0 * sum;
}

double notchBendingStiffness(const CircularNotch& n, const Material& m) {
  validate(n);
  // Paros & Weisbord (1965), exact: with s = R/t,
  // θ/M = 12/(E·b·R²) · [2s³(6s² + 4s + 1)/((2s + 1)(4s + 1)²)
  //                      + 12s⁴(2s + 1)/(4s + 1)^(5/2) · arctan √(4s + 1)]
  const double s = n.radius / n.min_thickness;
  const double q = 4.0 * s + 1.0;
  const double bracket = 2.0 * s * s * s * (6.0 * s * s + 4.0 * s + 1.0) / ((2.0 * s + 1.0) * q * q) +
                         12.0 * s * s * s * s * (2.0 * s + 1.0) / std::pow(q, 2.5) * std::atan(std::sqrt(q));
  const double compliance = 12.0 / (m.youngs_modulus * n.width * n.radius * n.radius) * bracket;
  return 1.0 / compliance;
}

double notchAxialStiffness(const CircularNotch& n, const Material& m) {
  validate(n);
  // ∫ dx/(E·b·h) in closed form (same substitution as Paros & Weisbord), s = R/t:
  // δ/F = 1/(E·b) · [2(2s + 1)/√(4s + 1) · arctan √(4s + 1) − π/2]
  const double s = n.radius / n.min_thickness;
  const double q = 4.0 * s + 1.0;
  const double compliance = (2.0 * (2.0 * s + 1.0) / std::sqrt(q) * std::atan(std::sqrt(q)) - 0.5 * units::kPi) /
                            (m.youngs_modulus * n.width);
  return 1.0 / compliance;
}

double rectangleShearCoefficient(double nu) { return 10.0 * (1.0 + nu) / (12.0 + 11.0 * nu); }

namespace {

// The compliance of the notch at its centre to a force across it, along its thin direction
// (`across_throat`) or along its width: the S-bending of the sections under the moment V·x, and
// their shear.
double shearCompliance(const CircularNotch& n, const Material& m, bool across_throat) {
  const double E = m.youngs_modulus, kGA = rectangleShearCoefficient(m.poisson_ratio) * m.shearModulus() * n.width;
  return profileIntegralAt(n, [&](double x, double h) {
    const double inertia = across_throat ? n.width * h * h * h / 12.0 : h * n.width * n.width * n.width / 12.0;
    return x * x / (E * inertia) + 1.0 / (kGA * h);
  });
}

}  // namespace

double notchShearStiffness(const CircularNotch& n, const Material& m) {
  validate(n);
  return 1.0 / shearCompliance(n, m, true);
}

double rectangleTorsionConstant(double b, double h) {
  const double long_side = std::max(b, h), short_side = std::min(b, h);
  const double r = short_side / long_side;
  return (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0)) * long_side * short_side * short_side * short_side;
}

double notchTorsionStiffness(const CircularNotch& n, const Material& m) {
  validate(n);
  const double E = m.youngs_modulus, G = m.shearModulus();
  const auto section = [&](double x) {
    const double h = notchThickness(n, x);
    return TorsionSection{G * rectangleTorsionConstant(n.width, h), E * rectangleWarpingConstant(n.width, h)};
  };
  // The blank either side, b × (t + 2R), holds the throat's warping as far as it can itself: a
  // long blank beyond x = ±R, whose own free twist is left out.
  const TorsionEnd blank = TorsionEnd::blank(section(n.radius));
  return 1.0 / warpingRestrainedTwist(-n.radius, n.radius, section, 4001, blank, blank);
}

double notchSaintVenantTorsionStiffness(const CircularNotch& n, const Material& m) {
  validate(n);
  const double G = m.shearModulus();
  return 1.0 / profileIntegral(n, [&](double h) { return 1.0 / (G * rectangleTorsionConstant(n.width, h)); });
}

double notchStiffAxisCompliance(const CircularNotch& n, const Material& m) {
  validate(n);
  return profileIntegral(n, [&](double h) { return 12.0 / (m.youngs_modulus * h * n.width * n.width * n.width); });
}

Matrix6d notchCompliance(const CircularNotch& n, const Material& m) {
  validate(n);
  Vector6d c;
  c << 1.0 / notchBendingStiffness(n, m),
      notchStiffAxisCompliance(n, m),
      1.0 / notchTorsionStiffness(n, m), shearCompliance(n, m, false), shearCompliance(n, m, true),
      1.0 / notchAxialStiffness(n, m);
  return c.asDiagonal();
}

double rectangleTorsionModulus(double b, double h) {
  const double a = 0.5 * std::max(b, h), c = 0.5 * std::min(b, h);
  const double r = c / a;
  const double shape = 1.0 + r * (0.6095 + r * (0.8865 + r * (-1.8023 + r * 0.9100)));
  return 8.0 * a * c * c / (3.0 * shape);
}

double notchPeakStress(const CircularNotch& n, const Material& m, double angle) {
  return 6.0 * notchBendingStiffness(n, m) * std::abs(angle) / (n.width * n.min_thickness * n.min_thickness);
}

StressParameters notchStressParameters(const CircularNotch& n, const Material& m, double angle) {
  validate(n);
  if (!(std::isfinite(angle) && angle > 0.0))
    throw InvalidHinge({"stress anchor angle = " + formatNumber(angle) + " rad: must be positive and finite"});
  StressParameters s;
  s.anchor_angle = angle;
  s.anchor_stress = notchPeakStress(n, m, angle);
  s.anchor_youngs_modulus = m.youngs_modulus;
  s.throat_area = n.width * n.min_thickness;
  s.torsion_section_modulus = rectangleTorsionModulus(n.width, n.min_thickness);
  return s;
}

DiagonalStiffness notchHingeStiffness(const NotchHinge& h) {
  const Matrix6d first = notchCompliance(h.first, h.material), second = notchCompliance(h.second, h.material);
  // The second notch is the first turned a quarter about z: its x and y swap.
  DiagonalStiffness k;
  k.bending_x = 1.0 / (first(kBendX, kBendX) + second(kBendY, kBendY));
  k.bending_y = 1.0 / (second(kBendX, kBendX) + first(kBendY, kBendY));
  k.torsion = 1.0 / (first(kTorsion, kTorsion) + second(kTorsion, kTorsion));
  k.shear_x = 1.0 / (first(kShearX, kShearX) + second(kShearY, kShearY));
  k.shear_y = 1.0 / (first(kShearY, kShearY) + second(kShearX, kShearX));
  k.axial = 1.0 / (first(kAxial, kAxial) + second(kAxial, kAxial));
  return k;
}

Matrix6d notchHingeCompliance(const NotchHinge& h, double d) {
  if (!(std::isfinite(d) && (d == 0.0 || d >= h.first.radius + h.second.radius)))
    throw InvalidHinge({"notch distance = " + formatNumber(d) + " m: must be 0 (both notches at the centre) or at least the two radii, " +
                        formatNumber(h.first.radius + h.second.radius) + " m (notches that do not cross)"});
  Matrix6d second = notchCompliance(h.second, h.material);
  // The quarter turn about z: x → y, y → −x; a diagonal compliance only swaps its x and y terms.
  std::swap(second(kBendX, kBendX), second(kBendY, kBendY));
  std::swap(second(kShearX, kShearX), second(kShearY, kShearY));
  const Matrix6d B_first = wrenchAtSection(-0.5 * d), B_second = wrenchAtSection(0.5 * d);
  return B_first.transpose() * notchCompliance(h.first, h.material) * B_first + B_second.transpose() * second * B_second;
}

HingeStiffness notchHingeStiffnessMatrix(const NotchHinge& h, double d) {
  if (d == 0.0) return HingeStiffness::diagonal(notchHingeStiffness(h));  // the same, without rounding's couplings
  return HingeStiffness::fromMatrix(notchHingeCompliance(h, d).inverse());
}

}  // namespace hexbench::hinge
