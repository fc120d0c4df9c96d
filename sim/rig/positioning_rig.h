// The virtual test rig of the paper's section 6: the hexapod commanded by rigid inverse
// kinematics through each leg's drive train, the compliant model finding where the platform
// goes, and laser displacement sensors reading it (Fig. 13, eq. 16).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/random.h"
#include "sim/model/compliant_model.h"
#include "sim/rig/drive_train.h"

namespace hexbench::sim {

/// Which error sources are on. Everything on is the default hexapod's drive and sensors.
struct ErrorSources {
  bool quantisation = true, dead_band = true, transmission_error = true, lost_motion = true, stick_slip = true,
       lead_error = true, thermal_drift = true, homing = true, sensor_noise = true, gross_errors = true,
       vibration = true;
  static ErrorSources none();
  /// The names of the sources, in the order of the fields above; set(name, false) switches one
  /// off.
  static std::vector<std::string> names();
  void set(const std::string& name, bool on);
};

struct SensorParameters {
  double resolution = 0.03e-6;       // m (paper, section 6.1)
  double linear_error = 3e-4;        // gain error bound, fraction of the reading (paper: < ±0.03 %)
  double range = 2e-3;               // m, the linear range (paper), centred on the home reading
  double noise = 0.01e-6;            // m, 1σ (assumption)
  double sample_rate = 100.0;        // Hz (assumption)
  double gross_error_probability = 0.002;  // per sample, shocks (assumption)
  double gross_error_magnitude = 1e-6;     // m (assumption)
  double lever = 0.3;                // m, radius R of the rotation readings, eq. 16 (assumption)
  double vibration = 0.02e-6;        // m, 1σ ambient vibration of the platform (assumption)
  double thermal_drift_rate = 1e-5;  // K/s of the legs during a test (assumption)
  /// Uneven heating: leg i drifts (1 + gradient·cos(2π·i/6)) times the mean rate (assumption).
  double thermal_gradient = 0.5;
};

/// A command of the rig whose equilibrium solve did not converge.
class SolveFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class PositioningRig {
 public:
  PositioningRig(const HexapodConfig& config, const ErrorSources& sources, const SensorParameters& sensors,
                 std::uint64_t seed, const StaticOptions& solver = {});

  /// Commands `desired` (absolute pose), lets `dwell` seconds pass (thermal drift), returns the
  /// pose reached. Throws SolveFailed if the equilibrium solve does not converge.
  kinematics::Pose command(const kinematics::Pose& desired, double dwell);

  /// The solves so far and how many did not converge.
  const ModelWorkspace::Counters& solverCounters() const { return workspace_.counters(); }

  /// `seconds` of sensor readings of coordinate `axis` of `pose` (0–2 translation in m, 3–5
  /// rotation in rad from arctan(H/R), eq. 16), relative to the home pose. A displacement the
  /// sensor sees beyond half its range from the home reading is outside its linear range: it is
  /// counted (outOfRangeReadings) and its reading is not to be trusted.
  std::vector<double> read(const kinematics::Pose& pose, int axis, double seconds);
  /// How many readings so far fell outside the sensor's linear range.
  int outOfRangeReadings() const { return out_of_range_; }

  const kinematics::HexapodGeometry& geometry() const { return model_.geometry(); }

  /// The six leg-length changes from home as the magnetic scale reads them (m, quantised to its
  /// resolution); empty when the hexapod has no scale.
  std::vector<double> readScales(const kinematics::Pose& pose) const;

 private:
  double readOnce(double true_value);

  CompliantModel model_;
  ModelWorkspace workspace_;
  std::vector<DriveTrain> drives_;
  kinematics::Vector6d home_offset_ = kinematics::Vector6d::Zero();  // rad of screw, hall-switch homing
  ErrorSources sources_;
  SensorParameters sensors_;
  double scale_resolution_ = 0.0;
  double time_ = 0.0, gain_error_ = 0.0;
  int out_of_range_ = 0;
  RandomStream rng_;  // stream 0 of the seed (common/random.h)
};

}  // namespace hexbench::sim
