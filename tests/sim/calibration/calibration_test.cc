// Calibration (sim/calibration/calibration.h): the Jacobian of every kind of measurement against
// central differences of whole predictions, identifiability, and fits of synthetic truths.
#include "sim/calibration/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <Eigen/Geometry>

#include "tests/sim/calibration/calibration_fixture.h"

namespace hexbench::sim::calibration {
namespace {

using testing::Fixture;

TEST(Calibration, TheJacobianOfEveryMeasurementAgreesWithDifferencesOfWholeSolves) {
  const Fixture f;
  std::vector<Parameter> parameters = {
      f.each("geometry.joints.base_mm[1][x]", 0.1),      f.each("geometry.joints.platform_mm[2][z]", 0.1),
      f.each("legs[4].actuator.length_offset_mm", 0.05), f.factor("hinge.axial_stiffness_N_per_m", 0.05),
      f.each("payload.center_of_mass_mm[x]", 5.0),       f.each("legs[2].hinge_base.bending_stiffness_Nm_per_rad", 50.0)};
  const kinematics::Pose offset = (kinematics::Pose() << 2e-3, -1e-3, 1e-3, 2e-4, 1e-4, -2e-4).finished();
  std::vector<Measurement> measurements = {f.at(MeasurementKind::kPose, offset, 60.0, "pose"),
                                           f.at(MeasurementKind::kPoints, offset, 90.0, "points"),
                                           f.at(MeasurementKind::kPush, offset, 90.0, "push"),
                                           f.at(MeasurementKind::kFrequency, offset, 30.0, "first mode")};
  const Predictor predictor(f.builder(parameters), parameters, measurements);
  const Eigen::VectorXd mean = predictor.priorMean();
  const Prediction at = predictor.predict(mean, true);
  ASSERT_TRUE(at.ok()) << at.failures.front();
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    // Whole predictions at ±0.1 prior σ: far enough that the solves' convergence noise is small
    // against the change, near enough that the curvature is too.
    const double h = 0.1 * parameters[k].prior_sigma;
    Eigen::VectorXd plus = mean, minus = mean;
    plus[Eigen::Index(k)] += h;
    minus[Eigen::Index(k)] -= h;
    const Prediction p = predictor.predict(plus, false), m = predictor.predict(minus, false);
    ASSERT_TRUE(p.ok() && m.ok());
    for (std::size_t i = 0; i < measurements.size(); ++i) {
      const int a = predictor.offsets()[i], n = measurements[i].size();
      Eigen::VectorXd whole(n);
      if (measurements[i].kind == MeasurementKind::kPose)
        whole = kinematics::poseError(p.values.segment<6>(a), m.values.segment<6>(a)) / (2.0 * h);
      else
        whole = (p.values.segment(a, n) - m.values.segment(a, n)) / (2.0 * h);
      const Eigen::VectorXd ift = at.jacobian.block(a, Eigen::Index(k), n, 1);
      // Compared in the measurement's σ per prior σ: what the fit sees.
      const Eigen::VectorXd scale = measurements[i].sigma.cwiseInverse() * parameters[k].prior_sigma;
      const double size = whole.cwiseProduct(scale).cwiseAbs().maxCoeff();
      const double error = (ift - whole).cwiseProduct(scale).cwiseAbs().maxCoeff();
      std::printf("%-50s %-10s scaled sensitivity %9.3g, difference %9.3g\n", parameters[k].name.c_str(),
                  measurements[i].id.c_str(), size, error);
      // Measured: at most 7e-5 of max(sensitivity, 1) (a frequency's to the hinges' axial
      // stiffness), the static measurements' 2.5e-5 (a push's to it) and below 1e-6 for the
      // geometry; 1e-3 is fourteen times the worst.
      EXPECT_LT(error, 1e-3 * std::max(size, 1.0)) << parameters[k].name << " / " << measurements[i].id;
    }
  }
}

}  // namespace
}  // namespace hexbench::sim::calibration

namespace hexbench::sim::calibration {
namespace {

// A hexapod "as built": each parameter drawn from its prior; what its measurements read, with
// noise of their σ.
struct Truth {
  Eigen::VectorXd p;
  Predictor data;
};
Truth drawTruth(const Predictor& nominal, std::uint64_t seed) {
  RandomStream rng(seed, 1);
  Eigen::VectorXd p = nominal.priorMean();
  for (Eigen::Index k = 0; k < p.size(); ++k) p[k] += nominal.priorSigma()[k] * rng.normal();
  const Prediction at = nominal.predict(p, false);
  if (!at.ok()) throw std::runtime_error(at.failures.front());
  const Eigen::VectorXd measured = withNoise(nominal, at.values, [&] { return rng.normal(); });
  return {p, nominal.withMeasured(measured)};
}

TEST(Calibration, OneSyntheticTruth) {
  const Fixture f;
  std::vector<Parameter> parameters = f.eachOf({"geometry.joints.base_mm[*][*]", "geometry.joints.platform_mm[*][*]"}, 0.1);
  for (const Parameter& p : f.eachOf({"legs[*].actuator.length_offset_mm"}, 0.05)) parameters.push_back(p);
  parameters.push_back(f.factor("hinge.axial_stiffness_N_per_m", 0.1));
  std::vector<Measurement> measurements;
  int n = 0;
  for (double elevation : {90.0, 45.0})
    for (const kinematics::Pose& pose : Fixture::poses(20, 7))
      measurements.push_back(f.at(MeasurementKind::kPose, pose, elevation, "pose " + std::to_string(++n)));
  const Predictor nominal(f.builder(parameters), parameters, measurements);
  const Truth truth = drawTruth(nominal, 1);
  const FitResult r = fit(truth.data);
  std::printf("converged %d (%s), %d iterations, cost %g -> %g, identified %d of %zu\n", r.converged, r.message.c_str(),
              r.iterations, r.cost_before, r.cost_after, r.identifiability.identified, parameters.size());
  int inside = 0;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const double z = (r.estimate[Eigen::Index(k)] - truth.p[Eigen::Index(k)]) / r.sigma()[Eigen::Index(k)];
    inside += std::abs(z) < 1.96;
  }
  std::printf("inside %d of %zu\n", inside, parameters.size());
  for (const std::string& u : r.identifiability.unseen) std::printf("unseen: %s\n", u.c_str());
  std::printf("singular values:");
  for (Eigen::Index k = 0; k < r.identifiability.singular_values.size(); ++k) std::printf(" %.3g", r.identifiability.singular_values[k]);
  std::printf("\n");
}

}  // namespace
}  // namespace hexbench::sim::calibration
