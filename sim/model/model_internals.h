// The compliant model's internals, shared by its units: model building (compliant_model.cc), the
// static solver (static_solver.cc), the linearization (linearization.cc) and the comparison-only
// integrators (model_comparison.cc). Private to sim/model: nothing else includes it, and it is
// where Simbody's types are (compliant_model.h holds none, docs/simbody-traps.md trap 2).
#pragma once

#include <Simbody.h>

#include <Eigen/LU>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/model/compliant_model.h"
#include "sim/model/hinge_force.h"
#include "sim/model/platform_load.h"

namespace hexbench::sim {

struct CompliantModel::Impl {
  Impl(const HexapodConfig& c, const ModelOptions& o);

  const HexapodConfig config;
  const ModelOptions options;
  const kinematics::HexapodGeometry geometry;
  // Each leg's screw mobilizer pitch, m per rad of the nut relative to the screw: lead/2π,
  // negative for a left-hand thread.
  const std::array<double, 6> signed_pitch;
  // m: at least 1 m and at least the size of the hexapod; positions are rounded relative to it.
  const double length_scale;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter;
  SimTK::GeneralForceSubsystem forces;
  SimTK::MobilizedBody::Free platform;
  std::array<SimTK::MobilizedBody::Free, 6> housings;
  std::array<SimTK::MobilizedBody::Pin, 6> screws;
  std::array<SimTK::MobilizedBody::Screw, 6> nuts;
  std::array<SimTK::MobilizedBody::Slider, 6> rods;  // only with a finite actuator stiffness
  std::array<SimTK::MobilizedBody, 6> upper;         // what the platform hinge holds: rod or nut
  std::array<const HingeForce*, 6> base_hinges{}, platform_hinges{};  // owned by the force subsystem
  const PlatformLoad* load = nullptr;                                  // owned by the force subsystem
  std::vector<SimTK::Force::MobilityLinearDamper> dampers;  // in the order of u_index
  SimTK::State default_state;  // realized to Model, Euler angles on; copied into each workspace
  std::vector<int> q_index, u_index;  // the unknowns: every mobility but the screw pins
  // Where each leg's unknowns are among them (the platform's six come first) and how many.
  std::array<std::size_t, 6> leg_first{}, leg_count{};
};

struct ModelWorkspace::Data {
  Data(const CompliantModel& owner, const StaticOptions& solver_options);

  // Every body where the rigid kinematics put it for `pose`, screws at `motor_angles`.
  void setRigidConfiguration(const kinematics::Pose& pose, const kinematics::Vector6d& motor_angles);

  // Jᵀ·F + mobility forces for every mobility (docs/simbody-traps.md: the negative of Simbody's
  // residual force ignoring constraints).
  SimTK::Vector generalizedForces();

  // The generalized forces on the unknown mobilities (everything but the screws).
  Eigen::VectorXd residual();

  Eigen::VectorXd unknowns() const;

  void setUnknowns(const Eigen::VectorXd& x);

  // ∂r/∂x by central differences, one column at a time (2n residual evaluations): for
  // comparison with jacobian() only.
  Eigen::MatrixXd denseJacobian(double h);

  // ∂r/∂x_k by a central difference of step h about x0 (the unknowns are left perturbed).
  Eigen::VectorXd column(const Eigen::VectorXd& x0, Eigen::Index k, double h);

  // The spatial force (moment about the platform body's origin, the pivot C; force; in Ground) each leg's platform
  // hinge applies to the platform, at the current configuration (realized to Position).
  std::array<SimTK::SpatialVec, 6> platformHingeForces();

  // ∂r/∂x by central differences in 12 + 2·max(n_leg) residual evaluations instead of 2n (26
  // instead of 96 for rigid actuators), grouping columns Curtis–Powell–Reid style. The structure:
  // leg i's residual depends on the platform's unknowns and its own only, the platform's on
  // everything. So the platform's six columns are differenced one by one, and the j-th unknown of
  // every leg together: each leg's rows see only its own perturbation. The platform's rows of a
  // grouped column would mix the legs, but they are a sum over the legs' platform hinges, each
  // depending on the platform (not perturbed then) and its own leg only: each hinge's force on the
  // platform is differenced on its own and mapped to the platform's rows by the platform
  // mobilizer's Jacobian transpose (constant while the platform is not perturbed).
  Eigen::MatrixXd jacobian(double h);

  // Factors the Jacobian at x (the current configuration) and sets the tolerances from it;
  // says why not when it is not finite or singular.
  //
  // Tolerances on the problem's own scale: every coordinate is known only to its rounding,
  // about ε·max(|x_j|, L) with L the size of the hexapod, so each residual component carries a
  // rounding noise of about ε·Σ_j |J_kj|·max(|x_j|, L) (1e-5 N for a 1e11 N/m hinge, 1e-7 N for
  // the paper's), and that noise moves the solution by up to |J⁻¹|·noise. A component's tolerance
  // is the user's absolute tolerance or kNoiseFactor times its noise, whichever is larger, so a
  // stiff hexapod converges to its rounding floor instead of failing above it, and a soft one is
  // still held to the absolute tolerances.
  std::optional<std::string> buildJacobian(const Eigen::VectorXd& x, const StaticOptions& solver);

  // ∂q for a perturbation dx of the generalized speeds `coords` (indices into u; the others
  // zero): N·dx, N at the current configuration.
  SimTK::Vector qPerturbation(const std::vector<int>& coords, const Eigen::VectorXd& dx) const;

  double scaledResidual(const Eigen::VectorXd& r) const;

  bool stepWithinTolerance(const Eigen::VectorXd& step) const;

  const CompliantModel& model;
  const CompliantModel::Impl& m;
  const StaticOptions options;
  SimTK::State state;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
  bool have_jacobian = false;
  Eigen::VectorXd residual_tolerance, step_tolerance;  // per unknown, set with the Jacobian
  Counters counters;
  // Scratch for platformHingeForces().
  SimTK::Vector_<SimTK::SpatialVec> scratch_body_forces{m.matter.getNumBodies()};
  SimTK::Vector_<SimTK::Vec3> scratch_particle_forces;
  SimTK::Vector scratch_mobility_forces;
};

/// How the model's own units reach a workspace's data.
struct WorkspaceAccess {
  static ModelWorkspace::Data& data(ModelWorkspace& workspace) { return *workspace.data_; }
};

}  // namespace hexbench::sim
