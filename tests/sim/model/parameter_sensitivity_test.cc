// ModelWorkspace::parameterSensitivity (the implicit function theorem on numbers of the model)
// against central differences of whole solves.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/units.h"
#include "sim/config/hexapod_reader.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
const std::string kHexapod = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/hexapod.yaml";

struct Varied {
  const char* name;
  std::function<void(HexapodConfig&, double)> add;  // adds an amount of the parameter, SI
  double step;                                      // for the sensitivity's residual difference
  double whole;                                     // for the whole solves' difference
};

TEST(ParameterSensitivity, AgreesWithDifferencesOfWholeSolves) {
  HexapodConfig nominal = loadHexapodConfig(kHexapod);
  nominal.actuator_stiffness = 2e8;  // a rod on each leg, so the actuator stiffness is a parameter
  const auto hingeAxial = [](HexapodConfig& c, int leg, double amount) {
    hinge::HingeModelParameters p = c.baseHinge(leg).parameters();
    hinge::Matrix6d K = p.stiffness.matrix();
    K(hinge::kAxial, hinge::kAxial) += amount;
    p.stiffness = hinge::HingeStiffness::fromMatrix(K);
    c.legs[std::size_t(leg)].base_hinge = hinge::HingeModel(p);
  };
  const std::vector<Varied> varied = {
      {"base radius", [](HexapodConfig& c, double a) { c.symmetric.base_radius += a; }, 1e-6, 1e-5},
      {"platform height", [](HexapodConfig& c, double a) { c.symmetric.height += a; }, 1e-6, 1e-5},
      {"leg 3 length offset", [](HexapodConfig& c, double a) { c.legs[2].length_offset = a; }, 1e-6, 1e-5},
      {"leg 5 actuator stiffness", [](HexapodConfig& c, double a) { c.legs[4].actuator_stiffness = 2e8 + a; }, 2e4, 2e5},
      {"leg 2 base hinge axial stiffness", [&](HexapodConfig& c, double a) { hingeAxial(c, 1, a); }, 3e4, 3e5},
      {"payload centre of mass x", [](HexapodConfig& c, double a) { c.payload.center_of_mass.x() += a; }, 1e-5, 1e-3},
      {"pivot z", [](HexapodConfig& c, double a) { c.pivot.z() += a; }, 1e-6, 1e-4},
  };
  ModelOptions options;
  options.elevation = 60.0 * units::kDeg;
  const Eigen::Vector3d force(400.0, -300.0, 200.0), point(0.1, 0.2, 0.3);
  const Pose command_pose = CompliantModel(nominal).geometry().homePose() +
                            (Pose() << 2e-3, -1e-3, 1.5e-3, 2e-4, -1e-4, 3e-4).finished();
  const kinematics::Vector6d motors = CompliantModel(nominal).motorAngles(command_pose, true);
  const auto solved = [&](const HexapodConfig& c) {
    CompliantModel model(c, options);
    ModelWorkspace w(model);
    w.setExternalLoad(force, Eigen::Vector3d::Zero(), point);
    const StaticSolution s = w.solve(motors, command_pose);
    EXPECT_TRUE(s.converged()) << s.message;
    return s.pose;
  };
  CompliantModel model(nominal, options);
  ModelWorkspace workspace(model);
  workspace.setExternalLoad(force, Eigen::Vector3d::Zero(), point);
  ASSERT_TRUE(workspace.solve(motors, command_pose).converged());
  std::vector<std::unique_ptr<CompliantModel>> models;
  std::vector<std::unique_ptr<ModelWorkspace>> workspaces;
  std::vector<ModelWorkspace::VariedModel> pairs;
  for (const Varied& v : varied) {
    ModelWorkspace::VariedModel pair;
    pair.step = v.step;
    for (double sign : {1.0, -1.0}) {
      HexapodConfig c = nominal;
      v.add(c, sign * v.step);
      models.push_back(std::make_unique<CompliantModel>(c, options));
      workspaces.push_back(std::make_unique<ModelWorkspace>(*models.back()));
      workspaces.back()->setExternalLoad(force, Eigen::Vector3d::Zero(), point);
      (sign > 0 ? pair.plus : pair.minus) = workspaces.back().get();
    }
    pairs.push_back(pair);
  }
  const ModelWorkspace::ParameterSensitivity S = workspace.parameterSensitivity(pairs);
  for (std::size_t k = 0; k < varied.size(); ++k) {
    HexapodConfig plus = nominal, minus = nominal;
    varied[k].add(plus, varied[k].whole);
    varied[k].add(minus, -varied[k].whole);
    const kinematics::Vector6d whole = kinematics::poseError(solved(plus), solved(minus)) / (2.0 * varied[k].whole);
    const kinematics::Vector6d ift = S.pose.col(Eigen::Index(k));
    const double error = (ift - whole).cwiseAbs().maxCoeff() / whole.cwiseAbs().maxCoeff();
    std::printf("%-34s |dpose/dp| %.4g, relative difference %.3g\n", varied[k].name, whole.cwiseAbs().maxCoeff(), error);
    // Measured 6e-11 to 9e-9 for the geometry, 1e-6 for the stiffnesses (the whole solves'
    // own truncation at a 0.1 % step); ten times the worst is asserted.
    EXPECT_LT(error, 1e-5) << varied[k].name;
  }
}

}  // namespace
}  // namespace hexbench::sim
