// Stiffness and damping of one flexure hinge in its hinge frame H.
//
// Frame H: x along the hinge's first bending axis (n_i at the base, j_i at the platform), y
// along its second bending axis, z along the leg, origin at the hinge's geometric centre.
// Deformation coordinates follow Simbody's Force::LinearBushing, rotations first:
//   d = [θx, θy, θz, px, py, pz]: bending about x and y, torsion about z (rad), then the
//   translations across the leg (shear) and along it (axial) (m),
// and the generalized restoring force is f = −K·d (moments in N·m, forces in N). K is
// symmetric positive definite; the elastic energy is ½·dᵀ·K·d. Valid for small deformations
// (the 2.5° stop keeps θx, θy below 0.044 rad), where the coordinates are independent of order.
#pragma once

#include <Eigen/Core>

#include "common/text.h"

namespace hexbench::hinge {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Index of each deformation coordinate in d and K.
enum HingeCoordinate : int { kBendX = 0, kBendY = 1, kTorsion = 2, kShearX = 3, kShearY = 4, kAxial = 5 };

/// Thrown for stiffness, damping, stop or stress parameters that do not describe a hinge.
class InvalidHinge : public hexbench::InvalidParameters {
 public:
  explicit InvalidHinge(std::vector<std::string> problems)
      : InvalidParameters("invalid hinge model", std::move(problems)) {}
};

/// The six diagonal stiffnesses of a hinge whose axes are uncoupled.
struct DiagonalStiffness {
  double bending_x = 0.0;  // N·m/rad, about the first hinge axis
  double bending_y = 0.0;  // N·m/rad, about the second hinge axis
  double torsion = 0.0;    // N·m/rad, about the leg
  double shear_x = 0.0;    // N/m, across the leg along x
  double shear_y = 0.0;    // N/m, across the leg along y
  double axial = 0.0;      // N/m, along the leg
};

class HingeStiffness {
 public:
  /// Uncoupled stiffness; every value must be positive and finite. Throws InvalidHinge.
  static HingeStiffness diagonal(const DiagonalStiffness& values);
  /// A full symmetric 6×6 matrix, e.g. exported from FEA, in the coordinate order above.
  /// Throws InvalidHinge naming non-finite or asymmetric entries, or saying it is not positive
  /// definite.
  static HingeStiffness fromMatrix(const Matrix6d& K);

  const Matrix6d& matrix() const { return K_; }
  double operator()(int row, int column) const { return K_(row, column); }
  /// True when every off-diagonal entry is zero, so Simbody's LinearBushing can represent it.
  bool isDiagonal() const;
  /// The same hinge made of a material with `factor` times the Young's modulus (same geometry).
  HingeStiffness scaled(double factor) const;
  /// The stiffness with coordinate k made factors[k] times as stiff, couplings included:
  /// K' = S·K·S with S = diag(√factors), so K'(k,k) = factors[k]·K(k,k), each coupling becomes
  /// √(factors[r]·factors[c])·K(r,c), and K' stays positive definite. (Scaling only the diagonal
  /// of a coupled matrix can make it indefinite.) Throws InvalidHinge unless every factor is
  /// positive and finite.
  HingeStiffness scaledPerCoordinate(const Vector6d& factors) const;

 private:
  explicit HingeStiffness(const Matrix6d& K) : K_(K) {}
  Matrix6d K_;
};

/// The stiffness of the same part turned end for end, by half a turn about its x axis: its ends
/// swap along the leg (a two-axis hinge's first notch moves to the other end) and its axes keep
/// their lines: K' = T·K·T with T = diag(1, −1, −1, 1, −1, −1) (θ and u both turn as vectors).
/// A hinge whose first axis belongs to the platform is a base hinge turned so.
HingeStiffness turnedEndForEnd(const HingeStiffness& stiffness);
/// A part's stiffness as a hinge holds it: `base_side` (its first end toward the body its frame
/// is fixed to, as a base hinge has it) as it is, or turned end for end for a platform hinge.
HingeStiffness asHeldAt(const HingeStiffness& base_side, bool platform_side);

/// Damping for time-domain runs. Either stiffness-proportional with a given damping ratio at a
/// reference frequency (C = 2ζ/ω_ref·K, so every mode at ω_ref has ratio ζ), or explicit values
/// per coordinate (N·m·s/rad for rotations, N·s/m for translations).
class HingeDamping {
 public:
  static HingeDamping none();
  /// Throws InvalidHinge unless 0 ≤ ζ < 10 and f_ref > 0 (Hz).
  static HingeDamping ratio(double damping_ratio, double reference_frequency);
  /// Throws InvalidHinge unless every value is finite and non-negative.
  static HingeDamping explicitValues(const Vector6d& values);

  Matrix6d matrix(const HingeStiffness& stiffness) const;
  /// ζ and f_ref (Hz) of a ratio damping; 0 for the others.
  double dampingRatio() const { return damping_ratio_; }
  double referenceFrequency() const { return reference_frequency_; }

 private:
  enum class Kind { kNone, kRatio, kExplicit };
  Kind kind_ = Kind::kNone;
  double damping_ratio_ = 0.0;
  double reference_frequency_ = 0.0;
  Vector6d values_ = Vector6d::Zero();
};

/// The resultants [Mx, My, T, Vx, Vy, N] at the section z along the leg of a unit wrench at the
/// hinge centre O, in the coordinates' order (statics: Mx(z) = Mx + z·Fy, My(z) = My − z·Fx, the
/// rest as applied). A compliance c at that section is Bᵀ·c·B at O.
Matrix6d wrenchAtSection(double z);

/// The name of a coordinate, for messages: "bending x", "axial", ...
const char* coordinateName(int index);

}  // namespace hexbench::hinge
