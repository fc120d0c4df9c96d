// Tests: tests/hinge_model/notch_test.cc (NotchDesign, beside the notch model it inverts).
#include "hinge_model/notch_design.h"

#include <algorithm>
#include <cmath>

namespace hexbench::hinge {
namespace {


void check(const NotchDesignTarget& t, const NotchDesignBounds& b) {
  std::vector<std::string> problems;
  auto positive = [&](const char* name, double value) {
    if (!(std::isfinite(value) && value > 0.0))
      problems.push_back(std::string(name) + " = " + formatNumber(value) + ": must be positive and finite");
  };
  positive("target bending stiffness", t.bending_stiffness);
  positive("target axial stiffness", t.axial_stiffness);
  positive("stop angle", t.stop_angle);
  positive("required safety factor", t.required_safety);
  auto range = [&](const char* name, double lo, double hi) {
    positive((std::string(name) + " minimum").c_str(), lo);
    if (!(hi >= lo)) problems.push_back(std::string(name) + " bounds [" + formatNumber(lo) + ", " + formatNumber(hi) + "] m are empty");
  };
  range("radius", b.radius_min, b.radius_max);
  range("thickness", b.thickness_min, b.thickness_max);
  range("width", b.width_min, b.width_max);
  if (!problems.empty()) throw InvalidHinge(problems);
}

// The notch's compliances at unit width: bending about its axis and about its stiff one (the
// hinge's bending is the first notch's about x in series with the second's about its stiff axis),
// and axial. At width b they are these over b, b³ and b.
struct UnitWidth {
  double bending = 0.0, stiff_axis = 0.0, axial = 0.0;
};
UnitWidth unitWidth(double radius, double thickness, const Material& m) {
  const CircularNotch n{radius, thickness, 1.0};
  // notchCompliance's terms, not notchCompliance itself: its torsion costs a solve per throat.
  return {1.0 / notchBendingStiffness(n, m), notchStiffAxisCompliance(n, m), 1.0 / notchAxialStiffness(n, m)};
}

// The width that gives the axial target with two notches in series, and the hinge's bending
// stiffness at that width, for a throat.
double widthFor(const UnitWidth& c, const NotchDesignTarget& target) { return 2.0 * target.axial_stiffness * c.axial; }
double bendingAt(const UnitWidth& c, double b) { return 1.0 / (c.bending / b + c.stiff_axis / (b * b * b)); }

// The throat and width at one radius, or which condition fails there.
enum class AtRadius { kNoRatio, kWidthOutside, kDesign };

AtRadius solveAtRadius(const NotchDesignTarget& target, const NotchDesignBounds& bounds, double radius,
                       NotchDesign& design) {
  // With the width set by the axial target, the bending grows with the throat (about as t²: the
  // bending as b·t^2.5, the width as t^−0.5) until the width, shrinking, makes the other notch's
  // stiff axis soft: then it falls again. The thinnest throat that meets the bending target is the
  // design: found on a log grid of the bounds, then bisected.
  const auto excess = [&](double t) {
    const UnitWidth c = unitWidth(radius, t, target.material);
    return bendingAt(c, widthFor(c, target)) - target.bending_stiffness;
  };
  constexpr int kGrid = 64;
  double lo = bounds.thickness_min, hi = lo;
  bool bracketed = false;
  for (int k = 1; k < kGrid && !bracketed; ++k) {
    lo = hi;
    hi = bounds.thickness_min * std::pow(bounds.thickness_max / bounds.thickness_min, k / double(kGrid - 1));
    bracketed = excess(lo) <= 0.0 && excess(hi) >= 0.0;
  }
  if (!bracketed) return AtRadius::kNoRatio;
  for (int i = 0; i < 200 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  const double thickness = 0.5 * (lo + hi);
  const double width = widthFor(unitWidth(radius, thickness, target.material), target);
  if (width < bounds.width_min || width > bounds.width_max) return AtRadius::kWidthOutside;
  design.notch = {radius, thickness, width};
  design.stress_at_stop = notchPeakStress(design.notch, target.material, target.stop_angle);
  design.safety_factor = target.material.yield_strength / design.stress_at_stop;
  return AtRadius::kDesign;
}

std::string noRatioReason(const NotchDesignBounds& bounds, const std::string& where) {
  return "no throat thickness within [" + formatNumber(bounds.thickness_min) + ", " +
         formatNumber(bounds.thickness_max) + "] m gives the wanted bending at the width the axial stiffness sets " + where;
}

std::string widthReason(const NotchDesignBounds& bounds) {
  return "the stiffness ratio is reachable but the width it needs lies outside [" + formatNumber(bounds.width_min) +
         ", " + formatNumber(bounds.width_max) + "] m";
}

// found, or the safety-factor shortfall, and the stiffness of the design.
void conclude(const NotchDesignTarget& target, const std::string& which, NotchDesign& design) {
  if (design.safety_factor < target.required_safety)
    design.reason = which + " reaches a safety factor of " + formatNumber(design.safety_factor, 3) +
                    " at the stop, below the required " + formatNumber(target.required_safety, 3);
  else
    design.found = true;
  design.stiffness = notchHingeStiffness({design.notch, design.notch, target.material});
}

}  // namespace

NotchDesign designNotchHinge(const NotchDesignTarget& target, const NotchDesignBounds& bounds) {
  check(target, bounds);
  NotchDesign best;
  int ratio_reached = 0, width_fits = 0;
  constexpr int kRadii = 400;
  for (int k = 0; k < kRadii; ++k) {
    const double radius = bounds.radius_min *
                          std::pow(bounds.radius_max / bounds.radius_min, k / double(kRadii - 1));
    NotchDesign candidate;
    const AtRadius outcome = solveAtRadius(target, bounds, radius, candidate);
    if (outcome == AtRadius::kNoRatio) continue;
    ++ratio_reached;
    if (outcome == AtRadius::kWidthOutside) continue;
    ++width_fits;
    if (candidate.safety_factor > best.safety_factor) best = candidate;
  }
  if (ratio_reached == 0)
    best.reason = noRatioReason(bounds, "for any radius in bounds");
  else if (width_fits == 0)
    best.reason = widthReason(bounds);
  else
    conclude(target, "the best design in bounds", best);
  return best;
}

NotchDesign designNotchAtRadius(const NotchDesignTarget& target, const NotchDesignBounds& bounds, double radius) {
  check(target, bounds);
  if (!(std::isfinite(radius) && radius > 0.0))
    throw InvalidHinge({"notch radius = " + formatNumber(radius) + " m: must be positive and finite"});
  NotchDesign design;
  switch (solveAtRadius(target, bounds, radius, design)) {
    case AtRadius::kNoRatio:
      design.reason = noRatioReason(bounds, "at this radius");
      break;
    case AtRadius::kWidthOutside:
      design.reason = widthReason(bounds);
      break;
    case AtRadius::kDesign:
      conclude(target, "the design at this radius", design);
      break;
  }
  return design;
}

HingeGeometry notchPart(const CircularNotch& notch, double throat, double land) {
  HingeGeometry g;
  g.kind = HingeGeometry::Kind::kSingleNotch;
  g.radius = notch.radius;
  g.throat = throat;
  g.width = notch.width;
  g.thickness = throat + 2.0 * notch.radius;
  g.land = land;
  return g;
}

NotchFeaRefinement refineNotchByFea(const NotchDesign& design, const NotchDesignTarget& target, const NotchDesignBounds& bounds,
                                    double land, const std::function<FeaHingeResult(const HingeGeometry&)>& analyse, int max_solves) {
  if (!(design.notch.radius > 0.0 && design.notch.min_thickness > 0.0 && design.notch.width > 0.0))
    throw InvalidHinge({"a design without a notch cannot be refined by FEA: " +
                        (design.reason.empty() ? std::string("no stiffness met") : design.reason)});
  if (!(std::isfinite(land) && land > 0.0))
    throw InvalidHinge({"land = " + formatNumber(land) + " m: must be positive and finite"});
  if (max_solves < 1) throw InvalidHinge({"max solves = " + std::to_string(max_solves) + ": at least 1"});
  NotchFeaRefinement r;
  double throat = design.notch.min_thickness;
  const double wanted = target.bending_stiffness;
  const auto mm = [](double metres) { return formatNumber(metres * 1e3, 5) + " mm"; };
  while (r.solves < max_solves) {
    r.part = notchPart(design.notch, throat, land);
    FeaHingeResult fea;
    try {
      fea = analyse(r.part);
    } catch (const InvalidHinge& e) {
      r.reason = "the FEA refuses the part at a throat of " + mm(throat) + ": " + e.what();
      return r;
    }
    ++r.solves;
    // The hinge's bending as notch_design takes it: one part about its axis in series with the
    // other about its stiff axis, which for alike parts is this part's own C_θyθy.
    const double bending = 1.0 / (fea.compliance(kBendX, kBendX) + fea.compliance(kBendY, kBendY));
    r.throats.push_back(throat);
    r.bending.push_back(bending);
    if (std::abs(bending / wanted - 1.0) <= kFeaRefinementTolerance) {
      // Met, as far as the FEA's own discretisation lets it say so.
      for (const FeaConvergence& c : fea.convergence)
        if (c.quantity == std::string(coordinateName(kBendX)) + " stiffness") r.error = c.error;
      if (!(r.error <= kFeaRefinementTolerance)) {
        r.reason = "the FEA's bending meets the target, but its own discretisation error there (" + formatNumber(100.0 * r.error, 2) +
                   " %) is not within the " + formatNumber(100.0 * kFeaRefinementTolerance, 2) + " % asked: a finer level is needed";
        return r;
      }
      r.converged = true;
      r.bending_stiffness = bending;
      r.axial_stiffness = 1.0 / (2.0 * fea.compliance(kAxial, kAxial));
      r.torsion_stiffness = 1.0 / (2.0 * fea.compliance(kTorsion, kTorsion));
      r.shear_stiffness = 1.0 / (fea.compliance(kShearX, kShearX) + fea.compliance(kShearY, kShearY));
      r.stress_at_stop = fea.stop_stress_x;
      r.stress_concentration = fea.stress_concentration_x;
      r.safety_factor = target.material.yield_strength / fea.stop_stress_x;
      return r;
    }
    // k ∝ t^p: the exponent through the last two solves once there are two, else 2.5; a step of
    // at most a factor of 2 either way.
    double p = 2.5;
    const std::size_t n = r.throats.size();
    if (n >= 2 && r.throats[n - 1] != r.throats[n - 2]) {
      const double fitted = std::log(r.bending[n - 1] / r.bending[n - 2]) / std::log(r.throats[n - 1] / r.throats[n - 2]);
      if (std::isfinite(fitted) && fitted > 0.5 && fitted < 5.0) p = fitted;
    }
    throat *= std::clamp(std::pow(wanted / bending, 1.0 / p), 0.5, 2.0);
    if (!(std::isfinite(throat) && throat >= bounds.thickness_min && throat <= bounds.thickness_max)) {
      r.reason = "the FEA's bending needs a throat of " + mm(throat) + ", outside the thickness bounds [" + mm(bounds.thickness_min) +
                 ", " + mm(bounds.thickness_max) + "] (the last solve: " + formatNumber(bending, 5) + " N·m/rad at " + mm(r.throats.back()) + ")";
      return r;
    }
  }
  r.reason = "the FEA's bending did not meet the target " + formatNumber(wanted, 4) + " N·m/rad within " +
             formatNumber(100.0 * kFeaRefinementTolerance, 2) + " % in " + std::to_string(r.solves) + " solves (the last: " +
             formatNumber(r.bending.back(), 5) + " N·m/rad at a throat of " + mm(r.throats.back()) + ")";
  return r;
}

}  // namespace hexbench::hinge
