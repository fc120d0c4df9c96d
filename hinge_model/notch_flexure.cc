// Tests: tests/hinge_model/notch_test.cc (CircularNotch).
#include "hinge_model/notch_flexure.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "hinge_model/quadrature.h"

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
  static const GaussLegendre rule;
  // x = R·sin φ removes the square-root end behaviour: dx = R·cos φ dφ. The integrand is even
  // in φ and peaks at the throat with a width of about √(t/R) rad, so [0, π/2] is cut into
  // panels that double in size from that width outward, each integrated with 24 points.
  const auto g = [&](double phi) {
    return f(n.min_thickness + 2.0 * n.radius * (1.0 - std::cos(phi))) * n.radius * std::cos(phi);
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

double notchShearStiffness(const CircularNotch& n, const Material& m) {
  validate(n);
  const double G = m.shearModulus();
  return 1.0 / profileIntegral(n, [&](double h) { return 1.2 / (G * n.width * h); });
}

double rectangleTorsionConstant(double b, double h) {
  const double long_side = std::max(b, h), short_side = std::min(b, h);
  const double r = short_side / long_side;
  return (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0)) * long_side * short_side * short_side * short_side;
}

double notchTorsionStiffness(const CircularNotch& n, const Material& m) {
  validate(n);
  const double G = m.shearModulus();
  return 1.0 / profileIntegral(n, [&](double h) { return 1.0 / (G * rectangleTorsionConstant(n.width, h)); });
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
  auto series = [](double a, double b) { return 1.0 / (1.0 / a + 1.0 / b); };
  DiagonalStiffness k;
  k.bending_x = notchBendingStiffness(h.first, h.material);
  k.bending_y = notchBendingStiffness(h.second, h.material);
  k.axial = series(notchAxialStiffness(h.first, h.material), notchAxialStiffness(h.second, h.material));
  k.torsion = series(notchTorsionStiffness(h.first, h.material), notchTorsionStiffness(h.second, h.material));
  const double shear = series(notchShearStiffness(h.first, h.material), notchShearStiffness(h.second, h.material));
  k.shear_x = k.shear_y = shear;
  return k;
}

}  // namespace hexbench::hinge
