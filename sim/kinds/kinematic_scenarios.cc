// Scenario kinds that need only the kinematics: the inverse-kinematics table, the analytic
// stiffness and the workspace map.
#include <algorithm>
#include <cmath>

#include "kinematics/inverse_kinematics.h"
#include "kinematics/limits.h"
#include "kinematics/stiffness.h"
#include "common/units.h"
#include "sim/kinds/kinematic_scenarios.h"
#include "sim/kinds/kinematics_report.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using units::kDeg;
using units::kMm;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The six pose coordinates as they are written in YAML, with their units.
constexpr const char* kPoseKeys[6] = {"x_mm", "y_mm", "z_mm", "alpha_deg", "beta_deg", "gamma_deg"};

struct NamedPose {
  std::string name;
  Pose offset = Pose::Zero();  // from home, SI
};

// A pose given as its displacement from home; every coordinate defaults to 0.
NamedPose readPose(YamlMap& map, bool named) {
  NamedPose pose;
  if (named) pose.name = map.text("name");
  for (int k = 0; k < 6; ++k) {
    const Range range = k < 3 ? Range::closed(-1e4, 1e4) : Range::closed(-180, 180);
    pose.offset[k] = map.optionalQuantity(kPoseKeys[k], range).value_or(0.0);
  }
  map.finish();
  return pose;
}

void describePose(JsonWriter& json, const NamedPose& pose) {
  json.beginObject();
  if (!pose.name.empty()) json.field("name", pose.name);
  for (int k = 0; k < 6; ++k) json.field(kPoseKeys[k], pose.offset[k] / (k < 3 ? kMm : kDeg));
  json.endObject();
}

// A pose outside the stroke or the hinge stop is a user error at the place it is written.
void requireReachable(YamlDocument& document, const YamlMap& map, const kinematics::HexapodGeometry& geometry,
                      const Pose& pose) {
  const kinematics::LimitReport limits = kinematics::checkLimits(geometry, pose);
  if (limits.withinLimits()) return;
  std::string text = "the pose is outside the hexapod's limits: " + limits.violations[0].describe();
  if (limits.violations.size() > 1) text += " (and " + std::to_string(limits.violations.size() - 1) + " more)";
  document.addProblem(map.mark(), map.path(), "", text);
}

// --- ik_table ------------------------------------------------------------------------------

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
    return result;
  }
  void describeInputs(JsonWriter& json) const override {
    json.key("poses").beginArray();
    for (const NamedPose& p : poses_) describePose(json, p);
    json.endArray();
  }

 private:
  kinematics::HexapodGeometry geometry_;
  std::vector<NamedPose> poses_;
};

class IkTableKind : public ScenarioKind {
 public:
  std::string name() const override { return "ik_table"; }
  std::string summary() const override {
    return "leg lengths, active and passive length (dL1, dL2), hinge angles and limits for a list of poses";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    const kinematics::HexapodGeometry geometry = context.hexapod.geometry();
    std::vector<NamedPose> poses;
    for (YamlMap& item : parameters.mapList("poses")) {
      poses.push_back(readPose(item, true));
      if (document.problems().size() == before) requireReachable(document, item, geometry, geometry.homePose() + poses.back().offset);
    }
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    return std::make_unique<IkTableJob>(geometry, std::move(poses));
  }
};

// --- stiffness -----------------------------------------------------------------------------

class StiffnessJob : public ScenarioJob {
 public:
  StiffnessJob(const HexapodConfig& hexapod, NamedPose pose, Eigen::Vector3d point)
      : geometry_(hexapod.geometry()),
        hinge_axial_(hexapod.hinge.parameters().stiffness(hinge::kAxial, hinge::kAxial)),
        actuator_(hexapod.actuator_stiffness), pose_(std::move(pose)), p_PoQ_P_(point) {}

