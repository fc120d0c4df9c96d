#include "kinematics/geometry.h"

#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

#include "kinematics/jacobian.h"
#include "common/text.h"
#include "common/units.h"

namespace hexbench::kinematics {
namespace {

using units::kDeg;
using units::kMm;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string mm(double value) { return formatQuantity(value, kMm, "mm"); }
std::string deg(double value) { return formatQuantity(value, kDeg, "deg"); }

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

std::string vec(const Eigen::Vector3d& v) {
  return "(" + formatNumber(v.x()) + ", " + formatNumber(v.y()) + ", " + formatNumber(v.z()) + ")";
}

// |n̂·l̂| above this means the hinge axis is not perpendicular to the leg at home. The
// geometry's own rounding is around 1e-16; an axis typed as coordinates must be computed, not
// rounded to a few digits (a 1e-9 tilt of the neutral axis is below any hinge's bending).
constexpr double kPerpendicularTolerance = 1e-9;
// Inverse condition number of the scaled home Jacobian below which the home pose is treated as
// singular. A sound hexapod is near 0.1–0.5 (the paper's: 0.26); at 1e-6 a leg-length error of
// 1 um could move the platform by up to a metre, which no positioning hexapod is.
constexpr double kSingularHome = 1e-6;
// Shortest leg at home, and at the short end of its stroke: below 1 mm the hinges would touch.
constexpr double kShortestLeg = 1e-3;
// Hinge centres closer than this are the same point.
constexpr double kCoincident = 1e-6;

using Part = GeometryProblem::Part;
using Check = GeometryProblem::Check;

// `leg` (1..6) names the leg ("leg 3: ") when the legs differ, and is 0 otherwise.
void checkActuator(const ActuatorParameters& a, int leg, std::vector<GeometryProblem>& problems) {
  const std::size_t first = problems.size();
  const auto add = [&](Check check, double value, std::string message) {
    problems.push_back({Part::kActuator, check, leg, value, std::move(message)});
  };
  if (!(std::isfinite(a.screw_lead) && a.screw_lead > 0.0))
    add(Check::kOutOfRange, a.screw_lead, "screw_lead = " + mm(a.screw_lead) + ": must be positive and finite");
  if (!std::isfinite(a.stroke_min) || a.stroke_min > 0.0)
    add(Check::kStrokeMin, a.stroke_min,
        "stroke_min = " + mm(a.stroke_min) + ": must be finite and at most 0 (home must lie inside the stroke)");
  if (!std::isfinite(a.stroke_max) || a.stroke_max < 0.0)
    add(Check::kOutOfRange, a.stroke_max,
        "stroke_max = " + mm(a.stroke_max) + ": must be finite and at least 0 (home must lie inside the stroke)");
  if (std::isfinite(a.stroke_min) && std::isfinite(a.stroke_max) && !(a.stroke_min < a.stroke_max))
    add(Check::kStrokeMin, a.stroke_min,
        "stroke_min = " + mm(a.stroke_min) + " and stroke_max = " + mm(a.stroke_max) + ": stroke_min must be below stroke_max");
  if (!(std::isfinite(a.hinge_angle_limit) && a.hinge_angle_limit > 0.0 &&
        a.hinge_angle_limit < 90.0 * kDeg))
    add(Check::kOutOfRange, a.hinge_angle_limit, "hinge_angle_limit = " + deg(a.hinge_angle_limit) + ": must lie between 0 and 90 deg");
  if (a.platform_hinge_angle_limit) {
    const double p = *a.platform_hinge_angle_limit;
    if (!(std::isfinite(p) && p > 0.0 && p < 90.0 * kDeg))
      add(Check::kOutOfRange, p, "platform_hinge_angle_limit = " + deg(p) + ": must lie between 0 and 90 deg");
  }
  if (leg > 0)
    for (std::size_t k = first; k < problems.size(); ++k) problems[k].message = "leg " + std::to_string(leg) + ": " + problems[k].message;
}

bool same(const ActuatorParameters& a, const ActuatorParameters& b) {
  return a.screw_lead == b.screw_lead && a.screw_hand == b.screw_hand && a.stroke_min == b.stroke_min &&
         a.stroke_max == b.stroke_max && a.hinge_angle_limit == b.hinge_angle_limit &&
         a.platformHingeAngleLimit() == b.platformHingeAngleLimit();
}

// Signed angle from a to b about the unit axis u; a and b are perpendicular to u.
double signedAngle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& u) {
  return std::atan2(a.cross(b).dot(u), a.dot(b));
}

}  // namespace

