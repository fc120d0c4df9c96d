// Calibration: numbers of the hexapod's model fitted to what was measured on the built one, and
// what the measurements cannot tell (issue 28).
//
// The parameters p are numbers of the hexapod description (key paths, or one factor on several),
// each with a prior (mean, σ). A measurement is a commanded state of the hexapod (screw angles,
// elevation, payload, temperature) and what was read: the pivot's pose (6 DOF), the positions of
// target points on the platform (a laser tracker), the displacement of a pushed point, or a
// natural frequency. The prediction of each is the compliant model's static equilibrium (or its
// modes); its Jacobian with respect to p comes from the implicit function theorem at each
// equilibrium (ModelWorkspace::parameterSensitivity), never from differences of whole solves.
//
// The fit: the weighted residuals W·(measured − predicted) and the prior residuals
// (p − μ)/σ_prior, by Levenberg–Marquardt (Ceres Solver), optionally with a robust loss. With
// D = diag(σ_prior) and Js = W·J·D (the scaled Jacobian at the start), the directions of Js's
// right singular vectors whose singular value is below a threshold are what the data cannot see:
// they are named in parameters and held at their prior, and the fit moves p only in the
// others: p = μ + D·V_id·z.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/pose.h"
#include "sim/config/hexapod_config.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim::calibration {

/// One fitted number: a key path of the hexapod file, or a factor on several.
struct Parameter {
  std::string name;                // the key path, or the pattern of a group
  std::vector<std::string> paths;  // what it writes
  std::vector<double> nominal;     // each path's nominal value, in its key's unit
  bool factor = false;             // a group: the value multiplies each path's nominal
  std::string unit;                // of the value: the key's unit symbol, or "" for a factor
  double prior_mean = 0.0;         // in the value's unit (1 for a factor at its nominal)
  double prior_sigma = 0.0;        // > 0
  /// The value written at each path for a parameter value v.
  std::vector<double> written(double v) const;
};

enum class MeasurementKind { kPose, kPoints, kPush, kFrequency };
const char* nameOf(MeasurementKind kind);

/// One measurement: the commanded state and what was read, SI throughout.
struct Measurement {
  MeasurementKind kind = MeasurementKind::kPose;
  std::string id;     // the row's name, for the tables
  std::string where;  // FILE:LINE of its row
  bool held_out = false;  // kept out of the fit, for validation
  /// The command as given: a pose (displacement from home) or, when `by_lengths`, each leg's
  /// length change from home as the drive counts it (m).
  kinematics::Pose command = kinematics::Pose::Zero();
  bool by_lengths = false;
  kinematics::Vector6d command_lengths = kinematics::Vector6d::Zero();
  kinematics::Vector6d motor_angles = kinematics::Vector6d::Zero();  // the screw angles commanded (rad)
  kinematics::Pose guess = kinematics::Pose::Zero();  // where the solve starts (the commanded pose)
  double elevation = 1.5707963267948966;  // rad
  bool payload = true;
  double temperature_offset = 0.0;  // K above the legs' reference
  std::vector<Eigen::Vector3d> targets;  // kPoints: each target point in C (m)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // kPush: N in B
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // kPush: where, in C (m)
  /// kPush: only the displacement along the force is read (1 component), as a stiffness is.
  bool along_force = false;
  int mode = 0;                                     // kFrequency: 0-based, ascending frequency
  /// What was read (kPose: the pivot's pose [x, y, z, α, β, γ] in B; kPoints: each target's x, y,
  /// z in B; kPush: the point's displacement in B, or along the force; kFrequency: Hz).
  Eigen::VectorXd measured;
  Eigen::VectorXd sigma;  // per component, same units, > 0
  /// The names of its components ("x", "t2y", "f"), for the tables.
  std::vector<std::string> componentNames() const;
  int size() const;
};

/// Builds the hexapod at parameter values p (throws ConfigError or InvalidGeometry when it is not
/// a valid hexapod): the caller writes them into its description and reads it.
using HexapodBuilder = std::function<HexapodConfig(const Eigen::VectorXd& p)>;

/// Predictions of every measurement and their Jacobian.
struct Prediction {
  Eigen::VectorXd values;    // stacked, in measurement order; the residual is measured − values
  Eigen::MatrixXd jacobian;  // d values / dp (when asked)
  std::vector<std::string> failures;  // "row r (FILE:LINE): why"; empty when every solve converged
  std::vector<bool> failed;           // per measurement: its values are NaN, its failure said
  bool ok() const { return failures.empty(); }
};

