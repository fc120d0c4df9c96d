// Natural frequencies, mode shapes and frequency responses of the compliant hexapod, from its
// linearization about a static equilibrium (compliant_model.h, ModelWorkspace::linearize).
//
// Modes solve K·φ = ω²·M·φ (Eigen's generalized self-adjoint solver), M-orthonormal. Each mode is
// described by the pivot's motion in it, [x, y, z, rx, ry, rz] in B (m, rad), by every body's
// motion and share of the kinetic energy (which bodies move, and how: a leg body turning about
// the leg, sliding along it or swaying), and by its effective modal mass per pivot direction d:
// Γ_d² with Γ_d = φᵀ·M·r_d. As finite-element codes give it (NASTRAN, Abaqus), r_d is the rigid
// motion of a base motion along d, in which every body moves with the base (rotations about the
// pivot); over all modes these add up to r_dᵀ·M·r_d, the whole mobile mass (translations) or its
// moment of inertia about the pivot (rotations). The platform-only form, r_d the unit rigid motion
// of the platform alone with the legs still, adds up to the platform's and payload's mass.
//
// Frequency responses are sums over the modes with a damping ratio per mode (ModalDamping):
// the compliance from a wrench at a platform point to the pivot's motion, and the
// transmissibility from a rigid base motion to the pivot's absolute motion.
#pragma once

#include <Eigen/Core>
#include <complex>
#include <string>
#include <stdexcept>
#include <vector>

#include "kinematics/pose.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim {

/// One body's motion in a mode (Linearization::bodies, in their order).
struct BodyInMode {
  kinematics::Vector6d motion = kinematics::Vector6d::Zero();  // [v of its origin; ω] in B for φ
  double energy = 0.0;  // its share of the mode's kinetic energy (0..1)
  /// Of its own kinetic energy (0..1): in its rotation about its z axis (the leg, for a leg body:
  /// turning), in its centre of mass's motion along that axis (sliding); the rest is swaying.
  double turning = 0.0, sliding = 0.0;
  /// "turning", "sliding" or "swaying", whichever holds the most of its energy.
  const char* how() const;
};

struct Mode {
  double frequency = 0.0;          // Hz
  Eigen::VectorXd shape;           // φ, M-orthonormal, sign such that the pivot's dominant component is positive
  kinematics::Vector6d pivot = kinematics::Vector6d::Zero();  // the pivot's motion in φ (m, rad)
  /// Γ_d² per pivot direction x, y, z (kg) and rx, ry, rz (kg·m²), every body moving with the
  /// base (the finite-element convention).
  kinematics::Vector6d effective_mass = kinematics::Vector6d::Zero();
  /// The same with only the platform (and payload) moving rigidly, the legs still.
  kinematics::Vector6d platform_effective_mass = kinematics::Vector6d::Zero();
  std::vector<BodyInMode> bodies;
  /// Which bodies move and how: "platform 97 %; housings swaying 2.1 % (all legs)".
  std::string description;
  /// φᵀ·M·r for the base-motion influence vectors r (Linearization::base_motion).
  Eigen::Matrix<double, 1, 6> base_participation = Eigen::Matrix<double, 1, 6>::Zero();
  double platform_energy = 0.0;  // share of the mode's kinetic energy in the platform (0..1)
  bool leg_local = false;        // the platform hardly moves (platform_energy below kLegLocal)
  /// A platform mode: at least half of its kinetic energy in the platform (kPlatformMode).
  bool platformMode() const { return platform_energy >= kPlatformMode; }
  /// "platform", "coupled" (the legs' motion carrying some platform motion) or "leg-local".
  const char* character() const { return platformMode() ? "platform" : leg_local ? "leg-local" : "coupled"; }
  int leg = -1;                  // for a leg-local mode, the leg (0..5) with the most energy
  std::string name;              // "x translation with ry tilt", "legs, with x translation", "leg-local, mostly leg 3", "leg-local, several legs"
  static constexpr double kLegLocal = 0.01;
  static constexpr double kPlatformMode = 0.5;
};

struct ModalAnalysis {
  std::vector<Mode> modes;  // ascending frequency
  double asymmetry = 0.0;   // of the tangent stiffness before symmetrizing (Linearization)
  /// max |ΦᵀMΦ − I|: how M-orthonormal the modes came out.
  double orthonormality_error = 0.0;
  /// r_dᵀ·M·r_d per pivot direction: what the effective masses of all modes add up to, the whole
  /// mobile mass and its inertia about the pivot; and the platform-only form's.
  kinematics::Vector6d total_mass = kinematics::Vector6d::Zero();
  kinematics::Vector6d platform_total_mass = kinematics::Vector6d::Zero();
  /// The bodies of the linearization, for the shapes' pictures and tables.
  std::vector<Linearization::Body> bodies;
  /// Pivot motion from generalized speeds (Linearization::pivot_motion) and the base-motion
  /// influence vectors, kept for the responses.
  Eigen::Matrix<double, 6, Eigen::Dynamic> pivot_motion;
  Eigen::Matrix<double, Eigen::Dynamic, 6> base_motion;
};

