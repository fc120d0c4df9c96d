// Tests: tests/sim/kinds/key_coverage_test.cc and range_ends_test.cc (through every kind that reads
//  a pose).
#include "sim/kinds/pose_input.h"

#include "common/units.h"
#include "kinematics/limits.h"

namespace hexbench::sim {

NamedPose readPose(YamlMap& map, bool named) {
  NamedPose pose;
  if (named) pose.name = map.text("name");
  for (int k = 0; k < 6; ++k) {
    const Range range = k < 3 ? Range::closed(-1e4, 1e4) : Range::closed(-180, 180);
    pose.offset[k] = map.optionalQuantity(kPoseKeys[std::size_t(k)], range).value_or(0.0);
  }
  map.finish();
  return pose;
}

NamedPose readOptionalPose(KindInput& input) {
  NamedPose pose;
  if (!input.parameters.has("pose")) return pose;
  YamlMap map = input.parameters.map("pose");
  pose = readPose(map, false);
  if (input.clean()) {
    const kinematics::HexapodGeometry geometry = input.context.hexapod.geometry();
    requireReachable(input, map, geometry, geometry.homePose() + pose.offset);
  }
  return pose;
}

Json poseJson(const NamedPose& pose) {
  Json json = Json::object();
  if (!pose.name.empty()) json["name"] = pose.name;
  for (int k = 0; k < 6; ++k) json[kPoseKeys[std::size_t(k)]] = pose.offset[k] / units::poseAxisInputUnit(k).to_si;
  return json;
}

void requireReachable(KindInput& input, const YamlMap& map, const kinematics::HexapodGeometry& geometry,
                      const kinematics::Pose& pose) {
  const kinematics::LimitReport limits = kinematics::checkLimits(geometry, pose);
  if (limits.withinLimits()) return;
  std::string text = "the pose is outside the hexapod's limits: " + limits.violations[0].describe();
  if (limits.violations.size() > 1) text += " (and " + std::to_string(limits.violations.size() - 1) + " more)";
  input.problem(map, "", "", text);
}

}  // namespace hexbench::sim