  ResultSet run() const override {
    const Pose pose = geometry_.homePose() + pose_.offset;
    const kinematics::Vector6d k = kinematics::Vector6d::Constant(kinematics::legAxialStiffness(hinge_axial_, actuator_));
    const Eigen::Vector3d p_PoQ_B = kinematics::transformFromPose(pose).R_BP * p_PoQ_P_;
    const kinematics::StiffnessSummary s = kinematics::stiffnessAt(geometry_, pose, k, p_PoQ_B);
    ResultSet result;
    ResultTable summary;
    summary.name = "stiffness";
    summary.title = "Stiffness at the point (analytic, ideal hinges)";
    const double tol = 1e-6;  // N/µm; the analytic figures are deterministic to rounding
    summary.columns = {{"quantity", 0}, {"hexbench_N_per_um", 3, tol, 1e-9}, {"paper_simulated_N_per_um", 2},
                       {"paper_measured_N_per_um", 1}};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    auto row = [&](const char* q, double value, double simulated, double measured) {
      summary.addRow({Cell::of(q), Cell::of(value / units::kNPerUm), Cell::of(simulated), Cell::of(measured)});
    };
    row("lateral x, platform free to rotate", s.lateral_x, 139.71, 131.6);
    row("lateral y, platform free to rotate", s.lateral_y, 139.71, 133.0);
    row("vertical, platform free to rotate", s.vertical, nan, nan);
    row("lateral x, rotation held", s.lateral_x_rotation_held, nan, nan);
    row("lateral y, rotation held", s.lateral_y_rotation_held, nan, nan);
    row("vertical, rotation held", s.vertical_rotation_held, nan, nan);
    summary.notes = "K = J^T diag(k_leg) J (kinematics/stiffness.h): legs of two hinges (axial " +
                    hexbench::formatNumber(hinge_axial_) + " N/m each) in series with the actuator; hinge bending "
                    "and torsion are left out, so the compliant model (sim/, issue 5) will come out a little stiffer. "
                    "Paper: 139.71 N/um simulated (section 5), 131.6 (x) and 133.0 (y) N/um measured (section 6.2); "
                    "requirement at least 80 N/um.";
    result.tables.push_back(std::move(summary));

    const kinematics::Matrix6d K = kinematics::stiffnessMatrix(geometry_, pose, k);
    ResultTable matrix;
    matrix.name = "stiffness_matrix";
    matrix.title = "Stiffness matrix K about Po in B (rows/columns x, y, z [m], rx, ry, rz [rad]; N/m, N/rad, N*m/rad)";
    matrix.columns = {{"row", 0}};
    for (const char* c : {"x", "y", "z", "rx", "ry", "rz"}) matrix.columns.push_back({std::string("K_") + c + "_SI", 1, 1e-3, 1e-9});
    const char* names[6] = {"x", "y", "z", "rx", "ry", "rz"};
    for (int r = 0; r < 6; ++r) {
      std::vector<Cell> cells{Cell::of(std::string(names[r]))};
      for (int c = 0; c < 6; ++c) cells.push_back(Cell::of(K(r, c)));
      matrix.addRow(std::move(cells));
    }
    result.tables.push_back(std::move(matrix));
    char line[160];
    std::snprintf(line, sizeof line, "lateral %.2f / %.2f N/um, vertical %.1f N/um (paper simulated 139.71)",
                  s.lateral_x / units::kNPerUm, s.lateral_y / units::kNPerUm, s.vertical / units::kNPerUm);
    result.summary = line;
    return result;
  }
  void describeInputs(JsonWriter& json) const override {
    json.key("pose");
    describePose(json, pose_);
    json.key("point_mm").beginArray();
    for (int k = 0; k < 3; ++k) json.value(p_PoQ_P_[k] / kMm);
    json.endArray();
    json.field("hinge_axial_stiffness_N_per_m", hinge_axial_);
    json.field("actuator_stiffness_N_per_m", actuator_);
  }

 private:
  kinematics::HexapodGeometry geometry_;
  double hinge_axial_, actuator_;
  NamedPose pose_;
  Eigen::Vector3d p_PoQ_P_;
};

class StiffnessKind : public ScenarioKind {
 public:
  std::string name() const override { return "stiffness"; }
  std::string summary() const override {
    return "analytic stiffness K = J^T diag(k_leg) J, lateral and vertical stiffness and compliance at a point";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    NamedPose pose;
    if (parameters.has("pose")) {
      YamlMap pose_map = parameters.map("pose");
      pose = readPose(pose_map, false);
      if (document.problems().size() == before)
        requireReachable(document, pose_map, context.hexapod.geometry(), context.hexapod.geometry().homePose() + pose.offset);
    }
    const Eigen::Vector3d point = parameters.vector3("point_mm", Range::closed(-1e4, 1e4));
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    return std::make_unique<StiffnessJob>(context.hexapod, pose, point);
  }
};

