// lateral_stiffness: push-pull at the platform origin in the compliant model (the paper's Fig. 14).
//
// Tests: tests/sim/kinds/geometry_forms_test.cc (against the analytic stiffness),
//  failed_solves_test.cc and the golden_regression test.
#include <cmath>
#include <cstdio>

#include "common/text.h"
#include "common/units.h"
#include "kinematics/stiffness.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/report/plot.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/pose_input.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using units::kUm;

struct LineFit {
  double slope = 0.0, intercept = 0.0, r_squared = 0.0;
};

// Least-squares line y = slope·x + intercept and its R².
LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = double(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  LineFit f;
  f.slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  f.intercept = (sy - f.slope * sx) / n;
  double ss_res = 0, ss_tot = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    ss_res += std::pow(y[i] - (f.slope * x[i] + f.intercept), 2);
    ss_tot += std::pow(y[i] - sy / n, 2);
  }
  f.r_squared = 1.0 - ss_res / ss_tot;
  return f;
}

class LateralStiffnessJob : public ScenarioJob {
 public:
  LateralStiffnessJob(HexapodConfig config, StaticOptions solver, double max_force, int steps, bool payload)
      : config_(std::move(config)), solver_(solver), max_force_(max_force), steps_(steps), payload_(payload) {}

  ResultSet run() const override {
    ModelOptions options;
    options.payload = payload_;
    ResultSet result;
    const CompliantModel model(config_, options);
    ModelWorkspace workspace(model, solver_);
    const Pose home = model.geometry().homePose();
    const kinematics::Vector6d motors = model.motorAngles(home, true);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    ResultTable points;
    points.name = "push_pull";
    points.title = "Push-pull at " + config_.posePointName();
    // Tolerances about ten times a tighter re-solve's residuals: 1.1e-10 um, 1e-9 N/um, 2e-10 um.
    points.columns = {{"axis", 0}, {"force_N", 1, 1e-9}, {"displacement_um", 5, 2e-9}};
    ResultTable summary;
    summary.name = "lateral_stiffness";
    summary.title = "Lateral stiffness at " + config_.posePointName();
    summary.columns = {{"axis", 0}, {"hexbench_N_per_um", 3, 1e-8}, {"fit_r_squared", 9, 1e-9},
                       {"analytic_ideal_hinges_N_per_um", 3, 1e-6}};
    const LateralStiffnessColumns lateral(config_.requirements);
    const std::vector<Column> more = lateral.columns();
    summary.columns.insert(summary.columns.end(), more.begin(), more.end());
    std::string data;
    const kinematics::StiffnessSummary analytic = kinematics::stiffnessAt(
        model.geometry(), home, config_.legAxialStiffness(), Eigen::Vector3d::Zero());
    const Eigen::Vector3d none = Eigen::Vector3d::Zero();
    double stiffness[2] = {0, 0};
    LineFit fits[2];
    for (int axis = 0; axis < 2; ++axis) {
      const std::string axis_name = kinematics::kPoseAxisNames[std::size_t(axis)];
      // 0 → max → 0 in `steps` equal steps each way, as the paper's push-pull gauge (Fig. 14).
      std::vector<double> forces, displacements;
      double reference = 0.0;
      bool failed = false;
      for (int k = 0; k <= 2 * steps_; ++k) {
        const int level = k <= steps_ ? k : 2 * steps_ - k;
        const double force = max_force_ * level / steps_;
        Eigen::Vector3d f = Eigen::Vector3d::Zero();
        f[axis] = force;
        workspace.setExternalLoad(f, none, none);
        const StaticSolution s = workspace.solve(motors, home);
        if (!s.converged()) {
          points.addRow({Cell::of(axis_name), Cell::of(force), Cell::of(nan)},
                        std::string(toString(s.status)) + ": " + s.message);
          failed = true;
          continue;
        }
        if (k == 0) reference = s.pose[axis];
        const double d = (s.pose[axis] - reference) / kUm;
        forces.push_back(force);
        displacements.push_back(d);
        points.addRow({Cell::of(axis_name), Cell::of(force), Cell::of(d)});
        char line[64];
        std::snprintf(line, sizeof line, "%.9g %.9g\n", d, force);
        data += line;
      }
      data += "\n\n";
      workspace.setExternalLoad(none, none, none);
      const LineFit fit = fitLine(displacements, forces);
      stiffness[axis] = failed ? nan : fit.slope;
      fits[axis] = fit;
      std::vector<Cell> cells{Cell::of(axis_name), Cell::of(failed ? nan : fit.slope), Cell::of(failed ? nan : fit.r_squared),
                              Cell::of((axis == 0 ? analytic.lateral_x : analytic.lateral_y) / units::kNPerUm)};
      const std::vector<Cell> rest = lateral.cells(config_.requirements, axis, failed ? nan : fit.slope);
      cells.insert(cells.end(), rest.begin(), rest.end());
      summary.addRow(std::move(cells), failed ? "a solve did not converge" : "ok");
    }
    summary.notes = "Force along x or y at " + config_.posePointName() + ", " + (payload_ ? "with" : "without") +
                    " the payload, gravity at zenith, platform free to rotate; stiffness is the slope of a straight-line "
                    "fit over the loading and unloading points. The analytic figure has ideal hinges and no screw "
                    "back-drive. " + requirementsSentence(config_.requirements, {Quantity::kLateralStiffness}) +
                    (referencesSentence(config_.requirements, kLateralReferences).empty() ? "" : " ") +
                    referencesSentence(config_.requirements, kLateralReferences);
    // The sag of the payload that follows from the calibrated geometry: home command at zenith,
    // payload on minus payload off.
    ResultTable sag;
    sag.name = "payload_sag";
    sag.title = "Sag of the " + config_.payloadLabel() + " at zenith (home command)";
    sag.columns = {{"quantity", 0}, {"hexbench_um", 3, 5e-9}};
    {
      ModelOptions off;
      off.payload = false;
      const CompliantModel unloaded(config_, off), loaded(config_, ModelOptions{});
      ModelWorkspace at_rest(unloaded, solver_), under_payload(loaded, solver_);
      const MoveResult a = solveMove(at_rest, -1, 0.0, true), b = solveMove(under_payload, -1, 0.0, true);
      tally(result, at_rest);
      tally(result, under_payload);
      const bool ok = a.converged && b.converged;
      sag.addRow({Cell::of(std::string("piston under the payload")), Cell::of(ok ? (b.error[2] - a.error[2]) / kUm : nan)},
                 ok ? "ok" : "a solve did not converge");
      // The sag is no move, so no requirement bounds it alone; it enters every z move's error with
      // the payload, which the moves' requirement bounds.
      const Requirement* z = config_.requirements.find(Quantity::kTranslationError, LoadCase::kWithPayload, 2);
      sag.notes = "A prediction for this hexapod: no requirement bounds the sag itself. It is part of every move's z "
                  "error with the payload" +
                  (z != nullptr ? ", which the requirement on the z moves' translation error bounds (" + z->bound() + ")"
                                : std::string(" (no requirement on it is declared)")) +
                  "; kinds moves and table3 split it out.";
    }
    tally(result, workspace);
    result.tables.push_back(std::move(summary));
    result.tables.push_back(std::move(sag));
    result.tables.push_back(std::move(points));
    auto figure = [](double k) {
      if (!std::isfinite(k)) return std::string("not converged");
      char text[32];
      std::snprintf(text, sizeof text, "%.2f N/um", k);
      return std::string(text);
    };
    // The push-pull points of x and y, each axis's fitted line with its slope, and lines of the
    // slopes of the references the file declares through the origin.
    Plot plot;
    plot.name = "lateral_stiffness";
    plot.title = "Lateral stiffness: push-pull at " + config_.posePointName() + (payload_ ? ", with the payload" : ", platform alone");
    plot.data = data;
    std::string script = "set xlabel 'displacement along the push (um)'\nset ylabel 'force (N)'\nset key left top\nset grid\n"
                         "set xrange [0:*]\nset yrange [0:*]\n";
    for (int axis = 0; axis < 2; ++axis)
      if (std::isfinite(stiffness[axis]))
        script += "fit" + std::to_string(axis) + "(d) = " + formatNumber(fits[axis].slope, 12) + " * d + " +
                  formatNumber(fits[axis].intercept, 12) + "\n";
    script += "plot 'DATA' index 0 using 1:2 with points pt 6 ps 1.4 lt 1 title 'x, push and release', "
              "'DATA' index 1 using 1:2 with points pt 2 ps 1.2 lt 2 title 'y, push and release'";
    for (int axis = 0; axis < 2; ++axis)
      if (std::isfinite(stiffness[axis]))
        script += ", fit" + std::to_string(axis) + "(x) with lines lt " + std::to_string(axis + 1) + " title '" +
                  (axis == 0 ? "x" : "y") + " fit: " + figure(stiffness[axis]) + "'";
    // Each reference the hexapod's file declares as a line through the origin, with its source; the
    // requirement as a line too.
    int line_type = 3;
    for (const ReferenceId id : kLateralReferences) {
      const Reference* r = config_.requirements.reference(id);
      if (r == nullptr) continue;
      script += ", " + formatNumber(r->reported()) + " * x with lines lt " + std::to_string(line_type) + " dt " +
                std::to_string(line_type - 1) + " title " + gnuplotString(r->key.substr(r->key.rfind('.') + 1) + ": " + r->quoted());
      ++line_type;
    }
    if (const Requirement* r = config_.requirements.find(Quantity::kLateralStiffness, LoadCase::kWithPayload))
      script += ", " + formatNumber(r->reported()) + " * x with lines lc rgb 'black' dt 2 lw 1.5 title " +
                gnuplotString("requirement: " + r->bound());
    script += "\n";
    plot.script = script;
    result.plots.push_back(std::move(plot));
    addLateralFigures(result.figures, config_.requirements, stiffness[0], stiffness[1],
                      config_.posePointName() + (payload_ ? ", with the payload" : ", platform alone"));
    result.summary = "x " + figure(stiffness[0]) + ", y " + figure(stiffness[1]) +
                     lateralVerdict(config_.requirements, stiffness[0], stiffness[1]);
    return result;
  }

  Json inputs() const override { return {{"max_force_N", max_force_}, {"steps", steps_}, {"payload", payload_}}; }

 private:
  HexapodConfig config_;
  StaticOptions solver_;
  double max_force_;
  int steps_;
  bool payload_;
};

}  // namespace

ScenarioKind lateralStiffnessKind() {
  return {"lateral_stiffness",
          "push-pull in x and y at the platform origin in the compliant model, straight-line fit and R^2 (Fig. 14)",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const double max_force = in.parameters.quantity("max_force_N", Range::physical(1e-3, 1e6, "a push between 1 mN and 1 MN"));
            const int steps = in.parameters.integer("steps", Range::closed(1, 1000));
            const std::string payload = in.parameters.choice("payload", {"on", "off"});
            return std::make_unique<LateralStiffnessJob>(in.context.hexapod, in.context.solver, max_force, steps,
                                                         payload == "on");
          }};
}

}  // namespace hexbench::sim
