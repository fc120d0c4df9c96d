// ik_table: the rigid inverse kinematics of a list of poses.
//
// Tests: tests/sim/kinds/key_coverage_test.cc, geometry_forms_test.cc and the golden_regression
//  test.
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/kinematics_report.h"
#include "sim/kinds/pose_input.h"

namespace hexbench::sim {
namespace {

class IkTableJob : public ScenarioJob {
 public:
  IkTableJob(kinematics::HexapodGeometry geometry, std::vector<NamedPose> poses)
      : geometry_(std::move(geometry)), poses_(std::move(poses)) {}

  ResultSet run() const override {
    ResultSet result;
    ResultTable legs = inverseKinematicsTable(geometry_, {});
    for (const NamedPose& p : poses_) appendInverseKinematicsRows(legs, geometry_, geometry_.homePose() + p.offset, p.name);
    legs.notes = "Rigid inverse kinematics (eqs. 3-5) with the passive-spiral correction (eqs. 6-13). The paper "
                 "tabulates no leg lengths, so there is no paper figure to set beside these.";
    result.tables.push_back(std::move(legs));
    result.summary = std::to_string(poses_.size()) + " poses, all within the limits";
    result.figures.push_back(informativeFigure("poses within the stroke and the hinge stops",
                                               "all " + std::to_string(poses_.size())));
    return result;
  }
  Json inputs() const override {
    Json poses = Json::array();
    for (const NamedPose& p : poses_) poses.push_back(poseJson(p));
    return {{"poses", poses}};
  }

 private:
  kinematics::HexapodGeometry geometry_;
  std::vector<NamedPose> poses_;
};

}  // namespace

ScenarioKind ikTableKind() {
  return {"ik_table", "leg lengths, active and passive length (dL1, dL2), hinge angles and limits for a list of poses",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const kinematics::HexapodGeometry geometry = in.context.hexapod.geometry();
            std::vector<NamedPose> poses;
            for (YamlMap& item : in.parameters.mapList("poses")) {
              poses.push_back(readPose(item, true));
              if (in.clean()) requireReachable(in, item, geometry, geometry.homePose() + poses.back().offset);
            }
            return std::make_unique<IkTableJob>(geometry, std::move(poses));
          }};
}

}  // namespace hexbench::sim
