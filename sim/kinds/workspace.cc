// workspace: reachability over a grid of two pose coordinates, with the limit that binds.
//
// Tests: tests/sim/kinds/key_coverage_test.cc, range_ends_test.cc and tests/sim/app/runner_test.cc.
#include <algorithm>
#include <cstdio>
#include <limits>

#include "common/units.h"
#include "kinematics/limits.h"
#include "sim/report/progress.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/pose_input.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using units::kDeg;
using units::kMm;

constexpr double kInfinity = std::numeric_limits<double>::infinity();

struct GridAxis {
  int coordinate = 0;  // index into the pose
  double from = 0.0, to = 0.0;  // SI
  int steps = 0;
  double at(int i) const { return steps == 1 ? from : from + (to - from) * i / (steps - 1); }
  const char* key() const { return kPoseKeys[std::size_t(coordinate)]; }
};

class WorkspaceJob : public ScenarioJob {
 public:
  WorkspaceJob(kinematics::HexapodGeometry geometry, GridAxis a, GridAxis b, NamedPose fixed, Requirements requirements)
      : geometry_(std::move(geometry)), a_(a), b_(b), fixed_(std::move(fixed)), requirements_(std::move(requirements)) {}

  ResultSet run() const override {
    const double unit_a = units::poseAxisInputUnit(a_.coordinate).to_si, unit_b = units::poseAxisInputUnit(b_.coordinate).to_si;
    ResultTable points;
    points.name = "workspace";
    points.title = "Reachability over the grid";
    points.columns = {{a_.key(), 4, 1e-9, 0}, {b_.key(), 4, 1e-9, 0},
                      {"reachable", 0}, {"limiting_leg", 0}, {"limiting_quantity", 0},
                      {"stroke_margin_mm", 4, 1e-9, 1e-9}, {"hinge_margin_deg", 4, 1e-9, 1e-9}};
    std::vector<int> category;  // per grid point: 0 reachable, else 1 + 6*kind + leg (the binding limit)
    int reachable = 0;
    for (int i = 0; i < a_.steps; ++i) {
      reportProgress(std::size_t(i), std::size_t(a_.steps));
      for (int j = 0; j < b_.steps; ++j) {
        Pose pose = geometry_.homePose() + fixed_.offset;
        pose[a_.coordinate] += a_.at(i);
        pose[b_.coordinate] += b_.at(j);
        const kinematics::LimitReport limits = kinematics::checkLimits(geometry_, pose);
        double stroke_margin = kInfinity, hinge_margin = kInfinity;
        for (const kinematics::LimitCheck& c : limits.checks) {
          double& margin = c.quantity == kinematics::LimitQuantity::kStroke ? stroke_margin : hinge_margin;
          margin = std::min(margin, c.margin());
        }
        const kinematics::LimitCheck* binding = limits.tightest();
        const bool ok = limits.withinLimits();
        reachable += ok ? 1 : 0;
        // Kept as CSV lines: a 1000 x 1000 grid as cells would take six times the memory of its file.
        points.addCsvRow({Cell::of(a_.at(i) / unit_a), Cell::of(b_.at(j) / unit_b), Cell::of(ok ? 1.0 : 0.0),
                       Cell::of(binding != nullptr ? binding->leg : 0),
                       Cell::of(std::string(binding != nullptr ? kinematics::toString(binding->quantity) : "-")),
                       Cell::of(stroke_margin / kMm), Cell::of(hinge_margin / kDeg)},
                      ok ? "ok" : "limit: " + limits.violations[0].describe());
        // The binding limit of a point outside: the most violated check (stroke, base hinge stop or
        // platform hinge stop, either bending axis, of one leg).
        // Legs that a symmetric layout makes equal tie to rounding; the lowest-numbered of those
        // within 1e-9 of the range of the most violated names the point, so that the map does not
        // speckle with the rounding.
        if (!ok && binding != nullptr) {
          const double worst = binding->margin() / (binding->upper - binding->lower);
          for (const kinematics::LimitCheck& c : limits.checks)
            if (c.leg < binding->leg && c.margin() / (c.upper - c.lower) <= worst + 1e-9) binding = &c;
        }
        int kind = 0;
        if (!ok && binding != nullptr)
          kind = binding->quantity == kinematics::LimitQuantity::kStroke ? 0
                 : binding->quantity == kinematics::LimitQuantity::kBaseHingeFirstAxis ||
                         binding->quantity == kinematics::LimitQuantity::kBaseHingeSecondAxis
                     ? 1
                     : 2;
        category.push_back(ok || binding == nullptr ? 0 : 1 + 6 * kind + (binding->leg - 1));
      }
    }
    const int total = a_.steps * b_.steps;
    points.notes = "Rows marked 'limit' are outside the stroke or the hinge stop; the limiting leg and quantity "
                   "are those with the smallest margin relative to their range. Margins are negative when violated. The map "
                   "(workspace.png) colours each point by its binding limit; where legs tie (a symmetric layout), it "
                   "names the lowest-numbered of them.";
    points.in_report = false;
    ResultSet result;
    ResultTable summary;
    summary.name = "workspace_summary";
    summary.title = "Reach along each axis through home";
    summary.columns = {{"coordinate", 0}, {"lowest_reachable", 4, 1e-9, 0}, {"highest_reachable", 4, 1e-9, 0},
                       {"reachable_points", 0}, {"grid_points", 0}, {"required_reach_plus_minus", 4}, {"meets_requirement", 0}};
    for (const GridAxis* axis : {&a_, &b_}) {
      double lowest = kInfinity, highest = -kInfinity;
      int count = 0;
      for (int i = 0; i < axis->steps; ++i) {
        Pose pose = geometry_.homePose() + fixed_.offset;
        pose[axis->coordinate] += axis->at(i);
        if (!kinematics::checkLimits(geometry_, pose).withinLimits()) continue;
        const double unit = units::poseAxisInputUnit(axis->coordinate).to_si;
        lowest = std::min(lowest, axis->at(i) / unit);
        highest = std::max(highest, axis->at(i) / unit);
        ++count;
      }
      const Requirement* r = requirements_.find(axis->coordinate < 3 ? Quantity::kWorkspaceTranslation : Quantity::kWorkspaceRotation,
                                                LoadCase::kPlatformAlone, axis->coordinate);
      const double unit = units::poseAxisInputUnit(axis->coordinate).to_si;
      summary.addRow({Cell::of(std::string(axis->key())), Cell::of(lowest), Cell::of(highest), Cell::of(count),
                      Cell::of(axis->steps), Cell::of(r != nullptr ? r->value / unit : std::nan("")),
                      Cell::of(std::string(r == nullptr ? kNoRequirement : reaches(axis->coordinate, r->value) ? "yes" : "no"))},
                     count == 0 ? "nothing reachable along this axis" : "ok");
      // The key figure: the reach along the axis on the grid, and the requirement checked on its own.
      const std::string unit_name(units::poseAxisInputUnit(axis->coordinate).name());
      KeyFigure f;
      f.what = std::string("reach along ") + kinematics::kPoseAxisNames[std::size_t(axis->coordinate)] + " through home";
      f.value = count == 0 ? "nothing reachable"
                           : "from " + formatNumber(lowest, 4) + " to " + formatNumber(highest, 4) + " " + unit_name + " on the grid";
      f.required = r == nullptr ? kNoRequirement : r->bound() + " both ways";
      f.verdict = r == nullptr                          ? KeyFigure::Verdict::kUndeclared
                  : reaches(axis->coordinate, r->value) ? KeyFigure::Verdict::kMeets
                                                        : KeyFigure::Verdict::kFails;
      result.figures.push_back(std::move(f));
    }
    result.figures.push_back(informativeFigure("grid points reachable", std::to_string(reachable) + " of " + std::to_string(total)));
    summary.notes = "Each axis alone, the other grid coordinate at zero (plus the fixed offsets). The reach requirement is "
                    "checked on its own, not on the grid: every pose from minus to plus the required reach along the axis "
                    "(201 poses) within the stroke and the hinge stops. " +
                    requirementsSentence(requirements_, {Quantity::kWorkspaceTranslation, Quantity::kWorkspaceRotation});
    result.tables.push_back(std::move(summary));
    result.tables.push_back(std::move(points));
    result.plots.push_back(plot(category));
    result.summary = std::to_string(reachable) + " of " + std::to_string(total) + " grid points reachable";
    return result;
  }
  // The map: one discrete colour per binding limit that occurs (reachable, the stroke of leg i,
  // the base or platform hinge stop of leg i), named on the colour bar.
  Plot plot(const std::vector<int>& category) const {
    static const char* kColours[] = {"#009E73", "#0072B2", "#E69F00", "#D55E00", "#CC79A7", "#56B4E9", "#332288",
                                     "#88CCEE", "#117733", "#999933", "#DDCC77", "#CC6677", "#882255", "#AA4499",
                                     "#44AA99", "#000000", "#777777", "#BBBBBB", "#F0E442"};
    std::vector<int> present(19, -1);  // category -> its index among those present
    int count = 0;
    for (int c = 0; c < 19; ++c)
      if (std::find(category.begin(), category.end(), c) != category.end()) present[std::size_t(c)] = count++;
    const auto name = [](int c) {
      if (c == 0) return std::string("reachable");
      const int kind = (c - 1) / 6, leg = (c - 1) % 6 + 1;
      return std::string(kind == 0 ? "stroke" : kind == 1 ? "base hinge stop" : "platform hinge stop") + ", leg " + std::to_string(leg);
    };
    Plot p;
    p.name = "workspace";
    p.title = "Reachable poses and the limit that binds outside them";
    const double unit_a = units::poseAxisInputUnit(a_.coordinate).to_si, unit_b = units::poseAxisInputUnit(b_.coordinate).to_si;
    std::size_t k = 0;
    for (int i = 0; i < a_.steps; ++i) {
      for (int j = 0; j < b_.steps; ++j, ++k) {
        char line[96];
        std::snprintf(line, sizeof line, "%.9g %.9g %.1f\n", a_.at(i) / unit_a, b_.at(j) / unit_b,
                      present[std::size_t(category[k])] + 0.5);
        p.data += line;
      }
      p.data += "\n";
    }
    std::string palette = "set palette defined (", tics = "set cbtics (";
    int index = 0;
    for (int c = 0; c < 19; ++c) {
      if (present[std::size_t(c)] < 0) continue;
      const std::string colour = std::string("'") + kColours[c] + "'";
      palette += std::string(index ? ", " : "") + std::to_string(index) + " " + colour + ", " + std::to_string(index + 1) + " " + colour;
      tics += std::string(index ? ", " : "") + "'" + name(c) + "' " + formatNumber(index + 0.5);
      ++index;
    }
    p.script = std::string("set xlabel '") + a_.key() + "'\nset ylabel '" + b_.key() + "'\nset cbrange [0:" +
               std::to_string(count) + "]\n" + palette + ")\nset palette maxcolors " + std::to_string(std::max(count, 1)) + "\n" +
               tics + ")\nset cbtics scale 0\nset rmargin 26\n" +
               // Equal scales when both axes are translations or both rotations.
               ((a_.coordinate < 3) == (b_.coordinate < 3) ? "set size ratio -1\n" : "") +
               "plot 'DATA' using 1:2:3 with image notitle\n";
    p.width = 1100;
    return p;
  }