class Predictor {
 public:
  Predictor(HexapodBuilder builder, std::vector<Parameter> parameters, std::vector<Measurement> measurements,
            StaticOptions solver = {});
  /// The predictions at p, with the Jacobian when `jacobian`.
  Prediction predict(const Eigen::VectorXd& p, bool jacobian) const;
  /// The residual "measured − predicted" in its measurement's terms (a pose's rotation as the
  /// rotation vector of R_measured·R_predictedᵀ), stacked.
  Eigen::VectorXd residual(const Prediction& prediction) const;
  const std::vector<Parameter>& parameters() const { return parameters_; }
  const std::vector<Measurement>& measurements() const { return measurements_; }
  /// Where each measurement's components start in the stacked vectors; the total last.
  const std::vector<int>& offsets() const { return offsets_; }
  Eigen::VectorXd priorMean() const;
  Eigen::VectorXd priorSigma() const;
  /// The stacked σ of the measurements.
  Eigen::VectorXd sigma() const;
  /// A copy reading `measured` instead (stacked, in this predictor's order): simulated data.
  Predictor withMeasured(const Eigen::VectorXd& measured) const;
  /// A copy with only the measurements `rows` (indices), e.g. those kept in the fit.
  Predictor subset(const std::vector<int>& rows) const;

 private:
  HexapodBuilder builder_;
  std::vector<Parameter> parameters_;
  std::vector<Measurement> measurements_;
  std::vector<int> offsets_;
  StaticOptions solver_;
};

/// `values` (stacked as `predictor` stacks its measurements) with noise of each measurement's σ
/// drawn from `normal` (standard normal numbers): added to each component, a pose's rotation as a
/// small rotation about B's axes.
Eigen::VectorXd withNoise(const Predictor& predictor, const Eigen::VectorXd& values, const std::function<double()>& normal);

/// What the data can and cannot tell, from the scaled Jacobian Js = W·J·D.
struct Identifiability {
  Eigen::VectorXd singular_values;  // descending, one per parameter (0 beyond the data's count)
  Eigen::MatrixXd directions;       // columns: the right singular vectors, in scaled parameters
  int identified = 0;               // how many singular values are at or above the threshold
  double threshold = 0.0;
  /// Per direction below the threshold: what it is, in parameters ("0.71 × A together with
  /// 0.70 × B").
  std::vector<std::string> unseen;
  int measured_numbers = 0;  // components of the measurements in the fit
};
Identifiability identifiability(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& sigma,
                                const std::vector<Parameter>& parameters, double threshold);
/// A direction v (scaled parameters) in words: its largest components, with their signs.
std::string describeDirection(const Eigen::VectorXd& v, const std::vector<Parameter>& parameters);

enum class RobustLoss { kNone, kHuber, kCauchy };

struct FitOptions {
  double threshold = 1.0;  // singular value of Js below which a direction is held at its prior
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale = 3.0;  // in σ of the measurement: residuals beyond it are down-weighted
  int max_iterations = 50;
  double function_tolerance = 1e-10;
  double parameter_tolerance = 1e-10;
};

struct FitResult {
  bool converged = false;
  std::string message;  // Ceres' report line; why not, when it did not converge
  int iterations = 0;
  Eigen::VectorXd estimate;    // p
  Eigen::MatrixXd covariance;  // of p: Ceres' in the fitted directions, the prior's in the others
  Eigen::VectorXd sigma() const { return covariance.diagonal().cwiseSqrt(); }
  Eigen::MatrixXd correlation() const;
  Identifiability identifiability;
  Prediction before, after;  // at the prior mean and at the estimate
  double cost_before = 0.0, cost_after = 0.0;  // ½ Σ (weighted residual)² of the data
};

/// Fits `predictor`'s parameters to its measurements (all of them: hold measurements out with
/// Predictor::subset first). The identifiable directions are those of the Jacobian at the prior mean.
FitResult fit(const Predictor& predictor, const FitOptions& options = {});

/// D-optimal choice: from candidates (each measurement's Jacobian rows at the prior mean, given
/// by `predictor` over all candidates), greedily the `count` that most increase log det of the
/// Fisher information JᵀWᵀWJ + D⁻², in order. Returns their indices and each parameter's expected
/// σ with them.
struct Plan {
  std::vector<int> chosen;
  Eigen::VectorXd expected_sigma;      // of each parameter, with the chosen measurements
  std::vector<double> log_det_gain;    // what each choice added
};
Plan planMeasurements(const Predictor& candidates, int count);

}  // namespace hexbench::sim::calibration
