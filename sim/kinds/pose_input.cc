// Tests: tests/sim/kinds/key_coverage_test.cc and range_ends_test.cc (through every kind that reads
//  a pose).
#include "sim/kinds/pose_input.h"

#include <cmath>
#include <sstream>

#include "common/files.h"
#include "common/sha256.h"
#include "common/text.h"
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

// The cells of one CSV line, with the column each starts at (1-based), trimmed of blanks.
std::vector<std::pair<std::string, int>> csvCells(const std::string& line) {
  std::vector<std::pair<std::string, int>> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string cell = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t first = cell.find_first_not_of(" \t\r"), last = cell.find_last_not_of(" \t\r");
    const int column = int(start + (first == std::string::npos ? 0 : first)) + 1;
    cells.emplace_back(first == std::string::npos ? std::string() : cell.substr(first, last - first + 1), column);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

YAML::Mark markAt(int line, int column) {
  YAML::Mark mark;
  mark.line = line - 1;
  mark.column = column - 1;
  return mark;
}


std::vector<NamedPose> readPoseCsv(YamlDocument& document, const std::string& path, std::size_t max_poses,
                                   const kinematics::HexapodGeometry* geometry) {
  std::vector<NamedPose> poses;
  std::string problem;
  const std::optional<std::string> text = readRegularFile(path, kMaxConfigFileSize, "a pose file", problem);
  if (!text) {
    document.addProblemIn(path, YAML::Mark::null_mark(), "", "", problem);
    return poses;
  }
  document.addDataFile(path, sha256Hex(*text));
  // Per column of the header: the pose axis (0 to 5), −1 for the name, and the unit's factor.
  struct PoseColumn {
    int axis = -2;
    double to_si = 1.0;
    std::string name;
  };
  std::vector<PoseColumn> columns;
  std::istringstream lines(*text);
  std::string line;
  int number = 0;
  const std::size_t problems_before = document.problems().size();
  while (std::getline(lines, line)) {
    ++number;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::pair<std::string, int>> cells = csvCells(line);
    if (columns.empty()) {
      for (const auto& [cell, at] : cells) {
        PoseColumn c;
        c.name = cell;
        if (cell == "name") {
          c.axis = -1;
        } else {
          for (int k = 0; k < 6; ++k) {
            const std::string axis = kinematics::kPoseAxisNames[std::size_t(k)];
            const std::optional<units::UnitSuffix> unit = units::unitOfKey(cell);
            if (cell.rfind(axis + "_", 0) != 0 || !unit || cell.size() != axis.size() + unit->suffix.size()) continue;
            const std::string symbol(unit->symbol);
            const bool length = symbol == "m" || symbol == "mm" || symbol == "µm" || symbol == "nm";
            const bool angle = symbol == "deg" || symbol == "rad" || symbol == "mrad" || symbol == "µrad" || symbol == "arcsec";
            if (k < 3 ? length : angle) c.axis = k, c.to_si = unit->to_si;
          }
        }
        // Each axis (and the name) once, whatever unit its column is in.
        const bool repeated =
            c.axis != -2 && std::any_of(columns.begin(), columns.end(), [&](const PoseColumn& o) { return o.axis == c.axis; });
        if (c.axis == -2 || repeated)
          document.addProblemIn(path, markAt(number, at), "header", cell,
                                repeated ? "this axis (or the name) has a column already"
                                         : "is not a pose column: give name, or x, y, z with a length unit (x_mm, y_um) "
                                           "and alpha, beta, gamma with an angle unit (alpha_deg, beta_arcsec)");
        columns.push_back(c);
      }
      if (std::none_of(columns.begin(), columns.end(), [](const PoseColumn& c) { return c.axis >= 0; }))
        document.addProblemIn(path, markAt(number, 1), "header", line,
                              "names no pose axis: give at least one of x, y, z, alpha, beta, gamma with its unit");
      continue;
    }
    if (cells.size() != columns.size()) {
      document.addProblemIn(path, markAt(number, 1), "line " + std::to_string(number), "",
                            "has " + std::to_string(cells.size()) + " cells; the header names " +
                                std::to_string(columns.size()) + " columns");
      continue;
    }
    if (poses.size() == max_poses) {
      document.addProblemIn(path, markAt(number, 1), "", "",
                            "more than " + std::to_string(max_poses) + " poses; split the file");
      break;
    }
    NamedPose pose;
    pose.name = "line " + std::to_string(number);
    for (std::size_t i = 0; i < cells.size(); ++i) {
      const PoseColumn& c = columns[i];
      const std::string& cell = cells[i].first;
      if (c.axis == -1) {
        if (!cell.empty()) pose.name = cell;
        continue;
      }
      if (c.axis < 0) continue;
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      const double limit = c.axis < 3 ? 1e4 * units::kMm : 180.0 * units::kDeg;  // readPose's ranges
      if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v) || std::abs(v * c.to_si) > limit) {
        document.addProblemIn(path, markAt(number, cells[i].second), c.name, cell,
                              std::string("must be a number") + (c.axis < 3 ? " within 10 m of home" : " within 180 deg of home"));
        continue;
      }
      pose.offset[c.axis] = v * c.to_si;
    }
    if (geometry != nullptr) {
      const kinematics::LimitReport limits = kinematics::checkLimits(*geometry, geometry->homePose() + pose.offset);
      if (!limits.withinLimits())
        document.addProblemIn(path, markAt(number, 1), "line " + std::to_string(number), "",
                              "the pose '" + pose.name + "' is outside the hexapod's limits: " + limits.violations[0].describe());
    }
    poses.push_back(pose);
  }
  if (columns.empty()) document.addProblemIn(path, markAt(1, 1), "header", "", "no header line: the file names no columns");
  else if (poses.empty() && document.problems().size() == problems_before)
    document.addProblemIn(path, markAt(number, 1), "", "", "has a header but no pose");
  return poses;
}

kinematics::Vector6d helixOffset(double t) {
  kinematics::Vector6d d = kinematics::Vector6d::Zero();
  // eq. 14
  d[0] = -2.0 * units::kMm * std::cos(2.0 * units::kPi * t);
  d[1] = 2.0 * units::kMm * std::sin(2.0 * units::kPi * t);
  d[2] = 20.0 / 7.0 * units::kMm * t;
  return d;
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