// --- workspace -----------------------------------------------------------------------------

struct GridAxis {
  int coordinate = 0;  // index into the pose
  double from = 0.0, to = 0.0;  // SI
  int steps = 0;
  double at(int i) const { return steps == 1 ? from : from + (to - from) * i / (steps - 1); }
};

class WorkspaceJob : public ScenarioJob {
 public:
  WorkspaceJob(kinematics::HexapodGeometry geometry, GridAxis a, GridAxis b, NamedPose fixed)
      : geometry_(std::move(geometry)), a_(a), b_(b), fixed_(std::move(fixed)) {}

  ResultSet run() const override {
    const double unit_a = a_.coordinate < 3 ? kMm : kDeg, unit_b = b_.coordinate < 3 ? kMm : kDeg;
    ResultTable points;
    points.name = "workspace";
    points.title = "Reachability over the grid";
    points.columns = {{kPoseKeys[a_.coordinate], 4, 1e-9, 0}, {kPoseKeys[b_.coordinate], 4, 1e-9, 0},
                      {"reachable", 0}, {"limiting_leg", 0}, {"limiting_quantity", 0},
                      {"stroke_margin_mm", 4, 1e-9, 1e-9}, {"hinge_margin_deg", 4, 1e-9, 1e-9}};
    std::string data;
    int reachable = 0;
    for (int i = 0; i < a_.steps; ++i) {
      for (int j = 0; j < b_.steps; ++j) {
        Pose pose = geometry_.homePose() + fixed_.offset;
        pose[a_.coordinate] += a_.at(i);
        pose[b_.coordinate] += b_.at(j);
        const kinematics::LimitReport limits = kinematics::checkLimits(geometry_, pose);
        double stroke_margin = kInfinity, hinge_margin = kInfinity;
        const kinematics::LimitCheck* worst = nullptr;
        double worst_relative = kInfinity;
        for (const kinematics::LimitCheck& c : limits.checks) {
          const bool stroke = c.quantity == kinematics::LimitQuantity::kStroke;
          (stroke ? stroke_margin : hinge_margin) = std::min(stroke ? stroke_margin : hinge_margin, c.margin());
          const double relative = c.margin() / (c.upper - c.lower);
          if (relative < worst_relative) {
            worst_relative = relative;
            worst = &c;
          }
        }
        const bool ok = limits.withinLimits();
        reachable += ok ? 1 : 0;
        points.addRow({Cell::of(a_.at(i) / unit_a), Cell::of(b_.at(j) / unit_b), Cell::of(ok ? 1.0 : 0.0),
                       Cell::of(worst != nullptr ? worst->leg : 0), Cell::of(std::string(kinematics::toString(worst->quantity))),
                       Cell::of(stroke_margin / kMm), Cell::of(hinge_margin / kDeg)},
                      ok ? "ok" : "limit: " + limits.violations[0].describe());
        char line[96];
        std::snprintf(line, sizeof line, "%.9g %.9g %d\n", a_.at(i) / unit_a, b_.at(j) / unit_b, ok ? 1 : 0);
        data += line;
      }
      data += "\n";
    }
    const int total = a_.steps * b_.steps;
    points.notes = "Rows marked 'limit' are outside the stroke or the hinge stop; the limiting leg and quantity "
                   "are those with the smallest margin relative to their range. Margins are negative when violated.";
    points.in_report = false;
    ResultSet result;
    ResultTable summary;
    summary.name = "workspace_summary";
    summary.title = "Reach along each axis through home";
    summary.columns = {{"coordinate", 0}, {"lowest_reachable", 4, 1e-9, 0}, {"highest_reachable", 4, 1e-9, 0},
                       {"reachable_points", 0}, {"grid_points", 0}};
    for (const GridAxis* axis : {&a_, &b_}) {
      double lowest = kInfinity, highest = -kInfinity;
      int count = 0;
      for (int i = 0; i < axis->steps; ++i) {
        Pose pose = geometry_.homePose() + fixed_.offset;
        pose[axis->coordinate] += axis->at(i);
        if (!kinematics::checkLimits(geometry_, pose).withinLimits()) continue;
        const double unit = axis->coordinate < 3 ? kMm : kDeg;
        lowest = std::min(lowest, axis->at(i) / unit);
        highest = std::max(highest, axis->at(i) / unit);
        ++count;
      }
      summary.addRow({Cell::of(std::string(kPoseKeys[axis->coordinate])), Cell::of(lowest), Cell::of(highest),
                      Cell::of(count), Cell::of(axis->steps)},
                     count == 0 ? "nothing reachable along this axis" : "ok");
    }
    summary.notes = "Each axis alone, the other grid coordinate at zero (plus the fixed offsets).";
    result.tables.push_back(std::move(summary));
    result.tables.push_back(std::move(points));
    Plot plot;
    plot.name = "workspace";
    plot.title = "Reachable poses";
    plot.data = data;
    plot.script = std::string("set xlabel '") + kPoseKeys[a_.coordinate] + "'\nset ylabel '" + kPoseKeys[b_.coordinate] +
                  "'\nset title 'Reachable (1) and outside the limits (0)'\nset cbrange [0:1]\nset palette defined (0 '#d73027', 1 '#1a9850')\n"
                  "plot 'DATA' using 1:2:3 with image notitle\n";
    result.plots.push_back(std::move(plot));
    result.summary = std::to_string(reachable) + " of " + std::to_string(total) + " grid points reachable";
    return result;
  }
  void describeInputs(JsonWriter& json) const override {
    json.key("grid").beginObject();
    for (const GridAxis* axis : {&a_, &b_}) {
      const double unit = axis->coordinate < 3 ? kMm : kDeg;
      json.key(kPoseKeys[axis->coordinate]).beginObject().field("from", axis->from / unit).field("to", axis->to / unit)
          .field("steps", axis->steps).endObject();
    }
    json.endObject();
    json.key("fixed");
    describePose(json, fixed_);
  }

