// Tests: tests/sim/rig/positioning_test.cc.
#include "sim/rig/positioning_rig.h"

#include <cmath>
#include <stdexcept>

#include "common/units.h"
#include "kinematics/inverse_kinematics.h"

namespace hexbench::sim {

ErrorSources ErrorSources::none() {
  ErrorSources s;
  for (const std::string& name : names()) s.set(name, false);
  return s;
}

std::vector<std::string> ErrorSources::names() {
  return {"quantisation", "dead_band", "transmission_error", "lost_motion", "stick_slip", "lead_error",
          "thermal_drift", "homing", "sensor_noise", "gross_errors", "vibration"};
}

void ErrorSources::set(const std::string& name, bool on) {
  bool* flags[] = {&quantisation, &dead_band, &transmission_error, &lost_motion, &stick_slip, &lead_error,
                   &thermal_drift, &homing, &sensor_noise, &gross_errors, &vibration};
  const std::vector<std::string> all = names();
  for (std::size_t k = 0; k < all.size(); ++k)
    if (all[k] == name) {
      *flags[k] = on;
      return;
    }
  throw std::invalid_argument("unknown error source '" + name + "'");
}

PositioningRig::PositioningRig(const HexapodConfig& config, const ErrorSources& sources, const SensorParameters& sensors,
                               std::uint64_t seed, const StaticOptions& solver)
    : model_(config), workspace_(model_, solver), sources_(sources), sensors_(sensors), rng_(seed, 0) {
  // Each leg's drive, its pitch the model's (from one place), with the sources that are off removed.
  std::array<double, 6> pitch{};
  for (int i = 0; i < 6; ++i) {
    DriveTrainParameters p = DriveTrain::parametersOfLeg(config, model_.geometry(), i);
    if (!sources.quantisation) p.encoder_counts_per_rev = 0;
    if (!sources.dead_band || !sources.quantisation) p.dead_band_counts = 0;
    if (!sources.transmission_error) p.transmission_error = 0.0;
    if (!sources.lost_motion) p.lost_motion = 0.0;
    if (!sources.stick_slip) p.smallest_step = 0.0;
    if (!sources.lead_error) p.lead_error_periodic = p.lead_error_cumulative = 0.0;
    if (!sources.thermal_drift) p.thermal_expansion = 0.0;
    pitch[std::size_t(i)] = p.pitch;
    drives_.emplace_back(p);
  }
  scale_resolution_ = config.magnetic_scale_resolution;
  for (int i = 0; i < 6; ++i) {
    double offset = sources.homing ? config.homing_repeatability * rng_.normal() : 0.0;  // m of leg
    // With a magnetic scale the home is read absolutely and corrected to within its resolution.
    if (scale_resolution_ > 0.0) offset -= scale_resolution_ * std::round(offset / scale_resolution_);
    home_offset_[i] = offset / pitch[std::size_t(i)];
  }
  gain_error_ = sensors.linear_error * rng_.uniform(-1.0, 1.0);
}

kinematics::Pose PositioningRig::command(const kinematics::Pose& desired, double dwell) {
  time_ += dwell;
  const double temperature = sources_.thermal_drift ? sensors_.thermal_drift_rate * time_ : 0.0;
  const kinematics::Vector6d wanted = model_.motorAngles(desired, true);
  kinematics::Vector6d reached;
  for (int i = 0; i < 6; ++i) {
    // The drive reaches its own screw angle; the homing error shifts where "zero" was.
    const double leg_temperature = temperature * (1.0 + sensors_.thermal_gradient * std::cos(2.0 * units::kPi * i / 6.0));
    reached[i] = drives_[std::size_t(i)].move(wanted[i], leg_temperature).model_angle + home_offset_[i];
  }
  const StaticSolution s = workspace_.solve(reached, desired);
  if (!s.converged()) throw SolveFailed(std::string(toString(s.status)) + ": " + s.message);
  return s.pose;
}

std::vector<double> PositioningRig::readScales(const kinematics::Pose& pose) const {
  std::vector<double> readings;
  if (!(scale_resolution_ > 0.0)) return readings;
  const kinematics::Vector6d lengths = kinematics::legLengths(model_.geometry(), pose);
  for (int i = 0; i < 6; ++i) {
    const double change = lengths[i] - model_.geometry().homeLength(i);
    readings.push_back(scale_resolution_ * std::round(change / scale_resolution_));
  }
  return readings;
}

double PositioningRig::readOnce(double true_value) {
  if (std::abs(true_value) > 0.5 * sensors_.range) ++out_of_range_;
  double v = true_value * (1.0 + gain_error_);
  if (sources_.vibration) v += sensors_.vibration * rng_.normal();
  if (sources_.sensor_noise) v += sensors_.noise * rng_.normal();
  if (sources_.gross_errors && rng_.uniform() < sensors_.gross_error_probability)
    v += (rng_.uniform() < 0.5 ? -1.0 : 1.0) * sensors_.gross_error_magnitude;
  return sensors_.resolution > 0.0 ? sensors_.resolution * std::round(v / sensors_.resolution) : v;
}

std::vector<double> PositioningRig::read(const kinematics::Pose& pose, int axis, double seconds) {
  const kinematics::Pose offset = pose - model_.geometry().homePose();
  const int n = std::max(1, int(std::lround(seconds * sensors_.sample_rate)));
  std::vector<double> readings;
  readings.reserve(std::size_t(n));
  for (int k = 0; k < n; ++k) {
    if (axis < 3) {
      readings.push_back(readOnce(offset[axis]));
    } else {
      // eq. 16: the rotation from the displacement H of a point at radius R.
      const double H = readOnce(sensors_.lever * std::tan(offset[axis]));
      readings.push_back(std::atan(H / sensors_.lever));
    }
  }
  time_ += seconds;
  return readings;
}

}  // namespace hexbench::sim
