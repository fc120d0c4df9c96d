// Forward kinematics: the pose whose rigid leg lengths (eqs. 3–5) equal given lengths, by
// Newton–Raphson on the pose parameters with the closed-form Jacobian.
//
// A hexapod has several assembly modes; Newton finds the one nearest its guess, which is home
// unless given. Cost: 1.7 µs from home to a 6 mm / 0.6° pose (3 iterations) on the reference
// machine (tests/bench/kinematics_benchmark).
#pragma once

#include <string>

#include "kinematics/geometry.h"

namespace hexbench::kinematics {

struct ForwardKinematicsOptions {
  int max_iterations = 30;
  /// Converged when every leg length matches to this, m. Rounding in |l_i| is about 1e-16 m
  /// for 1 m legs, so 1e-13 m is reachable and leaves the pose within about 1e-13 m and rad.
  double length_tolerance = 1e-13;
  /// A Newton step larger than this (m, or rad for angles) means the iteration is leaving the
  /// neighbourhood of its guess: reported as diverged.
  double max_step = 0.5;
  /// Inverse condition estimate of the pose Jacobian below which a step is refused.
  double min_rcond = 1e-12;
};

enum class ForwardKinematicsStatus {
  kConverged,
  kMaxIterations,   // residual still above tolerance after max_iterations
  kSingular,        // Jacobian singular at an iterate
  kDiverged,        // a step exceeded max_step
  kNonFinite,       // NaN or infinity in the input or an iterate
};

const char* toString(ForwardKinematicsStatus status);

class ForwardKinematicsResult {
 public:
  ForwardKinematicsStatus status = ForwardKinematicsStatus::kNonFinite;
  int iterations = 0;
  double residual = 0.0;  // max |L_i(pose) − L_i,target|, m, at the last iterate
  std::string message;    // why it failed; empty when converged

  bool converged() const { return status == ForwardKinematicsStatus::kConverged; }
  /// The solved pose. Throws std::logic_error if the solve did not converge.
  const Pose& pose() const;

 private:
  friend ForwardKinematicsResult solveForwardKinematics(const HexapodGeometry&, const Vector6d&,
                                                        const Pose&,
                                                        const ForwardKinematicsOptions&);
  Pose pose_ = Pose::Zero();
};

/// Solves for the pose with leg lengths `lengths` (m) starting from `guess`.
ForwardKinematicsResult solveForwardKinematics(const HexapodGeometry& geometry,
                                               const Vector6d& lengths, const Pose& guess,
                                               const ForwardKinematicsOptions& options = {});

/// As above, from the home pose.
ForwardKinematicsResult solveForwardKinematics(const HexapodGeometry& geometry,
                                               const Vector6d& lengths,
                                               const ForwardKinematicsOptions& options = {});

}  // namespace hexbench::kinematics
