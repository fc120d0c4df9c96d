#include "sim/model/compensation.h"

#include <Eigen/LU>
#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/text.h"
#include "kinematics/geometry.h"
#include "kinematics/limits.h"

namespace hexbench::sim {

kinematics::Pose rigidPoseOf(const CompliantModel& model, const kinematics::Vector6d& motor_angles,
                             const kinematics::Pose& guess) {
  kinematics::Pose pose = guess;
  for (int iteration = 0; iteration < 20; ++iteration) {
    const kinematics::Vector6d r = model.motorAngles(pose, true) - motor_angles;
    kinematics::Matrix6d J;
    for (int k = 0; k < 6; ++k) {
      constexpr double h = 1e-7;  // m and rad
      kinematics::Pose a = pose, b = pose;
      a[k] += h;
      b[k] -= h;
      J.col(k) = (model.motorAngles(a, true) - model.motorAngles(b, true)) / (2.0 * h);
    }
    const kinematics::Vector6d step = J.partialPivLu().solve(r);
    pose -= step;
    if (step.cwiseAbs().maxCoeff() < 1e-14) break;
  }
  return pose;
}

Eigen::VectorXd fitPolynomial(const std::vector<double>& x, const std::vector<double>& y, int order) {
  const Eigen::Index n = Eigen::Index(x.size());
  double lo = x.front(), hi = x.front();
  for (double v : x) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double mid = 0.5 * (lo + hi), half = hi > lo ? 0.5 * (hi - lo) : 1.0;
  Eigen::MatrixXd A(n, order + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = (x[std::size_t(i)] - mid) / half;
    double power = 1.0;
    for (int j = 0; j <= order; ++j, power *= t) A(i, j) = power;
    b[i] = y[std::size_t(i)];
  }
  const Eigen::VectorXd a = A.colPivHouseholderQr().solve(b);  // in t = (x − mid)/half
  // Σ a_j·((x − mid)/half)^j expanded in powers of x: binomials.
  Eigen::VectorXd c = Eigen::VectorXd::Zero(order + 1);
  for (int j = 0; j <= order; ++j) {
    double binomial = 1.0;  // C(j, i)
    for (int i = 0; i <= j; ++i) {
      c[i] += a[j] * binomial * std::pow(-mid, j - i) / std::pow(half, j);
      binomial = binomial * double(j - i) / double(i + 1);
    }
  }
  return c;
}

double evaluatePolynomial(const Eigen::VectorXd& c, double x) {
  double y = 0.0;
  for (Eigen::Index i = c.size() - 1; i >= 0; --i) y = y * x + c[i];
  return y;
}

Eigen::VectorXd fitHarmonic(const std::vector<double>& e, const std::vector<double>& y, int order) {
  const Eigen::Index n = Eigen::Index(e.size());
  Eigen::MatrixXd A(n, 2 * order + 1);
  Eigen::VectorXd b(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    A(i, 0) = 1.0;
    for (int k = 1; k <= order; ++k) {
      A(i, 2 * k - 1) = std::cos(k * e[std::size_t(i)]);
      A(i, 2 * k) = std::sin(k * e[std::size_t(i)]);
    }
    b[i] = y[std::size_t(i)];
  }
  return A.colPivHouseholderQr().solve(b);
}

double evaluateHarmonic(const Eigen::VectorXd& c, double e) {
  double y = c[0];
  for (Eigen::Index k = 1; 2 * k < c.size(); ++k) y += c[2 * k - 1] * std::cos(double(k) * e) + c[2 * k] * std::sin(double(k) * e);
  return y;
}

kinematics::Vector6d thermalScrewAngles(const CompliantModel& model, double temperature_offset) {
  kinematics::Vector6d angles;
  for (int i = 0; i < kinematics::kNumLegs; ++i)
    angles[i] = -model.config().legDrive(i).thermal_expansion * temperature_offset /
                kinematics::signedPitch(model.geometry().actuator(i));  // lengthens: active length = −pitch·θ
  return angles;
}

CompensatedCommand compensate(ModelWorkspace& workspace, const kinematics::Pose& desired,
                              const CompensationOptions& options) {
  const CompliantModel& model = workspace.model();
  CompensatedCommand c;
  c.rigid_motor_angles = model.motorAngles(desired, true);
  c.motor_angles = c.rigid_motor_angles;
  const kinematics::Vector6d thermal = thermalScrewAngles(model, options.temperature_offset);
  const auto within = [&](const kinematics::Vector6d& e) {
    return e.head<3>().cwiseAbs().maxCoeff() <= options.position_tolerance &&
           e.tail<3>().cwiseAbs().maxCoeff() <= options.rotation_tolerance;
  };
  // A weighted size of the error, to see that a step helps: rotations by the hexapod's size.
  const double length = model.geometry().characteristicLength();
  const auto size = [&](const kinematics::Vector6d& e) {
    return std::max(e.head<3>().cwiseAbs().maxCoeff(), length * e.tail<3>().cwiseAbs().maxCoeff());
  };
  Eigen::PartialPivLU<kinematics::Matrix6d> sensitivity;
  bool have_sensitivity = false;
  double previous = std::numeric_limits<double>::infinity();
  kinematics::Pose guess = desired;
  for (c.iterations = 0;; ++c.iterations) {
    // Started where the rigid kinematics put the platform for these screw angles: each nut then
    // sits on its screw's own turn, so that a correction of more than half a lead cannot land on
    // an equilibrium a whole turn away (the hinges' torsion is periodic).
    guess = rigidPoseOf(model, c.motor_angles + thermal, guess);
    c.solution = workspace.solve(c.motor_angles + thermal, guess);
    if (!c.solution.converged()) {
      c.message = "the equilibrium of a trial command did not converge (" + std::string(toString(c.solution.status)) +
                  ": " + c.solution.message + ")";
      return c;
    }
    c.residual = kinematics::poseError(c.solution.pose, desired);
    if (within(c.residual)) {
      c.converged = true;
      // The command's screw angles as leg lengths and hinge angles of the rigid kinematics: a
      // command beyond a stroke or a stop is not one to hand out.
      const kinematics::Pose commanded = rigidPoseOf(model, c.motor_angles, desired);
      for (const kinematics::LimitCheck& v : kinematics::checkLimits(model.geometry(), commanded).violations)
        c.limit_violations.push_back(v.describe());
      return c;
    }
    if (c.iterations == options.max_iterations) {
      c.message = "no convergence in " + std::to_string(options.max_iterations) + " iterations: pose residual " +
                  formatNumber(c.residual.head<3>().cwiseAbs().maxCoeff()) + " m, " +
                  formatNumber(c.residual.tail<3>().cwiseAbs().maxCoeff()) + " rad";
      return c;
    }
    // A kept sensitivity that no longer halves the error is rebuilt at the current command.
    const double now = size(c.residual);
    if (!have_sensitivity || now > 0.5 * previous) {
      sensitivity.compute(workspace.poseSensitivity(have_sensitivity));
      have_sensitivity = true;
      if (!(std::abs(sensitivity.determinant()) > 0.0)) {
        c.message = "the pose does not depend on the screw angles (singular sensitivity)";
        return c;
      }
    }
    previous = now;
    c.motor_angles -= sensitivity.solve(c.residual);
  }
}

}  // namespace hexbench::sim