 private:
  kinematics::HexapodGeometry geometry_;
  GridAxis a_, b_;
  NamedPose fixed_;
};

class WorkspaceKind : public ScenarioKind {
 public:
  std::string name() const override { return "workspace"; }
  std::string summary() const override {
    return "a grid over two pose coordinates: reachable or not by stroke and hinge limits, with the limiting leg";
  }
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const override {
    const std::size_t before = document.problems().size();
    YamlMap grid = parameters.map("grid");
    std::vector<GridAxis> axes;
    for (int k = 0; k < 6; ++k) {
      if (!grid.has(kPoseKeys[k])) continue;
      YamlMap axis_map = grid.map(kPoseKeys[k]);
      GridAxis axis;
      axis.coordinate = k;
      const Range range = k < 3 ? Range::closed(-1e4, 1e4) : Range::closed(-180, 180);
      axis.from = axis_map.quantity("from", range, kPoseKeys[k]);
      axis.to = axis_map.quantity("to", range, kPoseKeys[k]);
      axis.steps = axis_map.integer("steps", Range::closed(1, 1000));
      axis_map.finish();
      axes.push_back(axis);
    }
    if (grid.usable() && axes.size() != 2)
      document.addProblem(grid.mark(), grid.path(), "",
                          "give exactly two of x_mm, y_mm, z_mm, alpha_deg, beta_deg, gamma_deg (found " +
                              std::to_string(axes.size()) + ")");
    grid.finish();
    NamedPose fixed;
    if (parameters.has("fixed")) {
      YamlMap fixed_map = parameters.map("fixed");
      fixed = readPose(fixed_map, false);
    }
    parameters.finish();
    if (document.problems().size() != before) return nullptr;
    return std::make_unique<WorkspaceJob>(context.hexapod.geometry(), axes[0], axes[1], fixed);
  }
};

}  // namespace

const ScenarioKind& ikTableKind() {
  static const IkTableKind kind;
  return kind;
}
const ScenarioKind& stiffnessKind() {
  static const StiffnessKind kind;
  return kind;
}
const ScenarioKind& workspaceKind() {
  static const WorkspaceKind kind;
  return kind;
}

}  // namespace hexbench::sim