/// The equilibrium a linearisation is taken at is unstable (its tangent stiffness is not
/// positive definite): it has no modes. A finding about the structure, not a failure of the code.
struct UnstableEquilibrium : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// The modes of a linearization. `length` (m) weighs rotations against translations when a mode
/// is named (a rotation of θ moves points at `length` by θ·length). Throws std::runtime_error
/// when the stiffness is not positive definite (the equilibrium is unstable).
ModalAnalysis modalAnalysis(const Linearization& linearization, double length);

/// The damping ratio of each mode: the same ratio for every mode, or stiffness-proportional
/// damping C = (2ζ/ω_ref)·K, which gives mode i the ratio ζ·ω_i/ω_ref.
struct ModalDamping {
  enum class Kind { kModal, kStiffnessProportional };
  Kind kind = Kind::kModal;
  double ratio = 0.0;                // ζ
  double reference_frequency = 0.0;  // Hz, for kStiffnessProportional
  /// When set (hinges with different damping, hingeWeightedRatios): mode i's own ratio, in place
  /// of `ratio` and `kind`.
  std::vector<double> per_mode;
  double of(std::size_t index, const Mode& mode) const;
};

/// One hinge's damping: ζ, and f_ref (Hz) for stiffness-proportional damping.
struct HingeRatio {
  double ratio = 0.0;
  double reference_frequency = 0.0;
};

/// Per mode, the damping ratio of hinges whose damping differs: each hinge's ratio at the mode's
/// frequency (ζ_h, or ζ_h·f_i/f_ref,h for stiffness-proportional damping, C = Σ_h (2ζ_h/ω_ref,h)·K_h)
/// weighed by the hinge's share of the mode's hinge strain energy, φᵀ·K_h·φ over Σ_h φᵀ·K_h·φ.
/// Hinges alike give every mode their ratio (or ζ·f_i/f_ref). `linearization` must carry the
/// hinges' stiffness (ModelWorkspace::linearize(step, true)); `hinges` in its order.
std::vector<double> hingeWeightedRatios(const ModalAnalysis& modal, const Linearization& linearization,
                                        const std::vector<HingeRatio>& hinges, ModalDamping::Kind kind);

/// Each hinge's damping as the hexapod file gives it: base hinges of legs 1..6, then platform
/// hinges 1..6 (hingeWeightedRatios' order).
std::vector<HingeRatio> hingeRatios(const HexapodConfig& config);
/// Whether the hinges damp alike under `kind`: one ratio, and for stiffness-proportional damping
/// one reference frequency.
bool hingeRatiosAlike(const std::vector<HingeRatio>& hinges, ModalDamping::Kind kind);
/// The modes at a workspace's equilibrium with the hexapod's own hinge damping.
struct HexapodModes {
  Linearization linearization;  // with each hinge's stiffness when the hinges damp differently
  ModalAnalysis modal;
  ModalDamping damping;
  bool hinges_alike = true;
};
/// Linearizes the workspace at the equilibrium of its last solve (call it after a converged one),
/// each hinge's stiffness too when the hinges' damping differs, and takes the modes and the
/// damping of `kind` from the hinges. Throws UnstableEquilibrium.
HexapodModes modesWithHingeDamping(ModelWorkspace& workspace, ModalDamping::Kind kind);

using Matrix6c = Eigen::Matrix<std::complex<double>, 6, 6>;

/// Compliance at `frequency` (Hz): the pivot's motion [x, y, z, rx, ry, rz] (m, rad) per unit
/// force [Fx, Fy, Fz] (N, in B) at the platform point p_CQ_B from the pivot (in B) and per unit
/// moment [Mx, My, Mz] (N·m). At 0 Hz it is the static compliance K⁻¹ seen at the pivot.
Matrix6c complianceAt(const ModalAnalysis& modal, const ModalDamping& damping, double frequency,
                      const Eigen::Vector3d& p_CQ_B);
/// Transmissibility at `frequency` (Hz): the pivot's absolute motion per unit rigid motion of the
/// base [x, y, z, rx, ry, rz] about B's origin (m/m, rad/rad, m/rad, rad/m).
Matrix6c transmissibility(const ModalAnalysis& modal, const ModalDamping& damping, double frequency);

}  // namespace hexbench::sim