namespace {
std::vector<std::string> messagesOf(const std::vector<GeometryProblem>& problems) {
  std::vector<std::string> messages;
  for (const GeometryProblem& p : problems) messages.push_back(p.message);
  return messages;
}
}  // namespace

InvalidGeometry::InvalidGeometry(std::vector<GeometryProblem> problems)
    : InvalidParameters("invalid hexapod geometry", messagesOf(problems)), details_(std::move(problems)) {}

std::optional<Eigen::Vector3d> horizontalHingeAxis(const Eigen::Vector3d& leg_B) {
  const Eigen::Vector3d normal = Eigen::Vector3d::UnitZ().cross(leg_B);
  if (!(normal.norm() >= 1e-9 * leg_B.norm())) return std::nullopt;
  return normal.normalized();
}

ExplicitParameters symmetricCoordinates(const SymmetricParameters& s) {
  std::vector<GeometryProblem> problems;
  const auto add = [&](Check check, int leg, double value, std::string message) {
    problems.push_back({Part::kLayout, check, leg, value, std::move(message)});
  };
  auto positive = [&](const char* name, double value) {
    if (!(std::isfinite(value) && value > 0.0)) add(Check::kOutOfRange, 0, value, std::string(name) + " = " + mm(value) + ": must be positive and finite");
  };
  positive("base_radius", s.base_radius);
  positive("platform_radius", s.platform_radius);
  positive("height", s.height);
  auto separation = [&](const char* name, double value) {
    if (!(std::isfinite(value) && value > 0.0 && value < 120.0 * kDeg))
      add(Check::kOutOfRange, 0, value, std::string(name) + " = " + deg(value) + ": must lie between 0 and 120 deg (pairs would overlap)");
  };
  separation("base_pair_separation", s.base_pair_separation);
  separation("platform_pair_separation", s.platform_pair_separation);
  if (!std::isfinite(s.azimuth_offset))
    add(Check::kNotFinite, 0, s.azimuth_offset, "azimuth_offset = " + deg(s.azimuth_offset) + ": must be finite");
  if (!problems.empty()) throw InvalidGeometry(problems);

  ExplicitParameters e;
  e.home_pose << 0.0, 0.0, s.height, 0.0, 0.0, 0.0;
  for (int i = 0; i < kNumLegs; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    const double pair_centre = s.azimuth_offset + 120.0 * kDeg * (i / 2);
    const double side = (i % 2 == 0) ? -1.0 : 1.0;
    const double base_azimuth = pair_centre + side * 0.5 * s.base_pair_separation;
    const double platform_azimuth =
        pair_centre + side * (60.0 * kDeg - 0.5 * s.platform_pair_separation);
    e.p_BoBi_B[idx] = {s.base_radius * std::cos(base_azimuth),
                       s.base_radius * std::sin(base_azimuth), 0.0};
    e.p_PoAi_P[idx] = {s.platform_radius * std::cos(platform_azimuth),
                       s.platform_radius * std::sin(platform_azimuth), 0.0};
    const Eigen::Vector3d l0 = e.home_pose.head<3>() + e.p_PoAi_P[idx] - e.p_BoBi_B[idx];
    const std::optional<Eigen::Vector3d> axis = horizontalHingeAxis(l0);
    if (!axis) {
      add(Check::kVerticalLeg, i + 1, kNaN,
          "leg " + std::to_string(i + 1) +
              " is vertical at home, so a horizontal hinge axis perpendicular to it is not defined: give explicit "
              "coordinates and axes");
      continue;
    }
    e.n_B[idx] = *axis;
    e.j_P[idx] = *axis;  // R_BP = I at home
  }
  if (!problems.empty()) throw InvalidGeometry(problems);
  return e;
}

HexapodGeometry HexapodGeometry::fromSymmetric(const SymmetricParameters& s, const ActuatorParameters& actuator) {
  return fromCoordinates(symmetricCoordinates(s), actuator);
}

HexapodGeometry HexapodGeometry::fromCoordinates(const ExplicitParameters& e,
                                                 const ActuatorParameters& actuator) {
  LegActuators alike;
  alike.fill(actuator);
  return fromCoordinates(e, alike);
}

