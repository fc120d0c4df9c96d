// helix: the helix trajectory of eq. 14 in the compliant model (the paper's Fig. 9).
//
// Tests: tests/sim/kinds/failed_solves_test.cc, range_ends_test.cc and the golden_regression test.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "common/units.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/pose_input.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using units::kArcsec;
using units::kMm;
using units::kUm;

class HelixJob : public ScenarioJob {
 public:
  HelixJob(HexapodConfig config, StaticOptions solver, int steps)
      : config_(std::move(config)), solver_(solver), steps_(steps) {}

  ResultSet run() const override {
    ResultSet result;
    Plot position, orientation;
    position.name = "helix_position_error";
    position.title = "Position error along the helix of eq. 14 (Fig. 9)";
    orientation.name = "helix_orientation_error";
    orientation.title = "Orientation error along the helix of eq. 14 (Fig. 9)";
    std::string data;
    kinematics::Vector6d sag[2];  // the home command's error at each load: the structure's sag
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // The largest error over the solves that converged; none when no solve did.
    std::optional<double> worst[2];
    for (const bool loaded : {false, true}) {
      ModelOptions options;
      options.payload = loaded;
      const CompliantModel model(config_, options);
      ModelWorkspace workspace(model, solver_);
      const Pose home = model.geometry().homePose();
      ResultTable t;
      t.name = loaded ? "helix_payload" : "helix_platform_alone";
      t.worst_by = "position_error_um";
      t.title = std::string("Helix of eq. 14, ") + (loaded ? config_.payloadLabel() : "platform alone");
      const double tol = 5e-9;  // ten times a tighter re-solve's residual: 3e-10 um, 9e-11 arcsec
      t.columns = {{"t", 3, 1e-12},          {"x_mm", 4, 1e-9},      {"y_mm", 4, 1e-9},       {"z_mm", 4, 1e-9},
                   {"ex_um", 4, tol},        {"ey_um", 4, tol},      {"ez_um", 4, tol},       {"position_error_um", 4, tol},
                   {"ealpha_arcsec", 4, tol}, {"ebeta_arcsec", 4, tol}, {"egamma_arcsec", 4, tol},
                   {"orientation_error_arcsec", 4, tol}};
      t.in_report = false;
      std::vector<kinematics::Vector6d> errors;
      for (int k = 0; k <= steps_; ++k) {
        const double s = double(k) / steps_;
        const Pose desired = home + helixOffset(s);  // eq. 14
        const MoveResult r = summarize(workspace.solve(model.motorAngles(desired, true), desired), desired, -1);
        // A solve that did not converge has no error: every cell of it stays empty.
        const kinematics::Vector6d e = r.converged ? r.error : kinematics::Vector6d::Constant(nan);
        const double pos = e.head<3>().norm() / kUm;
        const double rot = e.tail<3>().norm() / kArcsec;
        if (r.converged) worst[loaded] = std::max(worst[loaded].value_or(0.0), pos);
        std::vector<Cell> cells{Cell::of(s)};
        for (int i = 0; i < 3; ++i) cells.push_back(Cell::of((desired[i] - home[i]) / kMm));
        for (int i = 0; i < 3; ++i) cells.push_back(Cell::of(e[i] / units::poseAxisUnit(i).to_si));
        cells.push_back(Cell::of(pos));
        for (int i = 3; i < 6; ++i) cells.push_back(Cell::of(e[i] / units::poseAxisUnit(i).to_si));
        cells.push_back(Cell::of(rot));
        t.addRow(std::move(cells), r.status);
        errors.push_back(e);
      }
      // The sag at home, solved after the path so that the path's warm starts are unchanged.
      const MoveResult at_home = solveMove(workspace, -1, 0.0, true);
      sag[loaded] = at_home.converged ? at_home.error : kinematics::Vector6d::Constant(nan);
      // Per point: t, then the motion's error (the error minus the sag at home) x, y, z in um and
      // alpha, beta, gamma in arcsec, then the whole error's size in um and arcsec.
      for (std::size_t k = 0; k < errors.size(); ++k) {
        const kinematics::Vector6d m = errors[k] - sag[loaded];
        char line[256];
        std::snprintf(line, sizeof line, "%.6g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", double(k) / steps_, m[0] / kUm,
                      m[1] / kUm, m[2] / kUm, m[3] / kArcsec, m[4] / kArcsec, m[5] / kArcsec, errors[k].head<3>().norm() / kUm,
                      errors[k].tail<3>().norm() / kArcsec);
        data += line;
      }
      data += "\n\n";
      result.tables.push_back(std::move(t));
      tally(result, workspace);
    }
    // Two panels each: the motion's error per component (relative to the sagged home, the part
    // the path itself causes), and the size of the whole error with the sag at home beside it.
    const std::string payload = config_.payloadLabel();
    const auto panels = [&](bool translation) {
      const char* unit = translation ? "um" : "arcsec";
      const int first = translation ? 2 : 5, whole = translation ? 8 : 9;
      const char* names[3] = {translation ? "x" : "alpha", translation ? "y" : "beta", translation ? "z" : "gamma"};
      const double sag_alone = (translation ? sag[0].head<3>().norm() / kUm : sag[0].tail<3>().norm() / kArcsec);
      const double sag_loaded = (translation ? sag[1].head<3>().norm() / kUm : sag[1].tail<3>().norm() / kArcsec);
      std::string s = "set multiplot layout 2,1 title TITLE\nset grid\nset xlabel 'path parameter t of eq. 14'\n"
                      "set key below font ',9' maxrows 2\n";
      s += std::string("set title 'error of the motion: each component relative to the sagged home pose'\n") +
           "set ylabel '" + (translation ? "position" : "orientation") + " error (" + unit + ")'\nplot ";
      for (int c = 0; c < 3; ++c)
        s += std::string(c ? ", " : "") + "'DATA' index 0 using 1:" + std::to_string(first + c) + " with lines lt " +
             std::to_string(c + 1) + " title '" + names[c] + ", platform alone', 'DATA' index 1 using 1:" +
             std::to_string(first + c) + " with lines lt " + std::to_string(c + 1) + " dt 2 title '" + names[c] + ", " + payload + "'";
      s += "\nset title 'the whole error (output minus desired) and the sag at home'\nset yrange [0:*]\nplot ";
      s += "'DATA' index 0 using 1:" + std::to_string(whole) + " with lines lt 1 title 'whole, platform alone', 'DATA' index 1 using 1:" +
           std::to_string(whole) + " with lines lt 4 title 'whole, " + payload + "'";
      if (std::isfinite(sag_alone)) s += ", " + formatNumber(sag_alone, 9) + " with lines lt 1 dt 2 title 'sag at home, platform alone: " + formatNumber(sag_alone, 3) + " " + unit + "'";
      if (std::isfinite(sag_loaded)) s += ", " + formatNumber(sag_loaded, 9) + " with lines lt 4 dt 2 title 'sag at home, " + payload + ": " + formatNumber(sag_loaded, 3) + " " + unit + "'";
      return s + "\nunset multiplot\n";
    };
    position.data = orientation.data = data;
    position.script = panels(true);
    orientation.script = panels(false);
    position.height = orientation.height = 900;
    result.plots.push_back(std::move(position));
    result.plots.push_back(std::move(orientation));
    result.tables[0].notes = "Trajectory of eq. 14 commanded with the rigid IK and the passive-spiral correction; errors are "
                             "output minus desired under gravity at zenith (so they include the sag), the rotation as "
                             "the vector log(R R_desired^T) about B's axes. See the PNG plots (like the paper's Fig. 9: each component "
                             "of the motion's own error, relative to the sagged home pose, and the whole error beside the "
                             "sag at home) and the CSV files.";
    const auto largest = [](const std::optional<double>& um) {
      if (!um) return std::string("none (no solve converged)");
      char text[32];
      std::snprintf(text, sizeof text, "%.2f um", *um);
      return std::string(text);
    };
    result.summary = "largest position error " + largest(worst[0]) + " alone, " + largest(worst[1]) + " with the payload";
    // No requirement bounds a trajectory's error as a whole (the move requirements bound single moves).
    result.figures.push_back(informativeFigure("largest position error along the helix, platform alone", largest(worst[0])));
    result.figures.push_back(informativeFigure("largest position error along the helix, with the payload", largest(worst[1])));
    return result;
  }
  Json inputs() const override { return {{"steps", steps_}}; }

 private:
  HexapodConfig config_;
  StaticOptions solver_;
  int steps_;
};

}  // namespace

ScenarioKind helixKind() {
  return {"helix", "the helix of eq. 14 in the compliant model, with and without payload: position and orientation error (Fig. 9)",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const int steps = in.parameters.integer("steps", Range::closed(100, 100000));
            return std::make_unique<HelixJob>(in.context.hexapod, in.context.solver, steps);
          }};
}

}  // namespace hexbench::sim