  Json inputs() const override {
    Json grid = Json::object();
    for (const GridAxis* axis : {&a_, &b_}) {
      const double unit = units::poseAxisInputUnit(axis->coordinate).to_si;
      grid[axis->key()] = {{"from", axis->from / unit}, {"to", axis->to / unit}, {"steps", axis->steps}};
    }
    return {{"grid", grid}, {"fixed", poseJson(fixed_)}};
  }

 private:
  // Whether every pose from home − reach to home + reach along `coordinate` (the fixed offsets
  // added) is within the limits: both ends and 200 steps between, finer than any grid's.
  bool reaches(int coordinate, double reach) const {
    for (int i = 0; i <= 200; ++i) {
      Pose pose = geometry_.homePose() + fixed_.offset;
      pose[coordinate] += reach * (-1.0 + i / 100.0);
      if (!kinematics::checkLimits(geometry_, pose).withinLimits()) return false;
    }
    return true;
  }

  kinematics::HexapodGeometry geometry_;
  GridAxis a_, b_;
  NamedPose fixed_;
  Requirements requirements_;
};

}  // namespace

ScenarioKind workspaceKind() {
  return {"workspace", "a grid over two pose coordinates: reachable or not by stroke and hinge limits, with the limiting leg",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            YamlMap grid = in.parameters.map("grid");
            std::vector<GridAxis> axes;
            for (int k = 0; k < 6; ++k) {
              const char* key = kPoseKeys[std::size_t(k)];
              if (!grid.has(key)) continue;
              YamlMap axis_map = grid.map(key);
              GridAxis axis;
              axis.coordinate = k;
              const Range range = k < 3 ? Range::closed(-1e4, 1e4) : Range::closed(-180, 180);
              axis.from = axis_map.quantity("from", range, key);
              axis.to = axis_map.quantity("to", range, key);
              axis.steps = axis_map.integer("steps", Range::closed(1, 1000));
              axis_map.finish();
              axes.push_back(axis);
            }
            if (grid.usable() && axes.size() != 2)
              in.problem(grid, "", "",
                         "give exactly two of x_mm, y_mm, z_mm, alpha_deg, beta_deg, gamma_deg (found " +
                             std::to_string(axes.size()) + ")");
            grid.finish();
            NamedPose fixed;
            if (in.parameters.has("fixed")) {
              YamlMap fixed_map = in.parameters.map("fixed");
              fixed = readPose(fixed_map, false);
            }
            if (axes.size() != 2) return nullptr;
            return std::make_unique<WorkspaceJob>(in.context.hexapod.geometry(), axes[0], axes[1], fixed,
                                                  in.context.hexapod.requirements);
          }};
}

}  // namespace hexbench::sim
