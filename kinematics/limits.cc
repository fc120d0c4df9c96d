#include "kinematics/limits.h"

#include <algorithm>
#include <limits>

#include "common/text.h"
#include "common/units.h"

namespace hexbench::kinematics {

const char* toString(LimitQuantity quantity) {
  switch (quantity) {
    case LimitQuantity::kStroke: return "stroke";
    case LimitQuantity::kBaseHingeFirstAxis: return "base hinge bending about n";
    case LimitQuantity::kBaseHingeSecondAxis: return "base hinge bending about m";
    case LimitQuantity::kPlatformHingeFirstAxis: return "platform hinge bending about j";
    case LimitQuantity::kPlatformHingeSecondAxis: return "platform hinge bending about k";
  }
  return "unknown";
}

double LimitCheck::margin() const { return std::min(value - lower, upper - value); }

std::string LimitCheck::describe() const {
  const bool length = quantity == LimitQuantity::kStroke;
  const double to_si = length ? units::kMm : units::kDeg;
  const char* unit = length ? "mm" : "deg";
  // Enough digits to tell a value just beyond a limit from the limit.
  int digits = 6;
  while (digits < 15 && (formatNumber(value / to_si, digits) == formatNumber(lower / to_si, digits) ||
                         formatNumber(value / to_si, digits) == formatNumber(upper / to_si, digits)))
    ++digits;
  return "leg " + std::to_string(leg) + ": " + toString(quantity) + " " +
         formatQuantity(value, to_si, unit, digits) + (withinLimits() ? " is inside [" : " is outside [") +
         formatNumber(lower / to_si) + ", " + formatNumber(upper / to_si) + "] " + unit;
}

LimitReport checkLimits(const HexapodGeometry& geometry, const InverseKinematics& ik,
                        const std::array<LegHingeAngles, kNumLegs>& angles) {
  LimitReport report;
  report.checks.reserve(5 * kNumLegs);
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    const int leg = static_cast<int>(i) + 1;
    const ActuatorParameters& a = geometry.actuator(leg - 1);
    const double base = a.hinge_angle_limit, top = a.platformHingeAngleLimit();
    report.checks.push_back({leg, LimitQuantity::kStroke, ik.legs[i].delta_length, a.stroke_min, a.stroke_max});
    report.checks.push_back({leg, LimitQuantity::kBaseHingeFirstAxis, angles[i].base.about_first_axis, -base, base});
    report.checks.push_back({leg, LimitQuantity::kBaseHingeSecondAxis, angles[i].base.about_second_axis, -base, base});
    report.checks.push_back({leg, LimitQuantity::kPlatformHingeFirstAxis, angles[i].platform.about_first_axis, -top, top});
    report.checks.push_back({leg, LimitQuantity::kPlatformHingeSecondAxis, angles[i].platform.about_second_axis, -top, top});
  }
  for (const LimitCheck& c : report.checks)
    if (!c.withinLimits()) report.violations.push_back(c);
  return report;
}

LimitReport checkLimits(const HexapodGeometry& geometry, const Pose& pose) {
  return checkLimits(geometry, solveInverseKinematics(geometry, pose), hingeAngles(geometry, pose));
}

const LimitCheck* LimitReport::tightest() const {
  const LimitCheck* worst = nullptr;
  double worst_relative = std::numeric_limits<double>::infinity();
  for (const LimitCheck& c : checks) {
    const double relative = c.margin() / (c.upper - c.lower);
    if (relative < worst_relative) {
      worst_relative = relative;
      worst = &c;
    }
  }
  return worst;
}

}  // namespace hexbench::kinematics
