#include "kinematics/forward_kinematics.h"

#include <Eigen/LU>
#include <stdexcept>

#include "kinematics/inverse_kinematics.h"
#include "kinematics/jacobian.h"
#include "common/text.h"

namespace hexbench::kinematics {

const char* toString(ForwardKinematicsStatus status) {
  switch (status) {
    case ForwardKinematicsStatus::kConverged: return "converged";
    case ForwardKinematicsStatus::kMaxIterations: return "not converged (iteration limit)";
    case ForwardKinematicsStatus::kSingular: return "not converged (singular Jacobian)";
    case ForwardKinematicsStatus::kDiverged: return "not converged (diverged)";
    case ForwardKinematicsStatus::kNonFinite: return "not converged (non-finite value)";
  }
  return "unknown";
}

const Pose& ForwardKinematicsResult::pose() const {
  if (!converged()) {
    throw std::logic_error("forward kinematics did not converge; no pose: " + message);
  }
  return pose_;
}

ForwardKinematicsResult solveForwardKinematics(const HexapodGeometry& geometry,
                                               const Vector6d& lengths, const Pose& guess,
                                               const ForwardKinematicsOptions& options) {
  ForwardKinematicsResult result;
  result.pose_ = guess;
  auto fail = [&](ForwardKinematicsStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    return result;
  };
  if (!lengths.allFinite() || !guess.allFinite())
    return fail(ForwardKinematicsStatus::kNonFinite, "leg lengths or guess are not finite");
  if ((lengths.array() <= 0.0).any())
    return fail(ForwardKinematicsStatus::kNonFinite, "leg lengths must be positive");

  Pose& q = result.pose_;
  for (int iteration = 0;; ++iteration) {
    const Vector6d r = legLengths(geometry, q) - lengths;
    result.residual = r.cwiseAbs().maxCoeff();
    result.iterations = iteration;
    if (!std::isfinite(result.residual))
      return fail(ForwardKinematicsStatus::kNonFinite, "an iterate became non-finite");
    if (result.residual <= options.length_tolerance) {
      result.status = ForwardKinematicsStatus::kConverged;
      return result;
    }
    if (iteration == options.max_iterations)
      return fail(ForwardKinematicsStatus::kMaxIterations,
                  "no convergence in " + std::to_string(options.max_iterations) +
                      " iterations: leg length residual " + formatNumber(result.residual) + " m");
    const Eigen::PartialPivLU<Matrix6d> lu(poseJacobian(geometry, q));
    if (!(lu.rcond() >= options.min_rcond))
      return fail(ForwardKinematicsStatus::kSingular,
                  "singular Jacobian at iteration " + std::to_string(iteration) +
                      " (reciprocal condition " + formatNumber(lu.rcond()) + ")");
    const Vector6d step = lu.solve(-r);
    if (!(step.cwiseAbs().maxCoeff() <= options.max_step))
      return fail(ForwardKinematicsStatus::kDiverged,
                  "Newton step of " + formatNumber(step.cwiseAbs().maxCoeff()) +
                      " (m or rad) at iteration " + std::to_string(iteration) +
                      ": the lengths are far from any pose near the guess");
    q += step;
  }
}

ForwardKinematicsResult solveForwardKinematics(const HexapodGeometry& geometry,
                                               const Vector6d& lengths,
                                               const ForwardKinematicsOptions& options) {
  return solveForwardKinematics(geometry, lengths, geometry.homePose(), options);
}

}  // namespace hexbench::kinematics
