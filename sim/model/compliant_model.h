// The compliant hexapod in Simbody and its static equilibrium solver.
//
// Units: model building compliant_model.cc, the static solver static_solver.cc, the
// linearization linearization.cc (their shared internals: model_internals.h); the comparison-only
// integrators are model_comparison.h, outside the production workspace.
//
// Bodies (docs/physics.md): the platform (with the payload when loaded) on a Free mobilizer; per leg a
// housing on a Free mobilizer from Ground, the screw on a Pin about the leg axis relative to the
// housing (its angle is the motor command), and the nut and rod on a Screw mobilizer relative to
// the screw with pitch lead/2π, so the passive spiral comes out of the physics. Each hinge is a
// HingeForce (hinge_force.h): Force::LinearBushing's coordinates with the hinge model's law (full
// 6×6 stiffness, mechanical stop, pivot drift), at B_i between Ground (x along n_i, z along the
// leg at home) and the housing, at A_i between the platform (x along j_i) and the nut. A finite
// actuator stiffness (hexapod YAML, actuator.axial_stiffness_N_per_m) puts a rod on a Slider
// with a linear spring between nut and platform hinge; the default is rigid, as in the paper's
// co-simulation.
//
// Model and workspace (Pinocchio's Model/Data split): a CompliantModel is built once and never
// changes; everything a solve changes (the Simbody State, the kept factored Jacobian, the external
// load, counters) lives in a ModelWorkspace made from it. Results depend only on the model, the
// workspace's load and the arguments, and on the kept Jacobian only to rounding.
//
// Threads: Simbody's System is not safe to use from two threads at once, even with separate
// States (its force subsystem keeps one mutable task object, docs/simbody-traps.md). So a model and
// all the workspaces made from it belong to one thread at a time; give each thread its own model
// (building one costs well under a millisecond). Different models may be used concurrently.
//
// This header is free of Simbody types (docs/simbody-traps.md, trap 2).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kinematics/pose.h"
#include "sim/config/hexapod_config.h"

namespace hexbench::sim {

struct ModelOptions {
  bool payload = true;          // the 1.2 t mirror and cell on the platform
  bool gravity = true;
  double elevation = 1.5707963267948966;  // rad; π/2 = zenith: gravity along −z of the base
  double gravity_magnitude = 9.80665;     // m/s²
};

// Convergence: every generalized residual below its tolerance and every component of the last
// step below its own. A tolerance is the absolute value here or, where the problem's rounding
// noise is larger (very stiff hinges), four times that noise, estimated from the Jacobian
// (compliant_model.cc, buildJacobian), so every stiffness in the allowed range can converge.
struct StaticOptions {
  int max_iterations = 40;            // Newton steps (a halved step counts once)
  double step_tolerance = 1e-12;      // m and rad: the last Newton step must be below this
  double residual_tolerance = 1e-6;   // N and N·m: the generalized residual must be below this
  double jacobian_step = 1e-7;        // m and rad, for the central-difference Jacobian
};

enum class StaticStatus { kConverged, kMaxIterations, kSingular, kNonFinite };
const char* toString(StaticStatus status);

struct StaticSolution {
  StaticStatus status = StaticStatus::kNonFinite;
  std::string message;        // why it failed; empty when converged
  int iterations = 0;
  int jacobian_builds = 0;
  double residual = 0.0;      // largest generalized residual force at the end (N or N·m)
  double last_step = 0.0;     // largest component of the last Newton step (m or rad)
  /// X_BC: the pose of the pivot frame C (P's origin when the hexapod has no pivot) in B, as
  /// commanded poses are; meaningful only when converged.
  kinematics::Pose pose = kinematics::Pose::Zero();
  std::array<double, 6> leg_axial_force{};  // N, tension positive (from each base hinge)
  std::array<double, 6> motor_torque{};     // N·m the motor must hold on each screw
  struct Hinge {
    double bend_x = 0.0, bend_y = 0.0;  // rad, about the hinge's first and second axes
    double torsion = 0.0;                // rad
    double von_mises = 0.0;      // Pa
    double safety_factor = 0.0;  // eq. 2
    bool stop_engaged = false;
  };
  std::array<Hinge, 12> hinges{};  // base hinges of legs 1..6, then platform hinges 1..6
  /// Stroke and hinge-stop checks of the rigid kinematics at the solved pose.
  std::vector<std::string> limit_violations;
  bool converged() const { return status == StaticStatus::kConverged; }
};

/// The constant part: the Simbody system built for one hexapod and one set of model options.
class CompliantModel {
 public:
  CompliantModel(const HexapodConfig& config, const ModelOptions& options = {});
  ~CompliantModel();
  CompliantModel(const CompliantModel&) = delete;
  CompliantModel& operator=(const CompliantModel&) = delete;

