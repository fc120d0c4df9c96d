// Tests: tests/hinge_model/hinge_model_test.cc (stress is one part of the hinge model).
#include "hinge_model/hinge_stress.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hinge_model/hinge_stiffness.h"

namespace hexbench::hinge {

StressModel::StressModel(const StressParameters& p) : p_(p) {
  std::vector<std::string> problems;
  auto positive = [&](const char* name, double value, const char* unit) {
    if (!(std::isfinite(value) && value > 0.0))
      problems.push_back(std::string(name) + " = " + formatNumber(value) + " " + unit +
                         ": must be positive and finite");
  };
  positive("stress anchor angle", p.anchor_angle, "rad");
  positive("stress anchor stress", p.anchor_stress, "Pa");
  positive("stress anchor Young's modulus", p.anchor_youngs_modulus, "Pa");
  positive("throat area", p.throat_area, "m²");
  positive("torsion section modulus", p.torsion_section_modulus, "m³");
  if (!problems.empty()) throw InvalidHinge(problems);
}

double StressModel::vonMises(double bend_x, double bend_y, double torque, double axial_force,
                             const Material& material) const {
  const double per_radian = p_.anchor_stress / p_.anchor_angle * material.youngs_modulus / p_.anchor_youngs_modulus;
  const double axial = axial_force / p_.throat_area;
  const double shear = torque / p_.torsion_section_modulus;
  auto notch = [&](double bend) {
    const double normal = per_radian * std::abs(bend) + std::abs(axial);
    return std::sqrt(normal * normal + 3.0 * shear * shear);
  };
  return std::max(notch(bend_x), notch(bend_y));
}

double StressModel::safetyFactor(double von_mises, const Material& material) {
  if (von_mises <= 0.0) return std::numeric_limits<double>::infinity();
  return material.yield_strength / von_mises;  // eq. 2
}

}  // namespace hexbench::hinge
