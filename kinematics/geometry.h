// Hexapod geometry: hinge centres, hinge axes, actuator and limit parameters.
//
// Frames (docs/physics.md): B is the base, origin at the centre of the base hinge-centre plane, z
// along the optical axis toward the mirror; P is the platform, origin at the centre of the
// platform hinge-centre plane at home. Legs are numbered 1..6 in messages and 0..5 in code.
//
// Each hinge is modelled as a Hooke joint with its shaft at the hinge's geometric centre:
//  - base hinge i: first axis n_i fixed in B, second axis m_i = n_i × l̂_i fixed in the lower
//    leg half (housing and screw);
//  - platform hinge i: first axis j_i fixed in P, second axis k_i = j_i × l̂_i fixed in the
//    upper leg half (nut and rod).
// The neutral (unbent) direction of every hinge is the leg direction at home, so both first
// axes must be perpendicular to the leg at home.
//
// A HexapodGeometry is validated once when built and never changes; every function of the
// kinematics library takes it by const reference.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/pose.h"
#include "common/text.h"

namespace hexbench::kinematics {

inline constexpr int kNumLegs = 6;

/// Thread hand of the roller screw. kRight: a rotation of the nut relative to the screw by +φ
/// about the screw axis (right-hand rule) advances the nut by +lead·φ/2π along that axis.
enum class ScrewHand { kRight, kLeft };

/// The symmetric 6-6 layout. Base hinge pair k (k = 0, 1, 2) is centred at azimuth
/// offset + 120°·k, platform hinge pair k at offset + 60° + 120°·k. Leg 2k+1 runs from the
/// base hinge at offset + 120°k − s_b/2 to the platform hinge at offset + 120°k − 60° + s_p/2,
/// leg 2k+2 from offset + 120°k + s_b/2 to offset + 120°k + 60° − s_p/2.
struct SymmetricParameters {
  double base_radius = 0.0;               // m, radius of the base hinge-centre circle
  double platform_radius = 0.0;           // m, radius of the platform hinge-centre circle
  double base_pair_separation = 0.0;      // rad, angle between the two base hinges of a pair
  double platform_pair_separation = 0.0;  // rad, angle between the two platform hinges of a pair
  double height = 0.0;                    // m, distance between the hinge-centre planes at home
  double azimuth_offset = 0.0;            // rad, rotation of the whole pattern about z
};

/// Explicit coordinates, for layouts that are not symmetric.
struct ExplicitParameters {
  std::array<Eigen::Vector3d, kNumLegs> p_BoBi_B;  // base hinge centres in B, m
  std::array<Eigen::Vector3d, kNumLegs> p_PoAi_P;  // platform hinge centres in P, m
  std::array<Eigen::Vector3d, kNumLegs> n_B;       // base hinge first axes in B (any length)
  std::array<Eigen::Vector3d, kNumLegs> j_P;       // platform hinge first axes in P (any length)
  Pose home_pose = Pose::Zero();                   // X_BP at home
};

/// Actuator and limit parameters of one leg (or of every leg alike).
struct ActuatorParameters {
  double screw_lead = 0.0;        // m per revolution
  ScrewHand screw_hand = ScrewHand::kRight;
  double stroke_min = 0.0;        // m, lowest δL = L − L0 (≤ 0)
  double stroke_max = 0.0;        // m, highest δL = L − L0 (≥ 0)
  double hinge_angle_limit = 0.0; // rad, mechanical stop of the base hinge, per bending axis
  /// rad, the platform hinge's stop; nothing = the base hinge's.
  std::optional<double> platform_hinge_angle_limit;
  double platformHingeAngleLimit() const { return platform_hinge_angle_limit.value_or(hinge_angle_limit); }
};
using LegActuators = std::array<ActuatorParameters, kNumLegs>;

/// The symmetric layout as coordinates: P's origin at the centre of the platform hinge circle,
/// home pose [0, 0, height, 0, 0, 0], hinge first axes by horizontalHingeAxis. Throws
/// InvalidGeometry for parameters that describe no layout.
ExplicitParameters symmetricCoordinates(const SymmetricParameters& symmetric);

/// The default first axis of a hinge: horizontal (perpendicular to z of B) and perpendicular to
/// the leg direction `leg_B` at home, z × l normalised; nothing for a vertical leg.
std::optional<Eigen::Vector3d> horizontalHingeAxis(const Eigen::Vector3d& leg_B);

/// The roller screw's signed pitch, m of nut advance per rad of the nut relative to the screw:
/// lead/2π, negative for a left-hand thread (the hand of eq. 13).
double signedPitch(const ActuatorParameters& actuator);

/// One problem of a hexapod's geometry as data, so that whoever read the parameters can say it at
/// the key it is about: which part (a joint of which leg, an actuator, the layout), which check,
/// the value the check found, and the sentence.
struct GeometryProblem {
  enum class Part {
    kLayout,          // the layout as a whole (symmetric parameters, a singular home pose)
    kActuator,        // an actuator's lead, stroke or hinge stops
    kHomePose,
    kBaseCentre,      // a base hinge's centre (two hinges at one point: one of them a base hinge)
    kPlatformCentre,  // a platform hinge's centre (and the leg it makes at home)
    kBaseAxis,
    kPlatformAxis,
  };
  enum class Check {
    kNotFinite,       // a value that is not a finite number
    kOutOfRange,      // a value outside its range (lead, stroke ends, stop angles, symmetric sizes)
    kStrokeMin,       // stroke_min: above 0, not below stroke_max, or not reachable from home
    kVerticalLeg,     // a symmetric layout's leg is vertical: no horizontal hinge axis
    kNotPerpendicular,  // a hinge axis not perpendicular to its leg at home
    kShortLeg,        // a leg shorter at home than the shortest a leg may be
    kCoincident,      // two hinge centres at one point
    kDegenerate,      // every platform hinge at the platform origin
    kSingular,        // the home pose is singular
  };
  Part part = Part::kLayout;
  Check check = Check::kOutOfRange;
  int leg = 0;  // 1..6, or 0 when it is of no one leg (or of every leg alike)
  double value = std::numeric_limits<double>::quiet_NaN();  // what the check found, SI (or a cosine)
  std::string message;
};

/// Thrown when parameters do not describe a valid hexapod; lists every problem found, as text
/// (problems()) and as data (details()).
class InvalidGeometry : public InvalidParameters {
 public:
  explicit InvalidGeometry(std::vector<GeometryProblem> problems);
  const std::vector<GeometryProblem>& details() const { return details_; }

