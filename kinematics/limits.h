// Per-pose limit checks: actuator stroke and hinge bending against the mechanical stop.
#pragma once

#include <string>
#include <vector>

#include "kinematics/inverse_kinematics.h"

namespace hexbench::kinematics {

enum class LimitQuantity {
  kStroke,                  // δL = L − L0 against [stroke_min, stroke_max]
  kBaseHingeFirstAxis,      // base hinge bending about n_i against ± hinge_angle_limit
  kBaseHingeSecondAxis,     // base hinge bending about m_i
  kPlatformHingeFirstAxis,  // platform hinge bending about j_i
  kPlatformHingeSecondAxis, // platform hinge bending about k_i
};

/// Short stable name of a quantity, used in messages and result columns.
const char* toString(LimitQuantity quantity);

struct LimitCheck {
  int leg = 0;  // 1..6
  LimitQuantity quantity = LimitQuantity::kStroke;
  double value = 0.0;  // m or rad
  double lower = 0.0;  // m or rad
  double upper = 0.0;  // m or rad
  /// Inside [lower, upper], to kLimitRounding: a pose computed from lengths at the end of the
  /// stroke comes back a rounding error beyond it.
  bool withinLimits() const { return value >= lower - kLimitRounding && value <= upper + kLimitRounding; }
  static constexpr double kLimitRounding = 1e-9;  // m or rad
  /// Distance to the nearer limit, negative when violated (m or rad).
  double margin() const;
  /// "leg 3: stroke 10.4 mm is outside [-10, 10] mm" with engineering units.
  std::string describe() const;
};

struct LimitReport {
  std::vector<LimitCheck> checks;      // every check made, 30 per pose
  std::vector<LimitCheck> violations;  // the failed ones
  bool withinLimits() const { return violations.empty(); }
  /// The check with the smallest margin relative to its range (the limit that binds first), or
  /// nullptr when there are no checks.
  const LimitCheck* tightest() const;
};

LimitReport checkLimits(const HexapodGeometry& geometry, const InverseKinematics& ik,
                        const std::array<LegHingeAngles, kNumLegs>& angles);
LimitReport checkLimits(const HexapodGeometry& geometry, const Pose& pose);

}  // namespace hexbench::kinematics