bool HexapodGeometry::legsAlike() const {
  for (const ActuatorParameters& a : actuators_)
    if (!same(a, actuators_[0])) return false;
  return true;
}

HexapodGeometry HexapodGeometry::fromCoordinates(const ExplicitParameters& e, const LegActuators& actuators) {
  std::vector<GeometryProblem> problems;
  HexapodGeometry g;
  g.actuators_ = actuators;
  const bool alike = g.legsAlike();
  for (std::size_t i = 0; i < kNumLegs; ++i)
    if (i == 0 || !alike) checkActuator(actuators[i], alike ? 0 : int(i) + 1, problems);
  if (!e.home_pose.allFinite())
    problems.push_back({Part::kHomePose, Check::kNotFinite, 0, kNaN, "home_pose: every component must be finite"});

  g.home_pose_ = e.home_pose;
  const Transform X_home = transformFromPose(e.home_pose);

  for (int i = 0; i < kNumLegs; ++i) {
    const auto idx = static_cast<std::size_t>(i);
    const std::string leg = std::to_string(i + 1);
    Leg& L = g.legs_[idx];
    L.p_BoBi_B = e.p_BoBi_B[idx];
    L.p_PoAi_P = e.p_PoAi_P[idx];
    bool ok = true;
    auto need = [&](bool condition, Part part, Check check, double value, const std::string& message) {
      if (!condition) {
        problems.push_back({part, check, i + 1, value, message});
        ok = false;
      }
    };
    need(finite(L.p_BoBi_B), Part::kBaseCentre, Check::kNotFinite, kNaN,
         "base hinge " + leg + ": centre " + vec(L.p_BoBi_B) + " m is not finite");
    need(finite(L.p_PoAi_P), Part::kPlatformCentre, Check::kNotFinite, kNaN,
         "platform hinge " + leg + ": centre " + vec(L.p_PoAi_P) + " m is not finite");
    need(finite(e.n_B[idx]) && e.n_B[idx].norm() > 1e-12, Part::kBaseAxis, Check::kNotFinite, e.n_B[idx].norm(),
         "base hinge " + leg + ": axis n " + vec(e.n_B[idx]) + " is zero or not finite");
    need(finite(e.j_P[idx]) && e.j_P[idx].norm() > 1e-12, Part::kPlatformAxis, Check::kNotFinite, e.j_P[idx].norm(),
         "platform hinge " + leg + ": axis j " + vec(e.j_P[idx]) + " is zero or not finite");
    if (!ok || !e.home_pose.allFinite()) continue;

    // eq. 3 at home
    const Eigen::Vector3d l0_B = X_home.p_BoPo_B + X_home.R_BP * L.p_PoAi_P - L.p_BoBi_B;
    L.home_length = l0_B.norm();  // eq. 5
    if (!(L.home_length >= kShortestLeg)) {
      problems.push_back({Part::kPlatformCentre, Check::kShortLeg, i + 1, L.home_length,
                          "leg " + leg + ": " + mm(L.home_length) + " long at home, shorter than " + mm(kShortestLeg)});
      continue;
    }
    const double stroke_min = actuators[idx].stroke_min;
    if (std::isfinite(stroke_min) && !(L.home_length + stroke_min >= kShortestLeg))
      problems.push_back({Part::kActuator, Check::kStrokeMin, i + 1, stroke_min,
                          "leg " + leg + ": " + mm(L.home_length) + " long at home, so stroke_min " + mm(stroke_min) +
                              " cannot be reached (the leg would be shorter than " + mm(kShortestLeg) + ")"});
    const Eigen::Vector3d u0_B = l0_B / L.home_length;
    const Eigen::Vector3d u0_P = X_home.R_BP.transpose() * u0_B;
    Eigen::Vector3d n = e.n_B[idx].normalized();
    Eigen::Vector3d j = e.j_P[idx].normalized();
    need(std::abs(n.dot(u0_B)) <= kPerpendicularTolerance, Part::kBaseAxis, Check::kNotPerpendicular, n.dot(u0_B),
         "base hinge " + leg + ": axis n is not perpendicular to the leg at home (n·l/|l| = " +
             formatNumber(n.dot(u0_B)) + ", must be within " + formatNumber(kPerpendicularTolerance) + ")");
    need(std::abs(j.dot(u0_P)) <= kPerpendicularTolerance, Part::kPlatformAxis, Check::kNotPerpendicular, j.dot(u0_P),
         "platform hinge " + leg + ": axis j is not perpendicular to the leg at home (j·l/|l| = " +
             formatNumber(j.dot(u0_P)) + ", must be within " + formatNumber(kPerpendicularTolerance) + ")");
    if (!ok) continue;
    n = (n - n.dot(u0_B) * u0_B).normalized();
    j = (j - j.dot(u0_P) * u0_P).normalized();

    // eqs. 8–10 at home: θ_i0 between k_i0 and m_i0; eq. 11 flips n_i when θ_i0 > 90°.
    const Eigen::Vector3d k0 = (X_home.R_BP * j).cross(u0_B);
    Eigen::Vector3d m0 = n.cross(u0_B);
    if (k0.dot(m0) < 0.0) {  // θ_i0 ∈ (π/2, π]
      n = -n;
      m0 = -m0;
    }
    L.n_B = n;
    L.j_P = j;
    L.home_twist = signedAngle(k0, m0, u0_B);
    L.R_BHb.col(0) = n;
    L.R_BHb.col(1) = u0_B.cross(n);
    L.R_BHb.col(2) = u0_B;
    L.R_PHp.col(0) = j;
    L.R_PHp.col(1) = u0_P.cross(j);
    L.R_PHp.col(2) = u0_P;
  }
  // Two hinges at one point at home (two base hinges, two platform hinges, or a base hinge on
  // another leg's platform hinge): each hinge is named once, with the first one it meets. The
  // place is given in B at home, in mm, as the joints are written.
  std::array<Eigen::Vector3d, 2 * kNumLegs> centres;
  for (std::size_t i = 0; i < kNumLegs; ++i) {
    centres[i] = e.p_BoBi_B[i];
    centres[kNumLegs + i] = X_home.p_BoPo_B + X_home.R_BP * e.p_PoAi_P[i];
  }
  const auto name = [](std::size_t k) {
    return std::string(k < kNumLegs ? "the base hinge of leg " : "the platform hinge of leg ") +
           std::to_string(k % kNumLegs + 1);
  };
  const auto mm3 = [](const Eigen::Vector3d& p) {
    return "(" + formatNumber(p.x() / kMm) + ", " + formatNumber(p.y() / kMm) + ", " + formatNumber(p.z() / kMm) + ") mm";
  };
  if (e.home_pose.allFinite())
    for (std::size_t b = 1; b < centres.size(); ++b)
      for (std::size_t a = 0; a < b; ++a)
        if (finite(centres[a]) && finite(centres[b]) && a % kNumLegs != b % kNumLegs &&
            (centres[a] - centres[b]).norm() < kCoincident) {
          // Said at the base joints when a base hinge is one of the two (a base hinge is a < b).
          problems.push_back({a < kNumLegs ? Part::kBaseCentre : Part::kPlatformCentre, Check::kCoincident,
                              int(b % kNumLegs) + 1, (centres[a] - centres[b]).norm(),
                              name(a) + " and " + name(b) + " coincide at " + mm3(centres[a]) + " in B at home"});
          break;
        }
  if (!problems.empty()) throw InvalidGeometry(problems);

  double sum = 0.0;
  for (const Leg& L : g.legs_) sum += L.p_PoAi_P.norm();
  g.characteristic_length_ = sum / kNumLegs;
  if (!(g.characteristic_length_ > 1e-6)) {
    throw InvalidGeometry({{Part::kPlatformCentre, Check::kDegenerate, 0, g.characteristic_length_,
                            "platform hinges: all centres lie at the platform origin"}});
  }
  const double measure = singularityMeasure(g, g.home_pose_);
  if (!(measure >= kSingularHome)) {
    throw InvalidGeometry({{Part::kLayout, Check::kSingular, 0, measure,
                            "the home pose is singular (inverse condition number of the Jacobian " + formatNumber(measure) +
                                ", must be at least " + formatNumber(kSingularHome) + "): legs are parallel or coincide"}});
  }
  return g;
}

double signedPitch(const ActuatorParameters& actuator) {
  return actuator.screw_lead / (2.0 * units::kPi) * (actuator.screw_hand == ScrewHand::kRight ? 1.0 : -1.0);
}

}  // namespace hexbench::kinematics