 private:
  std::vector<GeometryProblem> details_;
};

class HexapodGeometry {
 public:
  /// Builds and validates a symmetric 6-6 hexapod; hinge first axes are horizontal and
  /// perpendicular to the leg at home. Throws InvalidGeometry.
  static HexapodGeometry fromSymmetric(const SymmetricParameters& symmetric,
                                       const ActuatorParameters& actuator);
  /// Builds and validates a hexapod from explicit coordinates. Throws InvalidGeometry.
  static HexapodGeometry fromCoordinates(const ExplicitParameters& explicit_parameters,
                                         const ActuatorParameters& actuator);
  /// As above, with each leg's own actuator and stops (legs 1..6 in code order).
  static HexapodGeometry fromCoordinates(const ExplicitParameters& explicit_parameters, const LegActuators& actuators);

  const Eigen::Vector3d& p_BoBi_B(int i) const { return legs_[index(i)].p_BoBi_B; }
  const Eigen::Vector3d& p_PoAi_P(int i) const { return legs_[index(i)].p_PoAi_P; }
  /// Base hinge first axis, unit, after the sign normalisation of eq. 11.
  const Eigen::Vector3d& n_B(int i) const { return legs_[index(i)].n_B; }
  /// Platform hinge first axis in P, unit.
  const Eigen::Vector3d& j_P(int i) const { return legs_[index(i)].j_P; }
  /// Base hinge frame Hb in B: x = n_i, z = leg direction at home, y = z × x.
  const Eigen::Matrix3d& R_BHb(int i) const { return legs_[index(i)].R_BHb; }
  /// Platform hinge frame Hp in P: x = j_i, z = leg direction at home (in P), y = z × x.
  const Eigen::Matrix3d& R_PHp(int i) const { return legs_[index(i)].R_PHp; }
  /// Leg length at home, m.
  double homeLength(int i) const { return legs_[index(i)].home_length; }
  /// Signed angle from k_i to m_i about l_i at home, rad (θ_i0 of eq. 10 with its sign).
  double homeTwist(int i) const { return legs_[index(i)].home_twist; }

  const Pose& homePose() const { return home_pose_; }
  /// Leg i's actuator and hinge stops.
  const ActuatorParameters& actuator(int i) const { return actuators_[index(i)]; }
  /// Whether every leg has the same actuator and stops.
  bool legsAlike() const;
  /// Mean distance of the platform hinges from Po: the length that makes rotations and
  /// translations comparable in the singularity measure.
  double characteristicLength() const { return characteristic_length_; }

 private:
  struct Leg {
    Eigen::Vector3d p_BoBi_B, p_PoAi_P, n_B, j_P;
    Eigen::Matrix3d R_BHb, R_PHp;
    double home_length = 0.0;
    double home_twist = 0.0;
  };
  HexapodGeometry() = default;
  static std::size_t index(int i) { return static_cast<std::size_t>(i); }

  std::array<Leg, kNumLegs> legs_{};
  Pose home_pose_ = Pose::Zero();
  LegActuators actuators_{};
  double characteristic_length_ = 0.0;
};

}  // namespace hexbench::kinematics
