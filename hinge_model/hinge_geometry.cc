// Tests: tests/hinge_model/hinge_geometry_test.cc.
#include "hinge_model/hinge_geometry.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "common/text.h"
#include "common/units.h"
#include "hinge_model/notch_flexure.h"
#include "hinge_model/quadrature.h"
#include "hinge_model/warping_torsion.h"

namespace hexbench::hinge {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Cowper's shear coefficients (1966): a rectangle's 10(1+ν)/(12+11ν), a circle's 6(1+ν)/(7+6ν),
// the latter taken for a rod's cut sections too.
double shearCoefficient(const HingeGeometry& g, double nu) {
  return g.round() ? 6.0 * (1.0 + nu) / (7.0 + 6.0 * nu) : rectangleShearCoefficient(nu);
}

std::string mm(double metres) { return formatNumber(metres / units::kMm, 6) + " mm"; }

// The notch's thickness at z, from the notch centred at zc; infinite outside it.
double notchThicknessAt(const HingeGeometry& g, double zc, double z) {
  const double u = z - zc;
  if (std::abs(u) >= g.radius) return kInfinity;
  return g.throat + 2.0 * g.radius - 2.0 * std::sqrt(g.radius * g.radius - u * u);
}

const GaussLegendre& rule() {
  static const GaussLegendre r;
  return r;
}

// ∫_a^b f by 24-point Gauss–Legendre.
double gauss(double a, double b, const std::function<double(double)>& f) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int i = 0; i < GaussLegendre::kOrder; ++i) sum += rule().weight[i] * f(mid + half * rule().node[i]);
  return half * sum;
}

// Section integrals of a rod of radius r cut to |y| ≤ c and |x| ≤ e: y = r·sin φ, so that the
// circle's edge, where the width has no derivative, is smooth in φ; split where |x| ≤ e starts
// to bind.
HingeSection rodSection(double r, double c, double e) {
  HingeSection s;
  double xy_squared = 0.0;  // ∫x²y² dA
  const double phi_max = std::asin(std::min(1.0, c / r));
  const double phi_kink = e >= r ? 0.0 : std::acos(e / r);  // below it |x| ≤ e binds
  const auto add = [&](double a, double b) {
    if (!(b > a)) return;
    s.area += gauss(a, b, [&](double phi) { return 2.0 * 2.0 * std::min(e, r * std::cos(phi)) * r * std::cos(phi); });
    s.inertia_x += gauss(a, b, [&](double phi) {
      const double y = r * std::sin(phi);
      return 2.0 * y * y * 2.0 * std::min(e, r * std::cos(phi)) * r * std::cos(phi);
    });
    s.inertia_y += gauss(a, b, [&](double phi) {
      const double w = 2.0 * std::min(e, r * std::cos(phi));
      return 2.0 * w * w * w / 12.0 * r * std::cos(phi);
    });
    xy_squared += gauss(a, b, [&](double phi) {
      const double y = r * std::sin(phi), w = 2.0 * std::min(e, r * std::cos(phi));
      return 2.0 * y * y * w * w * w / 12.0 * r * std::cos(phi);
    });
  };
  add(0.0, std::min(phi_kink, phi_max));
  add(std::max(phi_kink, 0.0), phi_max);
  // Saint-Venant's approximation J ≈ A⁴ / (4π² I_p): exact for a circle, 0.3/(1/3) of a thin strip.
  const double polar = s.inertia_x + s.inertia_y;
  s.torsion_constant = std::pow(s.area, 4) / (4.0 * units::kPi * units::kPi * polar);
  s.extent_y = 2.0 * std::min(c, r);
  s.extent_x = 2.0 * std::min(e, r);
  // Γ: a thin strip's warping function is −xy, so Γ ≈ ∫x²y² dA, reduced for a thick section as a
  // rectangle of the same extents is (its Γ over (b·h)³/144): an approximation for the cut rod,
  // within 4.3 % of the FEA in the tests' rod's torsion. An uncut circle does not warp: Γ = 0.
  const bool cut = c < r || e < r;
  s.warping_constant = cut ? xy_squared * rectangleWarpingConstant(s.extent_x, s.extent_y) / (std::pow(s.extent_x * s.extent_y, 3) / 144.0)
                           : 0.0;
  return s;
}

