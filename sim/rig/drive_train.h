// The drive train of one leg: from the screw angle the kinematics ask for
// to the screw angle the leg actually reaches, through the motor encoder and the position loop.
//
//   wanted screw angle θ* (rad; from δL1, eq. 6)
//   → motor angle ratio·θ* → encoder target, whole counts (quantisation)
//   → position loop: it stops as soon as the encoder is inside its dead band, on the side it
//     comes from
//   → harmonic drive: θ = φ/ratio + transmission error(φ) − lost motion/2 · direction of travel
//   → stick-slip: a move shorter than the smallest step (in leg length) does not happen
//   → the screw angle the Simbody model takes, plus the roller screw's lead error and the leg's
//     thermal expansion as equivalent screw angles (they change length per turn, not the turn).
// Every error source is off when its parameter is zero. Angles in rad, lengths in m.
#pragma once

#include <optional>

#include "kinematics/geometry.h"
#include "sim/config/hexapod_config.h"

namespace hexbench::sim {

struct DriveState {
  long encoder = 0;         // counts reached
  double screw = 0.0;       // rad, mechanical screw angle reached
  int direction = 0;        // +1, −1: last direction of travel (for lost motion); 0 before any move
  double model_angle = 0.0; // rad: what the Simbody model takes (screw + lead and thermal equivalents)
};

class DriveTrain {
 public:
  /// Throws std::invalid_argument, with the values, for a ratio that is not positive, a pitch of
  /// zero (a negative pitch is a left-handed screw) or negative counts, band or errors.
  explicit DriveTrain(const DriveTrainParameters& parameters);
  /// Leg `leg`'s drive parameters of `config`, the pitch signed from the geometry's lead and hand
  /// (kinematics::signedPitch), as the model's.
  static DriveTrainParameters parametersOfLeg(const HexapodConfig& config, const kinematics::HexapodGeometry& geometry,
                                              int leg);
  /// The drive with those parameters.
  static DriveTrain ofLeg(const HexapodConfig& config, const kinematics::HexapodGeometry& geometry, int leg) {
    return DriveTrain(parametersOfLeg(config, geometry, leg));
  }

  /// Moves toward the wanted screw angle with the leg at `temperature_offset` K; returns the state
  /// reached. Deterministic: the same sequence of calls gives the same states.
  const DriveState& move(double wanted_screw_angle, double temperature_offset = 0.0);

  const DriveState& state() const { return state_; }
  /// Leg length per encoder count, m.
  double lengthPerCount() const;
  /// The motor angle that turns the screw by `screw_angle`: ratio × screw, rad.
  double motorAngle(double screw_angle) const { return p_.harmonic_ratio * screw_angle; }
  /// The encoder count nearest the motor angle for `screw_angle`; nothing without an encoder.
  std::optional<long> encoderCounts(double screw_angle) const;
  /// The active leg length a screw angle makes: −pitch × screw (eqs. 6 and 13), m.
  double activeLength(double screw_angle) const { return -p_.pitch * screw_angle; }
  /// The screw angle that makes an active length, rad.
  double screwAngle(double active_length) const { return -active_length / p_.pitch; }
  const DriveTrainParameters& parameters() const { return p_; }

 private:
  DriveTrainParameters p_;
  DriveState state_;
};

}  // namespace hexbench::sim
