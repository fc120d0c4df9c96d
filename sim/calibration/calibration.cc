// Calibration's predictions, their Jacobians, identifiability, the fit and the measurement plan
// (calibration.h).
//
// Tests: tests/sim/calibration/calibration_test.cc (the Jacobian against central differences,
//  synthetic truths, the paper's lateral stiffness).
#include "sim/calibration/calibration.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <utility>

#include "common/text.h"
#include "sim/model/compensation.h"
#include "sim/model/modal.h"

namespace hexbench::sim::calibration {

std::vector<double> Parameter::written(double v) const {
  std::vector<double> out(nominal.size());
  for (std::size_t k = 0; k < nominal.size(); ++k) out[k] = factor ? nominal[k] * v : v;
  return out;
}

const char* nameOf(MeasurementKind kind) {
  switch (kind) {
    case MeasurementKind::kPose: return "pose";
    case MeasurementKind::kPoints: return "points";
    case MeasurementKind::kPush: return "push";
    case MeasurementKind::kFrequency: return "frequency";
  }
  return "";
}

int Measurement::size() const {
  switch (kind) {
    case MeasurementKind::kPose: return 6;
    case MeasurementKind::kPoints: return 3 * int(targets.size());
    case MeasurementKind::kPush: return along_force ? 1 : 3;
    case MeasurementKind::kFrequency: return 1;
  }
  return 0;
}

std::vector<std::string> Measurement::componentNames() const {
  switch (kind) {
    case MeasurementKind::kPose: return {"x", "y", "z", "rx", "ry", "rz"};
    case MeasurementKind::kPush: return along_force ? std::vector<std::string>{"along"} : std::vector<std::string>{"dx", "dy", "dz"};
    case MeasurementKind::kFrequency: return {"f"};
    case MeasurementKind::kPoints: {
      std::vector<std::string> names;
      for (std::size_t t = 0; t < targets.size(); ++t)
        for (const char* axis : {"x", "y", "z"}) names.push_back("t" + std::to_string(t + 1) + axis);
      return names;
    }
  }
  return {};
}

Predictor::Predictor(HexapodBuilder builder, std::vector<Parameter> parameters, std::vector<Measurement> measurements,
                     StaticOptions solver)
    : builder_(std::move(builder)), parameters_(std::move(parameters)), measurements_(std::move(measurements)),
      solver_(solver) {
  offsets_.push_back(0);
  for (const Measurement& m : measurements_) offsets_.push_back(offsets_.back() + m.size());
}

Eigen::VectorXd Predictor::priorMean() const {
  Eigen::VectorXd v(Eigen::Index(parameters_.size()));
  for (std::size_t k = 0; k < parameters_.size(); ++k) v[Eigen::Index(k)] = parameters_[k].prior_mean;
  return v;
}

Eigen::VectorXd Predictor::priorSigma() const {
  Eigen::VectorXd v(Eigen::Index(parameters_.size()));
  for (std::size_t k = 0; k < parameters_.size(); ++k) v[Eigen::Index(k)] = parameters_[k].prior_sigma;
  return v;
}

Eigen::VectorXd Predictor::sigma() const {
  Eigen::VectorXd s(offsets_.back());
  for (std::size_t i = 0; i < measurements_.size(); ++i) s.segment(offsets_[i], measurements_[i].size()) = measurements_[i].sigma;
  return s;
}

Predictor Predictor::withMeasured(const Eigen::VectorXd& measured) const {
  Predictor p = *this;
  for (std::size_t i = 0; i < p.measurements_.size(); ++i)
    p.measurements_[i].measured = measured.segment(offsets_[i], p.measurements_[i].size());
  return p;
}

Predictor Predictor::subset(const std::vector<int>& rows) const {
  std::vector<Measurement> kept;
  for (int r : rows) kept.push_back(measurements_[std::size_t(r)]);
  return Predictor(builder_, parameters_, std::move(kept), solver_);
}

Eigen::VectorXd Predictor::residual(const Prediction& prediction) const {
  Eigen::VectorXd r(offsets_.back());
  for (std::size_t i = 0; i < measurements_.size(); ++i) {
    const Measurement& m = measurements_[i];
    const Eigen::VectorXd predicted = prediction.values.segment(offsets_[i], m.size());
    if (m.kind == MeasurementKind::kPose)
      r.segment<6>(offsets_[i]) = kinematics::poseError(m.measured, predicted);
    else
      r.segment(offsets_[i], m.size()) = m.measured - predicted;
  }
  return r;
}

namespace {

// The position of a point p_CoT_C of the platform in B at `pose`, and its Jacobian from the
// pose's sensitivity S (rows: translation, rotation vector).
Eigen::Vector3d pointAt(const kinematics::Pose& pose, const Eigen::Vector3d& p_CoT_C) {
  const kinematics::Transform X = kinematics::transformFromPose(pose);
  return X.p_BoPo_B + X.R_BP * p_CoT_C;
}
Eigen::MatrixXd pointSensitivity(const kinematics::Pose& pose, const Eigen::Vector3d& p_CoT_C, const Eigen::MatrixXd& S) {
  const Eigen::Vector3d r = kinematics::transformFromPose(pose).R_BP * p_CoT_C;
  Eigen::Matrix3d cross;  // ω × r = −[r]× ω
  cross << 0, r.z(), -r.y(), -r.z(), 0, r.x(), r.y(), -r.x(), 0;
  return S.topRows(3) + cross * S.bottomRows(3);
}

// One model and its workspace per condition, for the parameters at p and each varied ± step.
struct ConditionModels {
  std::unique_ptr<CompliantModel> model;
  std::unique_ptr<ModelWorkspace> workspace;
  std::vector<std::unique_ptr<CompliantModel>> varied_models;
  std::vector<std::unique_ptr<ModelWorkspace>> varied_workspaces;
  std::vector<ModelWorkspace::VariedModel> varied;
  // The same at ±0.1 prior σ, for the frequencies' derivatives (frequencyOf); made when needed.
  std::vector<std::unique_ptr<CompliantModel>> wide_models;
  std::vector<std::unique_ptr<ModelWorkspace>> wide_workspaces;
  std::vector<ModelWorkspace::VariedModel> wide;
  void setLoad(const Eigen::Vector3d& force, const Eigen::Vector3d& point) {
    workspace->setExternalLoad(force, Eigen::Vector3d::Zero(), point);
    for (auto& w : varied_workspaces) w->setExternalLoad(force, Eigen::Vector3d::Zero(), point);
  }
};

// Models at each varied parameter set, for one condition, with their workspaces.
void addVaried(std::vector<std::unique_ptr<CompliantModel>>& models, std::vector<std::unique_ptr<ModelWorkspace>>& workspaces,
               std::vector<ModelWorkspace::VariedModel>& varied,
               const std::vector<std::pair<HexapodConfig, HexapodConfig>>& configs, const std::vector<double>& steps,
               const ModelOptions& options, const StaticOptions& solver) {
  for (std::size_t k = 0; k < configs.size(); ++k) {
    ModelWorkspace::VariedModel v;
    v.step = steps[k];
    for (int sign = 0; sign < 2; ++sign) {
      models.push_back(std::make_unique<CompliantModel>(sign == 0 ? configs[k].first : configs[k].second, options));
      workspaces.push_back(std::make_unique<ModelWorkspace>(*models.back(), solver));
      (sign == 0 ? v.plus : v.minus) = workspaces.back().get();
    }
    varied.push_back(v);
  }
}

// The mode frequency (Hz) and, with `sensitivity`, its derivative by the eigenvalue's first-order
// perturbation dλ = φᵀ(dK − λ·dM)φ (φ M-orthonormal), dK and dM central differences of the wide
// varied models (±0.1 prior σ: the linearization's own differencing noise, about 1e-9 of K, would
// swamp a difference over 1e-3 σ) linearized at the equilibrium shifted by ±step·dq/dp (the
// equilibrium to first order).
std::pair<double, Eigen::RowVectorXd> frequencyOf(ConditionModels& c, int mode,
                                                   const ModelWorkspace::ParameterSensitivity* sensitivity,
                                                   double length) {
  const Linearization lin = c.workspace->linearize();
  const ModalAnalysis modal = modalAnalysis(lin, length);
  if (mode >= int(modal.modes.size()))
    throw std::runtime_error("the model has " + std::to_string(modal.modes.size()) + " modes, not " + std::to_string(mode + 1));
  const Mode& m = modal.modes[std::size_t(mode)];
  Eigen::RowVectorXd d = Eigen::RowVectorXd::Zero(Eigen::Index(c.wide.size()));
  if (sensitivity == nullptr) return {m.frequency, d};
  const Eigen::VectorXd q0 = c.workspace->configuration();
  const double lambda = std::pow(2.0 * M_PI * m.frequency, 2);
  for (std::size_t k = 0; k < c.wide.size(); ++k) {
    const ModelWorkspace::VariedModel& v = c.wide[k];
    const Eigen::VectorXd dq = sensitivity->configuration.col(Eigen::Index(k));
    v.plus->setConfiguration(q0 + v.step * dq);
    const Linearization plus = v.plus->linearize();
    v.minus->setConfiguration(q0 - v.step * dq);
    const Linearization minus = v.minus->linearize();
    const Eigen::MatrixXd dK = (plus.stiffness - minus.stiffness) / (2.0 * v.step);
    const Eigen::MatrixXd dM = (plus.mass - minus.mass) / (2.0 * v.step);
    const double dlambda = m.shape.dot((dK - lambda * dM) * m.shape);
    d[Eigen::Index(k)] = dlambda / (8.0 * M_PI * M_PI * m.frequency);  // f = √λ/2π
  }
  return {m.frequency, d};
}

}  // namespace

Prediction Predictor::predict(const Eigen::VectorXd& p, bool jacobian) const {
  Prediction out;
  const Eigen::Index n = Eigen::Index(parameters_.size());
  out.values = Eigen::VectorXd::Zero(offsets_.back());
  out.failed.assign(measurements_.size(), false);
  if (jacobian) out.jacobian = Eigen::MatrixXd::Zero(offsets_.back(), n);
  HexapodConfig config;
  std::vector<std::pair<HexapodConfig, HexapodConfig>> varied_configs, wide_configs;
  std::vector<double> steps, wide_steps;
  bool frequencies = false;
  for (const Measurement& m : measurements_) frequencies = frequencies || m.kind == MeasurementKind::kFrequency;
  try {
    config = builder_(p);
    const auto vary = [&](double fraction, std::vector<std::pair<HexapodConfig, HexapodConfig>>& configs,
                          std::vector<double>& h) {
      for (Eigen::Index k = 0; k < n; ++k) {
        h.push_back(fraction * parameters_[std::size_t(k)].prior_sigma);
        Eigen::VectorXd plus = p, minus = p;
        plus[k] += h.back();
        minus[k] -= h.back();
        configs.emplace_back(builder_(plus), builder_(minus));
      }
    };
    // A step of 1e-3 prior σ: the residual's change is then far above its rounding, and its
    // curvature's error (step² relative) far below the data's.
    if (jacobian) vary(1e-3, varied_configs, steps);
    if (jacobian && frequencies) vary(0.1, wide_configs, wide_steps);
  } catch (const std::exception& e) {
    out.failures.push_back(std::string("the hexapod at these parameter values is not valid: ") + e.what());
    out.failed.assign(measurements_.size(), true);
    out.values.setConstant(std::numeric_limits<double>::quiet_NaN());
    return out;
  }
  // The conditions (elevation, payload) in order of first use.
  std::map<std::pair<double, bool>, ConditionModels> conditions;
  const auto modelsFor = [&](const Measurement& m) -> ConditionModels& {
    const auto key = std::make_pair(m.elevation, m.payload);
    auto it = conditions.find(key);
    if (it != conditions.end()) return it->second;
    ModelOptions options;
    options.elevation = m.elevation;
    options.payload = m.payload;
    ConditionModels c;
    c.model = std::make_unique<CompliantModel>(config, options);
    c.workspace = std::make_unique<ModelWorkspace>(*c.model, solver_);
    addVaried(c.varied_models, c.varied_workspaces, c.varied, varied_configs, steps, options, solver_);
    addVaried(c.wide_models, c.wide_workspaces, c.wide, wide_configs, wide_steps, options, solver_);
    return conditions.emplace(key, std::move(c)).first->second;
  };
  for (std::size_t i = 0; i < measurements_.size(); ++i) {
    const Measurement& m = measurements_[i];
    const Eigen::Index at = offsets_[i];
    const std::string row = m.id + (m.where.empty() ? "" : " (" + m.where + ")");
    const std::size_t failures_before = out.failures.size();
    // A measurement whose prediction failed is NaN, never a number (the loop's `continue`s).
    struct MarkFailed {
      Prediction& out;
      std::size_t i, before;
      Eigen::Index at;
      int size;
      ~MarkFailed() {
        if (out.failures.size() == before) return;
        out.failed[i] = true;
        out.values.segment(at, size).setConstant(std::numeric_limits<double>::quiet_NaN());
      }
    } mark{out, i, failures_before, at, m.size()};
    ConditionModels& c = modelsFor(m);
    const kinematics::Vector6d angles = m.motor_angles + thermalScrewAngles(*c.model, m.temperature_offset);
    // Solves at a load, with the sensitivity when asked; nothing when the solve failed (said).
    const auto solveAt = [&](const Eigen::Vector3d& force, const Eigen::Vector3d& point)
        -> std::optional<std::pair<kinematics::Pose, ModelWorkspace::ParameterSensitivity>> {
      c.setLoad(force, point);
      const StaticSolution s = c.workspace->solve(angles, m.guess);
      if (!s.converged()) {
        out.failures.push_back(row + ": the equilibrium did not converge (" + toString(s.status) + ": " + s.message + ")");
        return std::nullopt;
      }
      ModelWorkspace::ParameterSensitivity S;
      if (jacobian) S = c.workspace->parameterSensitivity(c.varied);
      return std::make_pair(s.pose, S);
    };
    const Eigen::Vector3d none = Eigen::Vector3d::Zero();
    try {
      switch (m.kind) {
        case MeasurementKind::kPose: {
          const auto s = solveAt(none, none);
          if (!s) continue;
          out.values.segment<6>(at) = s->first;
          if (jacobian) out.jacobian.middleRows(at, 6) = s->second.pose;
          break;
        }
        case MeasurementKind::kPoints: {
          const auto s = solveAt(none, none);
          if (!s) continue;
          for (std::size_t t = 0; t < m.targets.size(); ++t) {
            out.values.segment<3>(at + 3 * Eigen::Index(t)) = pointAt(s->first, m.targets[t]);
            if (jacobian)
              out.jacobian.middleRows(at + 3 * Eigen::Index(t), 3) = pointSensitivity(s->first, m.targets[t], s->second.pose);
          }
          break;
        }
        case MeasurementKind::kPush: {
          const auto rest = solveAt(none, none);
          if (!rest) continue;
          const auto pushed = solveAt(m.force, m.point);
          c.setLoad(none, none);
          if (!pushed) continue;
          const Eigen::Vector3d moved = pointAt(pushed->first, m.point) - pointAt(rest->first, m.point);
          Eigen::MatrixXd d;
          if (jacobian)
            d = pointSensitivity(pushed->first, m.point, pushed->second.pose) -
                pointSensitivity(rest->first, m.point, rest->second.pose);
          if (m.along_force) {
            const Eigen::Vector3d u = m.force.normalized();
            out.values[at] = u.dot(moved);
            if (jacobian) out.jacobian.row(at) = u.transpose() * d;
          } else {
            out.values.segment<3>(at) = moved;
            if (jacobian) out.jacobian.middleRows(at, 3) = d;
          }
          break;
        }
        case MeasurementKind::kFrequency: {
          const auto s = solveAt(none, none);
          if (!s) continue;
          const auto [f, d] = frequencyOf(c, m.mode, jacobian ? &s->second : nullptr, c.model->geometry().characteristicLength());
          out.values[at] = f;
          if (jacobian) out.jacobian.row(at) = d;
          break;
        }
      }
    } catch (const std::runtime_error& e) {
      out.failures.push_back(row + ": " + e.what());
    }
  }
  return out;
}

Eigen::VectorXd withNoise(const Predictor& predictor, const Eigen::VectorXd& values, const std::function<double()>& normal) {
  Eigen::VectorXd out = values;
  const Eigen::VectorXd sigma = predictor.sigma();
  for (std::size_t i = 0; i < predictor.measurements().size(); ++i) {
    const Measurement& m = predictor.measurements()[i];
    const int a = predictor.offsets()[i];
    Eigen::VectorXd noise(m.size());
    for (int c = 0; c < m.size(); ++c) noise[c] = sigma[a + c] * normal();
    if (m.kind != MeasurementKind::kPose) {
      out.segment(a, m.size()) += noise;
      continue;
    }
    kinematics::Transform X = kinematics::transformFromPose(values.segment<6>(a));
    X.p_BoPo_B += noise.head<3>();
    const Eigen::Vector3d w = noise.tail<3>();
    if (w.norm() > 0.0) X.R_BP = Eigen::AngleAxisd(w.norm(), w / w.norm()).toRotationMatrix() * X.R_BP;
    out.segment<6>(a) = kinematics::poseFromTransform(X);
  }
  return out;
}

// ---- identifiability ----

std::string describeDirection(const Eigen::VectorXd& v, const std::vector<Parameter>& parameters) {
  std::vector<Eigen::Index> order(std::size_t(v.size()));
  for (Eigen::Index k = 0; k < v.size(); ++k) order[std::size_t(k)] = k;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return std::abs(v[a]) > std::abs(v[b]); });
  // The largest components that hold 95 % of the direction (at most six named).
  std::vector<Eigen::Index> named;
  double held = 0.0;
  for (Eigen::Index k : order) {
    if (held >= 0.95 || named.size() == 6) break;
    named.push_back(k);
    held += v[k] * v[k];
  }
  const double sign = v[named.front()] < 0 ? -1.0 : 1.0;
  std::ostringstream s;
  for (std::size_t j = 0; j < named.size(); ++j) {
    const double c = sign * v[named[j]];
    s << (j == 0 ? "" : c < 0 ? " − " : " + ") << formatNumber(std::abs(c), 2) << " × " << parameters[std::size_t(named[j])].name;
  }
  if (named.size() == 2)
    s << (sign * v[named[1]] > 0 ? " (the two together)" : " (the two against each other)");
  if (held < 0.95) s << " and " << (order.size() - named.size()) << " more";
  return s.str();
}