  /// Screw (motor output) angles relative to the housings that command `pose` by the rigid
  /// inverse kinematics, with or without the passive-spiral correction (eqs. 6–13).
  kinematics::Vector6d motorAngles(const kinematics::Pose& pose, bool passive_spiral_correction) const;

  const kinematics::HexapodGeometry& geometry() const;
  const HexapodConfig& config() const;
  const ModelOptions& options() const;

 private:
  friend class ModelWorkspace;
  struct Impl;
  std::unique_ptr<const Impl> impl_;
};

/// The linearized dynamics about a static equilibrium, the screws held at their angles (locked):
/// M·δu̇ + K·δx = δf on the generalized speeds of every mobility but the screws, in the model's
/// order: the platform first (its angular velocity, then its pivot's velocity, both in B), then
/// per leg the housing (six, in the base hinge's frame), the nut on its screw, and the rod when
/// the actuator is compliant; last the screw of each leg whose drive has a servo stiffness
/// (drive.servo_stiffness_Nm_per_rad, reflected to the screw by the harmonic ratio squared,
/// with the rotor's inertia likewise). Positions are perturbed as q ← q + N·δx (N of the Euler
/// angles), so that the rotations of the free bodies are handled as rotations.
struct Linearization {
  Eigen::MatrixXd stiffness;  // K = ∂(−f)/∂x, symmetrized (N/m, N, N·m/rad)
  Eigen::MatrixXd mass;       // M, from Simbody (kg, kg·m, kg·m²)
  /// max|K − Kᵀ| / max|K| before symmetrizing: the load's non-conservative part and the
  /// differencing error, zero for an exact conservative system at equilibrium.
  double asymmetry = 0.0;
  /// Columns: the generalized speeds of every body moving rigidly with the base for a unit base
  /// motion [x, y, z, rx, ry, rz] (m, rad, about B's origin): the influence vectors of base
  /// excitation.
  Eigen::Matrix<double, Eigen::Dynamic, 6> base_motion;
  /// Rows: the pivot's motion [x, y, z, rx, ry, rz] in B from the generalized speeds.
  Eigen::Matrix<double, 6, Eigen::Dynamic> pivot_motion;
  /// The leg (0..5) each coordinate belongs to, −1 for the platform's.
  std::vector<int> leg_of;
  /// The pivot's position in B at the equilibrium (the platform's inboard frame), m.
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  /// Each body's motion per unit generalized speed and its mass, for the mode shapes body by body.
  struct Body {
    std::string name;  // "platform", "housing", "screw", "nut", "rod"
    int leg = -1;      // 0..5; −1 for the platform
    /// Columns per coordinate: [v of the body's origin; ω] in B (m/s, rad/s per unit speed).
    Eigen::Matrix<double, 6, Eigen::Dynamic> motion;
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // in B at the equilibrium, m
    Eigen::Matrix3d R_BF = Eigen::Matrix3d::Identity();  // its axes in B (a leg body's z is along the leg)
    double mass = 0.0;
    Eigen::Vector3d p_origin_com = Eigen::Vector3d::Zero();  // in B, m
    Eigen::Matrix3d central_inertia = Eigen::Matrix3d::Zero();  // about its centre of mass, in B
  };
  std::vector<Body> bodies;
  /// With linearize(step, true): each hinge's own part of the stiffness, ∂(−f_h)/∂x of its
  /// generalized force alone (not symmetrized), base hinges of legs 1..6 then platform hinges 1..6.
  /// Their sum is K but for gravity's and the actuators' parts.
  std::vector<Eigen::MatrixXd> hinge_stiffness;
};

/// Everything a solve changes, for one model. Keep the model alive as long as its workspaces.
class ModelWorkspace {
 public:
  /// `options` are the solver settings of every solve() that names none.
  explicit ModelWorkspace(const CompliantModel& model, const StaticOptions& options = {});
  ~ModelWorkspace();
  ModelWorkspace(const ModelWorkspace&) = delete;
  ModelWorkspace& operator=(const ModelWorkspace&) = delete;

