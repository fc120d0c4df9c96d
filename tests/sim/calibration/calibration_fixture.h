// A calibration problem on the default hexapod for the tests and the benchmark: parameters by key
// path with their priors, measurements at commanded poses, a builder through the strict reader.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "common/random.h"
#include "common/units.h"
#include "sim/calibration/calibration.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/hexapod_variation.h"

namespace hexbench::sim::calibration::testing {

#ifdef HEXBENCH_SOURCE_DIR
inline const std::string kHexapodFile = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";
#else
inline const std::string kHexapodFile = "scenarios/hexapod.yaml";
#endif

struct Fixture {
  explicit Fixture(const std::string& file = kHexapodFile)
      : file_path(file), nominal(loadHexapodConfig(file)), tree(toJointsForm(withoutAliases(YAML::LoadFile(file)), nominal)) {}
  std::string file_path;
  HexapodConfig nominal;
  YAML::Node tree;

  /// One parameter per path (in the key's unit) with a prior σ; or one factor on several paths.
  Parameter each(const std::string& path, double sigma) const {
    const Addressed a = addressValues(tree, path);
    if (!a.problem.empty() || a.values.size() != 1) throw std::runtime_error(path + ": " + a.problem);
    Parameter p;
    p.name = path;
    p.paths = {path};
    p.nominal = {a.values[0].nominal};
    p.prior_mean = a.values[0].nominal;
    p.prior_sigma = sigma;
    return p;
  }
  std::vector<Parameter> eachOf(const std::vector<std::string>& patterns, double sigma) const {
    std::vector<Parameter> out;
    for (const std::string& pattern : patterns)
      for (const AddressedValue& v : addressValues(tree, pattern).values) out.push_back(each(v.path, sigma));
    return out;
  }
  Parameter factor(const std::string& pattern, double sigma) const {
    Parameter p;
    p.name = pattern;
    p.factor = true;
    for (const AddressedValue& v : addressValues(tree, pattern).values) {
      p.paths.push_back(v.path);
      p.nominal.push_back(v.nominal);
    }
    p.prior_mean = 1.0;
    p.prior_sigma = sigma;
    return p;
  }
  HexapodBuilder builder(const std::vector<Parameter>& parameters) const {
    const YAML::Node t = tree;
    const std::string source = file_path;
    return [t, parameters, source](const Eigen::VectorXd& p) {
      std::vector<std::pair<std::string, double>> values;
      for (std::size_t k = 0; k < parameters.size(); ++k) {
        const std::vector<double> w = parameters[k].written(p[Eigen::Index(k)]);
        for (std::size_t j = 0; j < w.size(); ++j) values.emplace_back(parameters[k].paths[j], w[j]);
      }
      return readWithValues(t, values, "calibration fixture", source);
    };
  }
  /// A measurement at `offset` from home, commanded by the nominal hexapod's inverse kinematics.
  Measurement at(MeasurementKind kind, const kinematics::Pose& offset, double elevation_deg, const std::string& id) const {
    const CompliantModel model(nominal);
    Measurement m;
    m.kind = kind;
    m.id = id;
    m.guess = model.geometry().homePose() + offset;
    m.motor_angles = model.motorAngles(m.guess, true);
    m.elevation = elevation_deg * units::kDeg;
    if (kind == MeasurementKind::kPoints)
      m.targets = {Eigen::Vector3d(0.6, 0.0, 0.1), Eigen::Vector3d(-0.3, 0.52, 0.1), Eigen::Vector3d(-0.3, -0.52, 0.1)};
    if (kind == MeasurementKind::kPush) {
      m.force = Eigen::Vector3d(1000.0, 0.0, 0.0);
      m.point = Eigen::Vector3d::Zero();
    }
    m.measured = Eigen::VectorXd::Zero(m.size());
    const double position = kind == MeasurementKind::kPush ? 0.05e-6 : 1e-6;
    m.sigma = Eigen::VectorXd::Constant(m.size(), position);
    if (kind == MeasurementKind::kPose) m.sigma.tail<3>().setConstant(1e-6);  // rad
    if (kind == MeasurementKind::kFrequency) m.sigma.setConstant(0.05);      // Hz
    return m;
  }
  /// `count` random poses within ±3 mm and ±0.3 mrad of home.
  static std::vector<kinematics::Pose> poses(int count, std::uint64_t seed) {
    RandomStream rng(seed, 0);
    std::vector<kinematics::Pose> out;
    for (int i = 0; i < count; ++i) {
      kinematics::Pose p;
      for (int k = 0; k < 6; ++k) p[k] = rng.uniform(-1.0, 1.0) * (k < 3 ? 3e-3 : 3e-4);
      out.push_back(p);
    }
    return out;
  }
};

}  // namespace hexbench::sim::calibration::testing