Identifiability identifiability(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& sigma,
                                const std::vector<Parameter>& parameters, double threshold) {
  Identifiability id;
  id.threshold = threshold;
  id.measured_numbers = int(jacobian.rows());
  const Eigen::Index n = Eigen::Index(parameters.size());
  Eigen::MatrixXd Js = sigma.cwiseInverse().asDiagonal() * jacobian;
  for (Eigen::Index k = 0; k < n; ++k) Js.col(k) *= parameters[std::size_t(k)].prior_sigma;
  // Padded with zero rows so that V is n × n even with fewer measured numbers than parameters.
  Eigen::MatrixXd padded = Eigen::MatrixXd::Zero(std::max(Js.rows(), n), n);
  padded.topRows(Js.rows()) = Js;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(padded, Eigen::ComputeFullV);
  id.singular_values = svd.singularValues();
  id.directions = svd.matrixV();
  for (Eigen::Index k = 0; k < n; ++k) {
    if (id.singular_values[k] >= threshold) {
      ++id.identified;
      continue;
    }
    id.unseen.push_back(describeDirection(id.directions.col(k), parameters));
  }
  return id;
}

Eigen::MatrixXd FitResult::correlation() const {
  const Eigen::VectorXd s = sigma();
  Eigen::MatrixXd c = covariance;
  for (Eigen::Index i = 0; i < c.rows(); ++i)
    for (Eigen::Index j = 0; j < c.cols(); ++j) c(i, j) = s[i] > 0 && s[j] > 0 ? covariance(i, j) / (s[i] * s[j]) : 0.0;
  return c;
}

