// The hexapod description as plain structs, in SI (read from YAML by hexapod_reader.h). This
// header holds no yaml-cpp and no Simbody: the model and every other user of a hexapod include it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <limits>
#include <optional>
#include <string>
#include <memory>
#include <utility>
#include <vector>

#include "common/paper.h"
#include "common/units.h"
#include "hinge_model/fea_hinge.h"
#include "hinge_model/hinge_model.h"
#include "hinge_model/notch_flexure.h"
#include "kinematics/geometry.h"
#include "kinematics/stiffness.h"
#include "sim/config/assumption.h"
#include "sim/config/requirements.h"

namespace hexbench::sim {

inline constexpr int kHexapodSchemaVersion = 1;

/// The drive train of one leg (sim/rig/drive_train.h): from the screw angle the kinematics ask
/// for to the screw angle reached. Angles in rad, lengths in m; every error source is off at 0.
struct DriveTrainParameters {
  /// m of leg per rad of screw; the default is the paper's lead, right-handed. Whoever builds a
  /// drive for a hexapod sets it from the actuator (kinematics::signedPitch).
  double pitch = paper::kScrewLead.value * units::kMm / (2.0 * units::kPi);
  double harmonic_ratio = 100.0;    // motor turns per screw turn
  int encoder_counts_per_rev = 0;   // motor encoder; 0 = continuous (no quantisation)
  int dead_band_counts = 0;         // the loop settles within ± this many counts
  double transmission_error = 0.0;  // rad at the screw, amplitude of the twice-per-turn error of the wave generator
  double lost_motion = 0.0;         // rad at the screw, total width of the hysteresis band
  double smallest_step = 0.0;       // m of leg: stick-slip threshold
  double lead_error_periodic = 0.0;    // m, amplitude of a once-per-screw-turn length error
  double lead_error_cumulative = 0.0;  // relative error of the lead (m per m of travel)
  double thermal_expansion = 0.0;   // m of leg per K of leg temperature above its reference
  /// N·m/rad at the motor: the position loop's stiffness about the commanded angle, for the
  /// modes (ModelWorkspace::linearize); infinity = the screw held rigidly (locked).
  double servo_stiffness = std::numeric_limits<double>::infinity();
  double rotor_inertia = 0.0;       // kg·m² of the motor's rotor, at the motor (with a servo stiffness)
};

struct RigidBodyConfig {
  double mass = 0.0;                                         // kg
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  // m, in the body's frame
  Eigen::Vector3d principal_inertia = Eigen::Vector3d::Zero();  // kg·m², about the centre of mass
};

struct LegBodiesConfig {
  double housing_mass = 0.0;  // kg, motor, harmonic drive and housing (lower half)
  double screw_mass = 0.0;    // kg, roller screw
  double nut_mass = 0.0;      // kg, nut and rod (upper half)
};

/// geometry.joints: the twelve hinge centres given as coordinates, the form real hexapods are
/// specified in. Leg i joins base[i] to platform[i].
struct JointCoordinates {
  std::array<Eigen::Vector3d, kinematics::kNumLegs> base;      // m, hinge centres in B
  std::array<Eigen::Vector3d, kinematics::kNumLegs> platform;  // m, hinge centres in B at home
  /// m, in B: where P's origin is at home (P's axes are B's at home); default the centroid of
  /// the platform hinge centres.
  std::optional<Eigen::Vector3d> platform_origin;
  /// First axes of the base hinges in B and of the platform hinges in B at home (any length);
  /// default kinematics::horizontalHingeAxis of each leg.
  std::optional<std::array<Eigen::Vector3d, kinematics::kNumLegs>> base_axes, platform_axes;
};

/// What `legs:` in the hexapod file gives one leg on top of the shared values; nothing = the
/// shared value. Drive and hinges are resolved when read: the shared section with the leg's keys.
struct LegOverrides {
  std::optional<double> screw_lead;  // m per revolution
  std::optional<kinematics::ScrewHand> screw_hand;
  std::optional<double> stroke_min, stroke_max;  // m
  std::optional<double> actuator_stiffness;      // N/m
  std::optional<double> length_offset;           // m
  std::optional<DriveTrainParameters> drive;
  std::optional<hinge::HingeModel> base_hinge, platform_hinge;
};

struct HexapodConfig {
  std::string source;  // file it came from
  /// The geometry in one of two forms: the symmetric 6-6 layout, or (when set) joints.
  kinematics::SymmetricParameters symmetric;
  std::optional<JointCoordinates> joints;
  /// m, in P: the point whose pose is commanded and reported, and about which rotations turn.
  /// The platform frame every kind and the model use is C: origin at the pivot, P's axes.
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  /// Lead, hand and stroke shared by the legs. Its hinge stops are not used: legActuator() takes
  /// them from the hinges' stops, so that the two cannot disagree.
  kinematics::ActuatorParameters actuator;
  /// Actuator axial stiffness in series with the hinges, N/m; infinity = rigid (the paper's
  /// co-simulation).
  double actuator_stiffness = std::numeric_limits<double>::infinity();
  /// The leg's length beyond what its command gives, m (a home zero off by this much): the
  /// built leg is longer by it, and the inverse kinematics takes it back from the command. What a
  /// calibration identifies; 0 for a leg whose zero is right.
  double length_offset = 0.0;
  /// The hinge shared by the twelve (a leg's own in `legs` replaces it for that hinge).
  hinge::HingeModel hinge = hinge::HingeModel::paperDefault();
  /// The shared hinge's notch, when the file describes it by its notch geometry (its stiffness and
  /// stress follow from it): what a study of the notch varies.
  std::optional<hinge::CircularNotch> hinge_notch;
  double hinge_notch_distance = 0.0;  // m between its two notches; 0: both at the hinge's centre
  /// The shared hinge as the platform holds it, where that differs from `hinge` (the base's): a
  /// hinge given by its geometry has its first notch toward the body its frame is fixed to, the
  /// base for a base hinge and the platform for a platform hinge, so its FEA stiffness is mirrored
  /// turned end for end (hinge::turnedEndForEnd).
  std::optional<hinge::HingeModel> hinge_platform_side;
  /// The hinges given by their geometry and their FEA, each with where the file gives it
  /// ("hinge", "legs[3].hinge_base"), for the record.
  std::vector<std::pair<std::string, std::shared_ptr<const hinge::FeaHingeResult>>> fea_hinges;
  /// The shared hinge at the platform: hinge_platform_side when there is one, else `hinge`.
  const hinge::HingeModel& sharedPlatformHinge() const { return hinge_platform_side ? *hinge_platform_side : hinge; }
  /// Per leg (legs 1..6 in code order): what the hexapod file's `legs:` gives it.
  std::array<LegOverrides, kinematics::kNumLegs> legs;
  /// Leg i's values as used: its own where `legs` gives one, the shared one otherwise.
  kinematics::ActuatorParameters legActuator(int leg) const;
  double legActuatorStiffness(int leg) const {
    return legs[std::size_t(leg)].actuator_stiffness.value_or(actuator_stiffness);
  }
  double legLengthOffset(int leg) const { return legs[std::size_t(leg)].length_offset.value_or(length_offset); }
  const DriveTrainParameters& legDrive(int leg) const {
    const std::optional<DriveTrainParameters>& own = legs[std::size_t(leg)].drive;
    return own ? *own : drive;
  }
  const hinge::HingeModel& baseHinge(int leg) const {
    const std::optional<hinge::HingeModel>& own = legs[std::size_t(leg)].base_hinge;
    return own ? *own : hinge;
  }
  const hinge::HingeModel& platformHinge(int leg) const {
    const std::optional<hinge::HingeModel>& own = legs[std::size_t(leg)].platform_hinge;
    return own ? *own : sharedPlatformHinge();
  }
  /// Whether leg i uses a value other than the shared one (a value given equal to the shared
  /// one is not other).
  bool legDiffers(int leg) const;
  /// Whether some leg does.
  bool legsDiffer() const;
  /// Replaces every hinge, the shared one and each leg's own, by `change` of it (a sweep).
  template <typename Change>
  void changeEveryHinge(const Change& change) {
    hinge = change(hinge);
    if (hinge_platform_side) hinge_platform_side = change(*hinge_platform_side);
    for (LegOverrides& leg : legs) {
      if (leg.base_hinge) leg.base_hinge = change(*leg.base_hinge);
      if (leg.platform_hinge) leg.platform_hinge = change(*leg.platform_hinge);
    }
  }
  RigidBodyConfig platform;  // frame P
  RigidBodyConfig payload;   // mirror and cell, in frame P
  LegBodiesConfig leg_bodies;
  /// Drive train shared by the legs (see legDrive()). Its pitch is not used: the rig takes it
  /// from each leg's lead and hand (kinematics::signedPitch), as the model does.
  DriveTrainParameters drive;
  /// The telescope's elevation axis in B (unit, perpendicular to B's z): gravity turns about it
  /// with elevation, along −z of B at zenith (90°) and along −(axis × z) at the horizon (0°).
  Eigen::Vector3d elevation_axis = Eigen::Vector3d::UnitY();
  /// Gravity's direction in B at `elevation` (rad), a unit vector.
  Eigen::Vector3d gravityDirection(double elevation) const;
  double homing_repeatability = 0.0;  // m, 1σ of the hall-switch home position per leg
  /// m, resolution of the magnetic scale, an absolute leg-length reading; 0 = no scale.
  double magnetic_scale_resolution = 0.0;
  std::vector<Assumption> assumptions;  // values marked as assumptions, with their reasons
  /// Values an including file keeps from the file it includes although they were calibrated for
  /// that file's hexapod (its hinge's stress and section, torsion and shear, the bodies, the
  /// calibrated height) while it changes the geometry or the hinges: reports list them.
  std::vector<Assumption> inherited;
  /// What the file declares this hexapod must meet, and the published figures it compares with.
  Requirements requirements;

  /// The hinge centres and axes as used: from either form, in C (the pivot frame). Throws
  /// kinematics::InvalidGeometry.
  kinematics::ExplicitParameters coordinates() const;
  kinematics::HexapodGeometry geometry() const;
  /// A body given in P (platform, payload) in C.
  RigidBodyConfig inPivotFrame(const RigidBodyConfig& body) const;
  /// Each leg's axial stiffness for the analytic K: its two hinges' axial stiffness in series
  /// with its actuator (kinematics::legAxialStiffness), N/m, each value the leg's own.
  kinematics::Vector6d legAxialStiffness() const;
  /// "1.2 t payload", from the payload's mass.
  std::string payloadLabel() const;
  /// The point poses and pushes are of: "the platform origin", or "the pivot".
  std::string posePointName() const { return pivot.isZero() ? "the platform origin" : "the pivot"; }
};

}  // namespace hexbench::sim