  /// Static equilibrium with the six screw angles held at `motor_angles`, by damped Newton
  /// iteration on the generalized residual force (a step that does not lower the residual is
  /// halved), starting from the rigid-kinematics configuration of
  /// `guess` (usually the commanded pose): platform at the pose, each leg half along its rigid
  /// leg, each nut advanced by the rigid length change. Starting there matters: the motor turns
  /// the screw by many revolutions, and the bushings' torsion coordinate is periodic, so Newton
  /// from far away can find a spurious equilibrium with a nut turned by whole revolutions.
  /// The factored Jacobian is kept for the next solve (chord Newton across nearby commands).
  StaticSolution solve(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess,
                       const StaticOptions& options);
  /// The same with the workspace's own solver settings.
  StaticSolution solve(const kinematics::Vector6d& motor_angles, const kinematics::Pose& guess);
  /// Forgets the factored Jacobian kept from the last solve, so the next solve starts cold.
  void forgetJacobian();

  /// A force (N, in B) applied at a point Q of the platform (p_CoQ_C: from the pivot C, in C)
  /// and a moment (N·m, in B), for every solve from now on.
  void setExternalLoad(const Eigen::Vector3d& force_B, const Eigen::Vector3d& moment_B,
                       const Eigen::Vector3d& p_CoQ_C);

  /// The linearization about the configuration of the last solve (call it after a converged
  /// one), by central differences of the generalized forces with `step` (m and rad); with
  /// `per_hinge`, each hinge's part of the stiffness too (Linearization::hinge_stiffness).
  Linearization linearize(double step = 1e-7, bool per_hinge = false);
  /// The sensitivity of the pivot's pose to the six screw angles at the equilibrium of the last
  /// solve (call it after a converged one): column j is d(poseError(pose, pose_0))/dθ_j (m/rad,
  /// rad/rad), by the implicit function theorem, dq/dθ = −J⁻¹·∂r/∂θ with the solver's factored
  /// Jacobian J and ∂r/∂θ from central differences of the residual, not from whole solves. The
  /// kept J may be from an earlier point of the chord iteration (accurate enough for a Newton
  /// direction); `rebuild` builds it at the equilibrium first.
  kinematics::Matrix6d poseSensitivity(bool rebuild = false, double step = 1e-7);

  /// A number of the model (a joint coordinate, a hinge stiffness, a length offset) varied for a
  /// sensitivity: workspaces of the models built with it at its value plus and minus `step`. They
  /// must have this workspace's structure (the same legs, each with the same kind of actuator)
  /// and its external load; only their states are used, and changed.
  struct VariedModel {
    ModelWorkspace* plus = nullptr;
    ModelWorkspace* minus = nullptr;
    double step = 0.0;  // in the parameter's own unit; the sensitivities are per that unit
  };
  struct ParameterSensitivity {
    /// Column k: d(poseError(pose, pose_0))/dp_k of the pivot (m, rad per the parameter's unit).
    Eigen::Matrix<double, 6, Eigen::Dynamic> pose;
    /// Column k: d(configuration())/dp_k, the equilibrium's shift (zero for the held screws).
    Eigen::MatrixXd configuration;
  };
  /// The sensitivity of the equilibrium of the last solve (call it after a converged one) to
  /// numbers of the model, by the implicit function theorem: dx/dp = −J⁻¹·∂r/∂p with ∂r/∂p a
  /// central difference of the residual of the two varied models at this configuration, not a
  /// difference of whole solves; the pose's own change at a fixed configuration (a number that
  /// moves the frame the pose is of) is added. J is rebuilt at the equilibrium first.
  ParameterSensitivity parameterSensitivity(const std::vector<VariedModel>& varied);

  /// Every generalized coordinate of the model's Simbody state (the unknowns and the screws), for
  /// evaluating a model of the same structure at the same configuration.
  Eigen::VectorXd configuration() const;
  /// Puts the state at `q` (from configuration() of a workspace of a model with the same
  /// structure), e.g. to linearize a varied model where the equilibrium would be.
  void setConfiguration(const Eigen::VectorXd& q);

  /// Work done in this workspace so far.
  struct Counters {
    long solves = 0;
    long failed_solves = 0;
    long iterations = 0;
    long jacobian_builds = 0;
    long residual_evaluations = 0;
  };
  const Counters& counters() const;

  const CompliantModel& model() const;

 private:
  friend struct WorkspaceAccess;  // the model's own units (model_internals.h)
  struct Data;
  std::unique_ptr<Data> data_;
};

}  // namespace hexbench::sim