// ---- the fit ----

namespace {

// The data's weighted residuals at p = μ + D·V·z, with a cache: Ceres asks every residual block
// at the same z in turn, and each evaluation solves every measurement.
class Evaluator {
 public:
  Evaluator(const Predictor& predictor, Eigen::MatrixXd map) : predictor_(predictor), map_(std::move(map)) {
    mean_ = predictor.priorMean();
    weight_ = predictor.sigma().cwiseInverse();
  }
  Eigen::VectorXd parametersAt(const double* z) const {
    return mean_ + map_ * Eigen::Map<const Eigen::VectorXd>(z, map_.cols());
  }
  // Weighted residuals and their Jacobian with respect to z; false when a solve failed.
  bool at(const double* z, bool jacobian, const Eigen::VectorXd** r, const Eigen::MatrixXd** J) {
    const Eigen::VectorXd zv = Eigen::Map<const Eigen::VectorXd>(z, map_.cols());
    if (!(have_ && zv == z_ && (!jacobian || have_jacobian_))) {
      const Prediction p = predictor_.predict(parametersAt(z), jacobian);
      have_ = p.ok();
      if (!have_) {
        last_failure_ = p.failures.front();
        return false;
      }
      z_ = zv;
      r_ = weight_.asDiagonal() * predictor_.residual(p);
      // residual = measured − predicted: its Jacobian is −W·J·D·V
      if (jacobian) J_ = -(weight_.asDiagonal() * p.jacobian * map_);
      have_jacobian_ = jacobian;
    }
    *r = &r_;
    *J = &J_;
    return true;
  }
  const std::string& lastFailure() const { return last_failure_; }

