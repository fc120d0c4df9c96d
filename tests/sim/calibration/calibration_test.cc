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

// Parameters of a tolerance study (home zeros, the joints' x, one factor on the hinges' axial
// stiffness) and tracker readings at poses and elevations with two pushes.
struct Study {
  Fixture f;
  std::vector<Parameter> parameters;
  std::vector<Measurement> measurements;
  std::vector<int> fit_rows, held_rows;
  Study() {
    parameters = f.eachOf({"legs[*].actuator.length_offset_mm"}, 0.02);
    for (const Parameter& p : f.eachOf({"geometry.joints.base_mm[*][x]", "geometry.joints.platform_mm[*][x]"}, 0.05))
      parameters.push_back(p);
    parameters.push_back(f.factor("hinge.axial_stiffness_N_per_m", 0.1));
    int n = 0;
    for (double elevation : {90.0, 45.0})
      for (const kinematics::Pose& pose : Fixture::poses(8, std::uint64_t(elevation))) {
        Measurement m = f.at(MeasurementKind::kPoints, pose, elevation, "fit " + std::to_string(++n));
        m.sigma.setConstant(2e-6);  // a tracker's 2 µm
        measurements.push_back(m);
      }
    for (const Eigen::Vector3d& force : {Eigen::Vector3d(1000, 0, 0), Eigen::Vector3d(0, 1000, 0)}) {
      Measurement m = f.at(MeasurementKind::kPush, kinematics::Pose::Zero(), 90.0, "push");
      m.force = force;
      measurements.push_back(m);
    }
    const int fitted = int(measurements.size());
    for (const kinematics::Pose& pose : Fixture::poses(4, 60)) {
      Measurement m = f.at(MeasurementKind::kPoints, pose, 60.0, "held out");
      m.sigma.setConstant(2e-6);
      measurements.push_back(m);
    }
    for (int i = 0; i < int(measurements.size()); ++i) (i < fitted ? fit_rows : held_rows).push_back(i);
  }
};

// RMS of the residuals in σ.
double rmsInSigma(const Predictor& p, const Prediction& at) {
  return std::sqrt(p.residual(at).cwiseQuotient(p.sigma()).squaredNorm() / double(p.offsets().back()));
}

TEST(Calibration, FiftySyntheticTruthsLieInTheirIntervalsAndTheHeldOutErrorsFallToTheNoise) {
  const Study s;
  const Predictor nominal(s.f.builder(s.parameters), s.parameters, s.measurements);
  int inside = 0, intervals = 0, identified_inside = 0, identified = 0, truths = 0;
  double held_before = 0.0, held_after = 0.0, worst_unseen_move = 0.0;
  std::size_t fewest_unseen = 1000;
  for (std::uint64_t seed = 1; seed <= 50; ++seed, ++truths) {
    const Truth truth = drawTruth(nominal, seed);
    const Predictor fitted = truth.data.subset(s.fit_rows), held = truth.data.subset(s.held_rows);
    const FitResult r = fit(fitted);
    ASSERT_TRUE(r.converged) << r.message;
    const Eigen::VectorXd sigma = r.sigma();
    for (Eigen::Index k = 0; k < sigma.size(); ++k) {
      const bool in = std::abs(r.estimate[k] - truth.p[k]) < 1.96 * sigma[k];
      inside += in;
      ++intervals;
      // Identified: the data told it to better than half its prior σ.
      if (sigma[k] < 0.5 * s.parameters[std::size_t(k)].prior_sigma) identified_inside += in, ++identified;
    }
    held_before += rmsInSigma(held, held.predict(held.priorMean(), false));
    held_after += rmsInSigma(held, held.predict(r.estimate, false));
    // The directions the data cannot see are named and left at the prior, not fitted.
    const Identifiability& id = r.identifiability;
    fewest_unseen = std::min(fewest_unseen, id.unseen.size());
    const Eigen::VectorXd scaled = (r.estimate - nominal.priorMean()).cwiseQuotient(nominal.priorSigma());
    const Eigen::MatrixXd unseen = id.directions.rightCols(Eigen::Index(id.unseen.size()));
    if (unseen.cols() > 0) worst_unseen_move = std::max(worst_unseen_move, (unseen.transpose() * scaled).cwiseAbs().maxCoeff());
  }
  std::printf("%d truths: %d of %d intervals hold the truth (%.1f %%), %d of %d of the identified ones (%.1f %%); held-out "
              "rms %.2f σ before, %.2f σ after; at least %zu directions held at the prior, moved by at most %.2g prior σ\n",
              truths, inside, intervals, 100.0 * inside / intervals, identified_inside, identified,
              100.0 * identified_inside / std::max(identified, 1), held_before / truths, held_after / truths, fewest_unseen,
              worst_unseen_move);
  // 95 % intervals over 950 draws: the count's binomial σ is 0.7 %, so 91–99 % is about ±5 σ.
  EXPECT_GT(double(inside) / intervals, 0.91);
  EXPECT_LT(double(inside) / intervals, 0.99);
  ASSERT_GT(identified, 100);
  EXPECT_GT(double(identified_inside) / identified, 0.91);
  EXPECT_LT(double(identified_inside) / identified, 0.99);
  // The held-out readings: far off before, at the noise after (the 36 numbers of a truth scatter
  // by about 12 % in rms).
  EXPECT_GT(held_before / truths, 3.0);
  EXPECT_LT(held_after / truths, 1.2);
  // The joints' sideways moves are invisible here; they are reported, and not moved (to rounding).
  EXPECT_GE(fewest_unseen, 6u);
  EXPECT_LT(worst_unseen_move, 1e-9);
}

