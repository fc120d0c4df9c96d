#include "sim/rig/drive_train.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "common/text.h"
#include "common/units.h"

namespace hexbench::sim {
namespace {

constexpr double kTwoPi = 2.0 * units::kPi;

}  // namespace

DriveTrain::DriveTrain(const DriveTrainParameters& p) : p_(p) {
  if (!(p.harmonic_ratio > 0.0) || !(std::abs(p.pitch) > 0.0) || !std::isfinite(p.pitch))
    throw std::invalid_argument("drive train: the harmonic ratio must be positive and the screw pitch finite and not zero "
                                "(negative for a left-handed screw): ratio " + formatNumber(p.harmonic_ratio) +
                                ", pitch " + formatNumber(p.pitch) + " m/rad");
  if (p.encoder_counts_per_rev < 0 || p.dead_band_counts < 0 || p.transmission_error < 0.0 || p.lost_motion < 0.0 ||
      p.smallest_step < 0.0)
    throw std::invalid_argument("drive train: counts, dead band, transmission error, lost motion and smallest step "
                                "must not be negative: counts " + std::to_string(p.encoder_counts_per_rev) + ", band " +
                                std::to_string(p.dead_band_counts) + " counts, transmission error " +
                                formatNumber(p.transmission_error) + " rad, lost motion " + formatNumber(p.lost_motion) +
                                " rad, smallest step " + formatNumber(p.smallest_step) + " m");
}

DriveTrainParameters DriveTrain::parametersOfLeg(const HexapodConfig& config, const kinematics::HexapodGeometry& geometry,
                                                 int leg) {
  DriveTrainParameters p = config.legDrive(leg);
  p.pitch = kinematics::signedPitch(geometry.actuator(leg));
  return p;
}

std::optional<long> DriveTrain::encoderCounts(double screw_angle) const {
  if (p_.encoder_counts_per_rev <= 0) return std::nullopt;
  return std::lround(motorAngle(screw_angle) / (kTwoPi / p_.encoder_counts_per_rev));
}

double DriveTrain::lengthPerCount() const {
  if (p_.encoder_counts_per_rev == 0) return 0.0;
  return std::abs(p_.pitch) * kTwoPi / (p_.harmonic_ratio * p_.encoder_counts_per_rev);
}

const DriveState& DriveTrain::move(double wanted, double temperature_offset) {
  // Motor side: the encoder target and where the loop stops.
  double motor_reached = motorAngle(wanted);
  if (const std::optional<long> wanted_counts = encoderCounts(wanted)) {
    const double per_count = kTwoPi / p_.encoder_counts_per_rev;
    const long target = *wanted_counts;
    long reached = target;
    if (target != state_.encoder && p_.dead_band_counts > 0) {
      // Approaching from below stops at target − band, from above at target + band, unless
      // the start is already inside the band.
      const long from = state_.encoder;
      if (std::labs(target - from) <= p_.dead_band_counts) reached = from;
      else reached = target > from ? target - p_.dead_band_counts : target + p_.dead_band_counts;
    }
    motor_reached = double(reached) * per_count;
    state_.encoder = reached;
  }
  // Harmonic drive output with its transmission error and the lost-motion band.
  double screw = motor_reached / p_.harmonic_ratio;
  screw += p_.transmission_error * std::sin(2.0 * motor_reached);
  const double travel = screw - state_.screw;
  const int direction = travel > 0.0 ? 1 : (travel < 0.0 ? -1 : state_.direction);
  if (p_.lost_motion > 0.0 && direction != 0) screw -= 0.5 * p_.lost_motion * direction;
  // Stick-slip: a move shorter than the smallest step does not happen.
  if (std::abs(screw - state_.screw) * std::abs(p_.pitch) < p_.smallest_step) {
    screw = state_.screw;
  } else {
    state_.direction = direction;
  }
  state_.screw = screw;
  // Lead error and thermal expansion change the leg length for this screw angle; the model takes
  // them as the equivalent extra screw angle. A lead error scales the screw's own travel
  // (screw·pitch), whichever way it turns. Thermal expansion lengthens the leg, and the model's
  // leg lengthens by −pitch per rad of screw (active length = −pitch·θ, eqs. 6 and 13), so it is
  // a smaller angle.
  const double travel_length = screw * p_.pitch;
  const double lead_error = p_.lead_error_periodic * std::sin(screw) + p_.lead_error_cumulative * travel_length;
  const double thermal = p_.thermal_expansion * temperature_offset;
  state_.model_angle = screw + lead_error / p_.pitch - thermal / p_.pitch;
  return state_;
}

}  // namespace hexbench::sim