 private:
  const Predictor& predictor_;
  Eigen::MatrixXd map_;
  Eigen::VectorXd mean_, weight_;
  bool have_ = false, have_jacobian_ = false;
  Eigen::VectorXd z_, r_;
  Eigen::MatrixXd J_;
  std::string last_failure_;
};

// One measurement's weighted residuals, a block of their own so that a robust loss acts per
// measurement.
class MeasurementCost : public ceres::CostFunction {
 public:
  MeasurementCost(Evaluator& evaluator, int offset, int size, int parameters) : e_(evaluator), offset_(offset), size_(size) {
    set_num_residuals(size);
    mutable_parameter_block_sizes()->push_back(parameters);
  }
  bool Evaluate(double const* const* z, double* residuals, double** jacobians) const override {
    const Eigen::VectorXd* r = nullptr;
    const Eigen::MatrixXd* J = nullptr;
    if (!e_.at(z[0], jacobians != nullptr && jacobians[0] != nullptr, &r, &J)) return false;
    if (!r->segment(offset_, size_).allFinite()) return false;
    if (jacobians != nullptr && jacobians[0] != nullptr && !J->middleRows(offset_, size_).allFinite()) return false;
    for (int k = 0; k < size_; ++k) residuals[k] = (*r)[offset_ + k];
    if (jacobians != nullptr && jacobians[0] != nullptr)
      for (int k = 0; k < size_; ++k)
        for (Eigen::Index j = 0; j < J->cols(); ++j) jacobians[0][k * J->cols() + j] = (*J)(offset_ + k, j);
    return true;
  }