HingeSection rectangleSection(double along_x, double along_y) {
  HingeSection s;
  s.area = along_x * along_y;
  s.inertia_x = along_x * std::pow(along_y, 3) / 12.0;
  s.inertia_y = along_y * std::pow(along_x, 3) / 12.0;
  s.torsion_constant = rectangleTorsionConstant(along_x, along_y);
  s.warping_constant = rectangleWarpingConstant(along_x, along_y);
  s.extent_x = along_x;
  s.extent_y = along_y;
  return s;
}

// The quadrature points and weights of ∫ dz over the blank's length: each notch by
// z − zc = R·sin φ in panels that double from the throat's width √(t/R) outward (as
// profileIntegral), the straight parts by Gauss.
void lengthQuadrature(const HingeGeometry& g, const std::function<void(double z, double weight)>& add) {
  const auto straight = [&](double a, double b) {
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int i = 0; i < GaussLegendre::kOrder; ++i) add(mid + half * rule().node[i], half * rule().weight[i]);
  };
  double z = -0.5 * g.length();
  for (const double zc : g.notchCentres()) {
    straight(z, zc - g.radius);
    const double end = 0.5 * units::kPi;
    double lower = 0.0, upper = std::min(end, 0.25 * std::sqrt(g.throat / g.radius));
    while (lower < end) {
      const double half = 0.5 * (upper - lower), mid = 0.5 * (upper + lower);
      for (int i = 0; i < GaussLegendre::kOrder; ++i) {
        const double phi = mid + half * rule().node[i];
        for (const double sign : {-1.0, 1.0}) add(zc + sign * g.radius * std::sin(phi), half * rule().weight[i] * g.radius * std::cos(phi));
      }
      lower = upper;
      upper = std::min(end, 2.0 * upper);
    }
    z = zc + g.radius;
  }
  straight(z, 0.5 * g.length());
}

}  // namespace

double HingeGeometry::length() const {
  if (plain()) return 2.0 * land;
  return 2.0 * land + 2.0 * radius + (twoAxis() ? notch_distance : 0.0);
}

std::vector<double> HingeGeometry::notchCentres() const {
  if (plain()) return {};
  if (!twoAxis()) return {0.0};
  return {-0.5 * notch_distance, 0.5 * notch_distance};
}

double HingeGeometry::thinnestAboutX() const { return plain() ? 0.0 : notchCentres().front(); }
double HingeGeometry::thinnestAboutY() const { return plain() ? 0.0 : notchCentres().back(); }

double HingeGeometry::smallerSide() const {
  return kind == Kind::kSingleNotch || kind == Kind::kPlainPrism ? std::min(width, thickness) : thickness;
}

const char* HingeGeometry::kindName() const {
  switch (kind) {
    case Kind::kSingleNotch: return "single notch";
    case Kind::kTwoAxisRod: return "two-axis rod";
    case Kind::kTwoAxisSquare: return "two-axis square bar";
    case Kind::kPlainPrism: return "plain prism";
    case Kind::kPlainCylinder: return "plain cylinder";
  }
  return "hinge";
}

std::vector<std::string> geometryProblems(const HingeGeometry& g) {
  std::vector<std::string> problems;
  const auto positive = [&](const char* name, double value) {
    if (std::isfinite(value) && value > 0.0) return true;
    problems.push_back(std::string(name) + " = " + mm(value) + ": must be positive");
    return false;
  };
  const std::string blank = g.round() ? "diameter" : g.twoAxis() ? "side" : "thickness";
  const bool has_width = g.kind == HingeGeometry::Kind::kSingleNotch || g.kind == HingeGeometry::Kind::kPlainPrism;
  if (g.plain()) {
    positive(blank.c_str(), g.thickness);
    if (has_width) positive("width", g.width);
    positive("land", g.land);
    return problems;
  }
  const bool dimensions = positive("radius", g.radius) & positive("throat", g.throat) & positive(blank.c_str(), g.thickness) &
                          (!has_width || positive("width", g.width));
  positive("land", g.land);
  if (!dimensions) return problems;
  if (g.throat >= g.thickness)
    problems.push_back("throat = " + mm(g.throat) + ": must be thinner than the blank's " + blank + " " + mm(g.thickness));
  // Cylinders centred at ±(t/2 + R) reach the blank's side only when it is within t/2 + R.
  if (g.thickness > g.throat + 2.0 * g.radius + 1e-12)
    problems.push_back(blank + " = " + mm(g.thickness) + ": more than throat + 2 radius = " + mm(g.throat + 2.0 * g.radius) +
                       ", so the cut would leave a hole, not a notch open to the side");
  if (g.twoAxis() && !(g.notch_distance >= 2.0 * g.radius))
    problems.push_back("notch distance = " + mm(g.notch_distance) + ": the notches cross; at least 2 radius = " +
                       mm(2.0 * g.radius) + " between their centres");
  return problems;
}