TEST(Calibration, ARobustLossKeepsAnOutlierFromPullingTheFit) {
  const Study s;
  std::vector<Parameter> parameters(s.parameters.begin(), s.parameters.begin() + 6);  // the home zeros
  parameters.push_back(s.parameters.back());
  std::vector<Measurement> rows(s.measurements.begin(), s.measurements.begin() + Eigen::Index(s.fit_rows.size()));
  const Predictor nominal(s.f.builder(parameters), parameters, rows);
  const Truth truth = drawTruth(nominal, 7);
  // One tracker reading 100 µm off (50 σ): a target knocked on its mount.
  Eigen::VectorXd measured = Eigen::VectorXd::Zero(nominal.offsets().back());
  for (std::size_t i = 0; i < rows.size(); ++i)
    measured.segment(nominal.offsets()[i], rows[i].size()) = truth.data.measurements()[i].measured;
  measured[nominal.offsets()[3] + 2] += 100e-6;
  const Predictor data = nominal.withMeasured(measured);
  FitOptions plain, huber, cauchy;
  huber.loss = RobustLoss::kHuber;
  cauchy.loss = RobustLoss::kCauchy;
  const auto error = [&](const FitResult& r) {
    EXPECT_TRUE(r.converged) << r.message;
    return (r.estimate - truth.p).cwiseQuotient(r.sigma()).cwiseAbs().maxCoeff();
  };
  const double without = error(fit(data, plain)), with_huber = error(fit(data, huber)), with_cauchy = error(fit(data, cauchy));
  std::printf("worst error in σ: %.2f with least squares, %.2f with Huber's loss, %.2f with Cauchy's\n", without, with_huber,
              with_cauchy);
  // Measured 9.5 σ, 2.6 σ (Huber's still gives the outlier a linear pull) and
  // 1.6 σ; each is asserted to halve the plain fit's error.
  EXPECT_GT(without, 5.0);
  EXPECT_LT(with_huber, 0.5 * without);
  EXPECT_LT(with_cauchy, 0.5 * without);
}

TEST(Calibration, APlansExpectedSigmaIsTheScatterOfCalibrationsFromItsSimulatedData) {
  const Study s;
  std::vector<Parameter> parameters(s.parameters.begin(), s.parameters.begin() + 6);  // the home zeros
  parameters.push_back(s.parameters.back());                                           // the hinges
  std::vector<Measurement> candidates(s.measurements.begin(), s.measurements.begin() + Eigen::Index(s.fit_rows.size()));
  const Predictor all(s.f.builder(parameters), parameters, candidates);
  const Plan plan = planMeasurements(all, 4);
  const Predictor planned = all.subset(plan.chosen);
  Eigen::VectorXd squared = Eigen::VectorXd::Zero(Eigen::Index(parameters.size()));
  Eigen::VectorXd reported = Eigen::VectorXd::Zero(Eigen::Index(parameters.size()));
  const int truths = 50;
  for (int seed = 1; seed <= truths; ++seed) {
    const Truth truth = drawTruth(planned, std::uint64_t(100 + seed));
    const FitResult r = fit(truth.data);
    ASSERT_TRUE(r.converged) << r.message;
    squared += (r.estimate - truth.p).cwiseAbs2();
    reported += r.sigma();
  }
  const Eigen::VectorXd achieved = (squared / truths).cwiseSqrt();
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    const Eigen::Index i = Eigen::Index(k);
    std::printf("%-40s prior σ %.3g, expected %.3g, achieved %.3g (ratio %.2f), reported %.3g\n", parameters[k].name.c_str(),
                parameters[k].prior_sigma, plan.expected_sigma[i], achieved[i], achieved[i] / plan.expected_sigma[i],
                reported[i] / truths);
    // The rms of 50 errors scatters by 1/√100 = 10 %: 0.7–1.3 is three of those.
    EXPECT_GT(achieved[i] / plan.expected_sigma[i], 0.7) << parameters[k].name;
    EXPECT_LT(achieved[i] / plan.expected_sigma[i], 1.3) << parameters[k].name;
  }
  // A plan of 4 of the 18 candidates already tells the home zeros to a few % of their prior.
  for (int k = 0; k < 6; ++k) EXPECT_LT(plan.expected_sigma[k] / parameters[std::size_t(k)].prior_sigma, 0.2);
}

}  // namespace
}  // namespace hexbench::sim::calibration