 private:
  Evaluator& e_;
  int offset_, size_;
};

// The prior in the fitted directions: with p − μ = D·V·z and V orthonormal, (p − μ)/σ_prior
// projected on them is z itself.
class PriorCost : public ceres::CostFunction {
 public:
  explicit PriorCost(int parameters) : n_(parameters) {
    set_num_residuals(parameters);
    mutable_parameter_block_sizes()->push_back(parameters);
  }
  bool Evaluate(double const* const* z, double* residuals, double** jacobians) const override {
    for (int k = 0; k < n_; ++k) residuals[k] = z[0][k];
    if (jacobians != nullptr && jacobians[0] != nullptr)
      for (int k = 0; k < n_ * n_; ++k) jacobians[0][k] = k / n_ == k % n_ ? 1.0 : 0.0;
    return true;
  }

 private:
  int n_;
};

double dataCost(const Predictor& predictor, const Prediction& p) {
  if (!p.ok()) return std::numeric_limits<double>::quiet_NaN();
  return 0.5 * (predictor.residual(p).cwiseQuotient(predictor.sigma())).squaredNorm();
}

}  // namespace

FitResult fit(const Predictor& predictor, const FitOptions& options) {
  // Ceres logs through glog, to the terminal unless glog is set up: only its fatal errors there.
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    FLAGS_minloglevel = 3;
    FLAGS_logtostderr = false;
    if (!google::IsGoogleLoggingInitialized()) google::InitGoogleLogging("hexbench");
  });
  FitResult result;
  const Eigen::VectorXd mean = predictor.priorMean(), D = predictor.priorSigma();
  const Eigen::Index n = mean.size();
  result.before = predictor.predict(mean, true);
  result.estimate = mean;
  result.covariance = D.cwiseAbs2().asDiagonal();
  if (!result.before.ok()) {
    result.message = "at the prior mean: " + result.before.failures.front();
    return result;
  }
  result.cost_before = dataCost(predictor, result.before);
  result.identifiability = identifiability(result.before.jacobian, predictor.sigma(), predictor.parameters(), options.threshold);
  const Identifiability& id = result.identifiability;
  const int r = id.identified;
  // The fitted directions, in parameters: D·V_id.
  const Eigen::MatrixXd V = id.directions.leftCols(r);
  const Eigen::MatrixXd map = D.asDiagonal() * V;
  if (r == 0) {
    result.converged = true;
    result.message = "no direction is identified: every parameter stays at its prior";
    result.after = result.before;
    result.cost_after = result.cost_before;
    return result;
  }
  Evaluator evaluator(predictor, map);
  std::vector<double> z(std::size_t(r), 0.0);
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const std::vector<int>& offsets = predictor.offsets();
  for (std::size_t i = 0; i < predictor.measurements().size(); ++i) {
    ceres::LossFunction* loss = nullptr;
    // The scale is in σ per component: the loss sees a block's squared norm, whose expectation
    // for a good measurement is its size, so the scale grows with its root.
    const double scale = options.loss_scale * std::sqrt(double(offsets[i + 1] - offsets[i]));
    if (options.loss == RobustLoss::kHuber) loss = new ceres::HuberLoss(scale);
    if (options.loss == RobustLoss::kCauchy) loss = new ceres::CauchyLoss(scale);
    problem.AddResidualBlock(new MeasurementCost(evaluator, offsets[i], offsets[i + 1] - offsets[i], r), loss, z.data());
  }
  problem.AddResidualBlock(new PriorCost(r), nullptr, z.data());
  ceres::Solver::Options solver;
  solver.minimizer_type = ceres::TRUST_REGION;
  solver.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  solver.linear_solver_type = ceres::DENSE_QR;
  solver.max_num_iterations = options.max_iterations;
  solver.function_tolerance = options.function_tolerance;
  solver.parameter_tolerance = options.parameter_tolerance;
  solver.gradient_tolerance = 1e-12;
  solver.num_threads = 1;  // the evaluator's cache and the models are one thread's
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  result.iterations = int(summary.iterations.size()) - 1;
  result.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  result.message = summary.message;
  if (!result.converged) {
    if (!evaluator.lastFailure().empty()) result.message += "; last failed evaluation: " + evaluator.lastFailure();
    return result;
  }
  result.estimate = evaluator.parametersAt(z.data());
  // The covariance: Ceres' of z (its Jacobian at the solution, the loss included), mapped to p;
  // the directions held at the prior keep the prior's (unit in scaled parameters).
  ceres::Covariance::Options covariance_options;
  covariance_options.algorithm_type = ceres::DENSE_SVD;
  covariance_options.num_threads = 1;
  ceres::Covariance covariance(covariance_options);
  std::vector<std::pair<const double*, const double*>> blocks = {{z.data(), z.data()}};
  Eigen::MatrixXd Cz(r, r);
  if (!covariance.Compute(blocks, &problem) || !covariance.GetCovarianceBlock(z.data(), z.data(), Cz.data())) {
    result.converged = false;
    result.message = "the fit converged but its covariance could not be computed";
    return result;
  }
  // Cz is row-major from Ceres; symmetric, so the layout does not matter.
  const Eigen::MatrixXd U = id.directions.rightCols(n - r);
  const Eigen::MatrixXd scaled = V * Cz * V.transpose() + U * U.transpose();
  result.covariance = D.asDiagonal() * scaled * D.asDiagonal();
  result.after = predictor.predict(result.estimate, false);
  result.cost_after = dataCost(predictor, result.after);
  return result;
}

