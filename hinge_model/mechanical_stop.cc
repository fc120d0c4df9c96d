// Tests: tests/hinge_model/hinge_model_test.cc (the stop is one part of the hinge model).
#include "hinge_model/mechanical_stop.h"

#include <cmath>

#include "common/units.h"
#include "hinge_model/hinge_stiffness.h"

namespace hexbench::hinge {

MechanicalStop::MechanicalStop(double limit, double stop_stiffness)
    : limit_(limit), stop_stiffness_(stop_stiffness) {
  std::vector<std::string> problems;
  if (!(std::isfinite(limit) && limit > 0.0 && limit < 0.5 * units::kPi))
    problems.push_back("stop limit = " + formatNumber(limit) + " rad: must lie between 0 and 90 deg");
  if (!(std::isfinite(stop_stiffness) && stop_stiffness > 0.0))
    problems.push_back("stop stiffness = " + formatNumber(stop_stiffness) +
                       " N·m/rad: must be positive and finite");
  if (!problems.empty()) throw InvalidHinge(problems);
}

StopState MechanicalStop::evaluate(double theta) const {
  StopState s;
  const double excess = std::abs(theta) - limit_;
  if (excess < 0.0) return s;
  s.engaged = true;
  s.penetration = excess;
  s.moment = -std::copysign(stop_stiffness_ * excess, theta);
  s.stiffness = stop_stiffness_;
  return s;
}

}  // namespace hexbench::hinge
