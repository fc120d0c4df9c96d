// The reference hexapod of docs/physics.md for tests, and random poses around home.
#pragma once

#include <random>

#include "kinematics/geometry.h"
#include "common/units.h"

namespace hexbench::kinematics::testing {

inline SymmetricParameters referenceSymmetric() {
  SymmetricParameters s;
  s.base_radius = 0.55;
  s.platform_radius = 0.40;
  s.base_pair_separation = 20.0 * units::kDeg;
  s.platform_pair_separation = 20.0 * units::kDeg;
  s.height = 0.55;
  return s;
}

inline ActuatorParameters referenceActuator() {
  ActuatorParameters a;
  a.screw_lead = 1e-3;
  a.screw_hand = ScrewHand::kRight;
  a.stroke_min = -10e-3;
  a.stroke_max = 10e-3;
  a.hinge_angle_limit = 2.5 * units::kDeg;
  return a;
}

inline HexapodGeometry referenceGeometry() {
  return HexapodGeometry::fromSymmetric(referenceSymmetric(), referenceActuator());
}

/// Poses uniformly within ±translation (m) and ±rotation (rad) of home on every axis.
class RandomPoses {
 public:
  RandomPoses(const HexapodGeometry& geometry, double translation, double rotation,
              std::uint64_t seed = 20231213)
      : home_(geometry.homePose()), translation_(translation), rotation_(rotation), rng_(seed) {}
  Pose next() {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Pose pose = home_;
    for (int k = 0; k < 3; ++k) pose[k] += translation_ * unit(rng_);
    for (int k = 3; k < 6; ++k) pose[k] += rotation_ * unit(rng_);
    return pose;
  }

 private:
  Pose home_;
  double translation_, rotation_;
  std::mt19937_64 rng_;
};

}  // namespace hexbench::kinematics::testing
