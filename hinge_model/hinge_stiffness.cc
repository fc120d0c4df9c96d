#include "hinge_model/hinge_stiffness.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "common/units.h"

namespace hexbench::hinge {
namespace {



std::string entry(int r, int c) { return "K(" + std::to_string(r) + "," + std::to_string(c) + ")"; }

}  // namespace

HingeStiffness asHeldAt(const HingeStiffness& base_side, bool platform_side) {
  return platform_side ? turnedEndForEnd(base_side) : base_side;
}

Matrix6d wrenchAtSection(double z) {
  Matrix6d B = Matrix6d::Identity();
  B(kBendX, kShearY) = z;
  B(kBendY, kShearX) = -z;
  return B;
}

const char* coordinateName(int index) {
  static const char* const kNames[6] = {"bending x", "bending y", "torsion", "shear x", "shear y", "axial"};
  return index >= 0 && index < 6 ? kNames[index] : "unknown";
}

HingeStiffness HingeStiffness::diagonal(const DiagonalStiffness& v) {
  const double values[6] = {v.bending_x, v.bending_y, v.torsion, v.shear_x, v.shear_y, v.axial};
  const char* units[6] = {"N·m/rad", "N·m/rad", "N·m/rad", "N/m", "N/m", "N/m"};
  std::vector<std::string> problems;
  Matrix6d K = Matrix6d::Zero();
  for (int k = 0; k < 6; ++k) {
    if (!(std::isfinite(values[k]) && values[k] > 0.0))
      problems.push_back(std::string(coordinateName(k)) + " stiffness = " + formatNumber(values[k]) +
                         " " + units[k] + ": must be positive and finite");
    K(k, k) = values[k];
  }
  if (!problems.empty()) throw InvalidHinge(problems);
  return HingeStiffness(K);
}

HingeStiffness HingeStiffness::fromMatrix(const Matrix6d& K) {
  std::vector<std::string> problems;
  for (int r = 0; r < 6; ++r)
    for (int c = 0; c < 6; ++c)
      if (!std::isfinite(K(r, c))) problems.push_back(entry(r, c) + " = " + formatNumber(K(r, c)) + " is not finite");
  if (!problems.empty()) throw InvalidHinge(problems);
  // Entries of an FEA export are rounded to a few digits; asymmetry below 1e-6 of the larger
  // diagonal of the pair is rounding, above it is an error in the matrix.
  for (int r = 0; r < 6; ++r)
    for (int c = r + 1; c < 6; ++c) {
      const double scale = std::sqrt(std::abs(K(r, r) * K(c, c)));
      if (std::abs(K(r, c) - K(c, r)) > 1e-6 * scale)
        problems.push_back(entry(r, c) + " = " + formatNumber(K(r, c)) + " differs from " + entry(c, r) +
                           " = " + formatNumber(K(c, r)) + ": the matrix must be symmetric");
    }
  if (!problems.empty()) throw InvalidHinge(problems);
  const Matrix6d symmetric = 0.5 * (K + K.transpose());
  if (symmetric.llt().info() != Eigen::Success) {
    const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(symmetric);
    throw InvalidHinge({"the matrix is not positive definite (smallest eigenvalue " +
                        formatNumber(eig.eigenvalues()[0]) + "): some deformation would store no energy"});
  }
  return HingeStiffness(symmetric);
}

bool HingeStiffness::isDiagonal() const {
  return (K_ - Matrix6d(K_.diagonal().asDiagonal())).cwiseAbs().maxCoeff() == 0.0;
}

HingeStiffness HingeStiffness::scaled(double factor) const { return HingeStiffness(K_ * factor); }

HingeStiffness HingeStiffness::scaledPerCoordinate(const Vector6d& factors) const {
  std::vector<std::string> problems;
  for (int k = 0; k < 6; ++k)
    if (!(std::isfinite(factors[k]) && factors[k] > 0.0))
      problems.push_back(std::string(coordinateName(k)) + " stiffness factor = " + formatNumber(factors[k]) +
                         ": must be positive and finite");
  if (!problems.empty()) throw InvalidHinge(problems);
  // S·K·S entry by entry, with √f·√f replaced by f on the diagonal so a diagonal stiffness
  // scales exactly and the result stays bitwise symmetric.
  const Vector6d s = factors.cwiseSqrt();
  Matrix6d weights = s * s.transpose();
  weights.diagonal() = factors;
  return HingeStiffness(K_.cwiseProduct(weights));
}

HingeDamping HingeDamping::none() { return HingeDamping(); }

HingeDamping HingeDamping::ratio(double damping_ratio, double reference_frequency) {
  std::vector<std::string> problems;
  if (!(std::isfinite(damping_ratio) && damping_ratio >= 0.0 && damping_ratio < 10.0))
    problems.push_back("damping ratio = " + formatNumber(damping_ratio) + ": must be at least 0 and below 10");
  if (!(std::isfinite(reference_frequency) && reference_frequency > 0.0))
    problems.push_back("damping reference frequency = " + formatNumber(reference_frequency) +
                       " Hz: must be positive and finite");
  if (!problems.empty()) throw InvalidHinge(problems);
  HingeDamping d;
  d.kind_ = Kind::kRatio;
  d.damping_ratio_ = damping_ratio;
  d.reference_frequency_ = reference_frequency;
  return d;
}

HingeDamping HingeDamping::explicitValues(const Vector6d& values) {
  std::vector<std::string> problems;
  for (int k = 0; k < 6; ++k)
    if (!(std::isfinite(values[k]) && values[k] >= 0.0))
      problems.push_back(std::string(coordinateName(k)) + " damping = " + formatNumber(values[k]) +
                         ": must be finite and non-negative");
  if (!problems.empty()) throw InvalidHinge(problems);
  HingeDamping d;
  d.kind_ = Kind::kExplicit;
  d.values_ = values;
  return d;
}

Matrix6d HingeDamping::matrix(const HingeStiffness& stiffness) const {
  switch (kind_) {
    case Kind::kNone: return Matrix6d::Zero();
    case Kind::kRatio: return (2.0 * damping_ratio_ / (2.0 * units::kPi * reference_frequency_)) * stiffness.matrix();
    case Kind::kExplicit: return values_.asDiagonal();
  }
  return Matrix6d::Zero();
}

HingeStiffness turnedEndForEnd(const HingeStiffness& stiffness) {
  Vector6d t;
  t << 1, -1, -1, 1, -1, -1;
  return HingeStiffness::fromMatrix(t.asDiagonal() * stiffness.matrix() * t.asDiagonal());
}

}  // namespace hexbench::hinge