// ---- the plan ----

Plan planMeasurements(const Predictor& candidates, int count) {
  Plan plan;
  const Eigen::VectorXd D = candidates.priorSigma();
  const Eigen::Index n = D.size();
  const Prediction p = candidates.predict(candidates.priorMean(), true);
  if (!p.ok()) throw std::runtime_error("a candidate cannot be predicted: " + p.failures.front());
  // Scaled: the Fisher information of z = D⁻¹(p − μ) is I (the prior) + Σ Jsᵢᵀ·Jsᵢ.
  Eigen::MatrixXd Js = candidates.sigma().cwiseInverse().asDiagonal() * p.jacobian * D.asDiagonal();
  Eigen::MatrixXd F = Eigen::MatrixXd::Identity(n, n);
  const std::vector<int>& offsets = candidates.offsets();
  const int total = int(candidates.measurements().size());
  std::vector<bool> taken(std::size_t(total), false);
  const auto logDet = [](const Eigen::MatrixXd& A) {
    const Eigen::LLT<Eigen::MatrixXd> llt(A);
    return 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  };
  double current = logDet(F);
  for (int pick = 0; pick < std::min(count, total); ++pick) {
    int best = -1;
    double best_value = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < total; ++i) {
      if (taken[std::size_t(i)]) continue;
      const Eigen::MatrixXd rows = Js.middleRows(offsets[std::size_t(i)], offsets[std::size_t(i) + 1] - offsets[std::size_t(i)]);
      const double value = logDet(F + rows.transpose() * rows);
      if (value > best_value) {
        best_value = value;
        best = i;
      }
    }
    if (best < 0) throw std::runtime_error("no candidate adds information (the Fisher matrix is not finite)");
    const Eigen::MatrixXd rows = Js.middleRows(offsets[std::size_t(best)], offsets[std::size_t(best) + 1] - offsets[std::size_t(best)]);
    F += rows.transpose() * rows;
    taken[std::size_t(best)] = true;
    plan.chosen.push_back(best);
    plan.log_det_gain.push_back(best_value - current);
    current = best_value;
  }
  plan.expected_sigma = D.cwiseProduct(F.inverse().diagonal().cwiseSqrt());
  return plan;
}

}  // namespace hexbench::sim::calibration