void validate(const HingeGeometry& g) {
  const std::vector<std::string> problems = geometryProblems(g);
  if (!problems.empty()) throw InvalidHinge(problems);
}

HingeSection hingeSection(const HingeGeometry& g, double z) {
  if (g.kind == HingeGeometry::Kind::kPlainPrism) return rectangleSection(g.width, g.thickness);
  if (g.kind == HingeGeometry::Kind::kPlainCylinder) return rodSection(0.5 * g.thickness, 0.5 * g.thickness, 0.5 * g.thickness);
  const std::vector<double> centres = g.notchCentres();
  if (!g.twoAxis()) return rectangleSection(g.width, std::min(g.thickness, notchThicknessAt(g, centres[0], z)));
  // The first notch thins the blank in y, the second in x.
  const double along_y = std::min(g.thickness, notchThicknessAt(g, centres[0], z));
  const double along_x = std::min(g.thickness, notchThicknessAt(g, centres[1], z));
  if (g.kind == HingeGeometry::Kind::kTwoAxisSquare) return rectangleSection(along_x, along_y);
  return rodSection(0.5 * g.thickness, 0.5 * along_y, 0.5 * along_x);
}

double partVolume(const HingeGeometry& g) {
  double volume = 0.0;
  lengthQuadrature(g, [&](double z, double weight) { volume += weight * hingeSection(g, z).area; });
  return volume;
}

Matrix6d beamCompliance(const HingeGeometry& g, const Material& m) {
  validate(g);
  const double E = m.youngs_modulus, G = m.shearModulus(), kappa = shearCoefficient(g, m.poisson_ratio);
  Matrix6d C = Matrix6d::Zero();
  lengthQuadrature(g, [&](double z, double weight) {
    // The section's resultants from a unit wrench at O (statics): Mx(z) = Mx + z·Fy,
    // My(z) = My − z·Fx; torque, shears and axial force as applied.
    const Matrix6d B = wrenchAtSection(z);
    const HingeSection s = hingeSection(g, z);
    Vector6d flexibility;
    flexibility << 1.0 / (E * s.inertia_x), 1.0 / (E * s.inertia_y), 1.0 / (G * s.torsion_constant),
        1.0 / (kappa * G * s.area), 1.0 / (kappa * G * s.area), 1.0 / (E * s.area);
    C += weight * B.transpose() * flexibility.asDiagonal() * B;
  });
  // Torsion with the sections' warping held at both end faces (the clamp and the tie), each
  // notch's throat held by the thick blank beside it (warping_torsion.h).
  C(kTorsion, kTorsion) = warpingRestrainedTwist(-0.5 * g.length(), 0.5 * g.length(), [&](double z) {
    const HingeSection s = hingeSection(g, z);
    return TorsionSection{G * s.torsion_constant, E * s.warping_constant};
  });
  return C;
}

double beamPeakStress(const HingeGeometry& g, const Material& m, double angle) {
  const Matrix6d C = beamCompliance(g, m);
  const double moment = angle / C(kBendX, kBendX);
  const HingeSection throat = hingeSection(g, g.thinnestAboutX());
  return moment * 0.5 * throat.extent_y / throat.inertia_x;
}

}  // namespace hexbench::hinge
