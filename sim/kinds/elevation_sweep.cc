// elevation_sweep: the home command from horizon to zenith.
//
// Tests: tests/sim/kinds/failed_solves_test.cc, range_ends_test.cc, geometry_forms_test.cc and the
//  golden_regression test.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/text.h"
#include "common/units.h"
#include "sim/report/progress.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"

namespace hexbench::sim {
namespace {

using units::kArcsec;
using units::kDeg;
using units::kUm;

class ElevationSweepJob : public ScenarioJob {
 public:
  ElevationSweepJob(HexapodConfig config, StaticOptions solver, double step)
      : config_(std::move(config)), solver_(solver), step_(step) {}

  ResultSet run() const override {
    ResultSet result;
    ResultTable t;
    t.name = "elevation_sweep";
    t.title = "Home command against telescope elevation, " + config_.payloadLabel();
    // About ten times the residuals of a tighter re-solve (--update-golden): offsets 1.4e-10 um and
    // 1e-10 arcsec, stress 1e-9 MPa, safety 1e-10, modes 5e-7 Hz.
    const double tol = 2e-9;
    t.columns = {{"elevation_deg", 1, 1e-9}, {"decentre_x_um", 4, tol}, {"decentre_y_um", 4, tol},
                 {"piston_um", 4, tol},      {"tilt_alpha_arcsec", 4, tol}, {"tilt_beta_arcsec", 4, tol},
                 {"max_hinge_stress_MPa", 3, 1e-8}, {"min_safety_factor_at_home", 3, 2e-9},
                 {"first_mode_Hz", 3, 1e-5}, {"first_mode", 0},
                 {"first_platform_mode_Hz", 3, 1e-5}, {"first_platform_mode", 0}};
    std::string data;
    // The home command at every elevation against the requirements on the hinges' safety and the
    // modes (with the payload, as the model here carries it), and the sag's largest offsets.
    const LoadCase load = LoadCase::kWithPayload;
    const Requirement* safety = config_.requirements.find(Quantity::kHingeSafetyFactor, load);
    const Requirement* first_mode = config_.requirements.find(Quantity::kFirstMode, load);
    const Requirement* platform_mode = config_.requirements.find(Quantity::kFirstPlatformMode, load);
    RequirementTally checked("home command", "elevations");
    double largest_decentre = std::nan(""), largest_tilt = std::nan("");
    std::string decentre_at, tilt_at;
    const int count = int(std::floor(90.0 * kDeg / step_ + 1e-9));
    for (int k = 0; k <= count; ++k) {
      reportProgress(std::size_t(k), std::size_t(count + 1));
      const double elevation = std::min(90.0 * kDeg, k * step_);
      ModelOptions options;
      options.elevation = elevation;
      const CompliantModel model(config_, options);
      ModelWorkspace workspace(model, solver_);
      const MoveResult r = solveMove(workspace, -1, 0.0, true);
      const FirstModes modes = r.converged ? firstModesAtHome(workspace) : FirstModes{};
      tally(result, workspace);
      // A solve that did not converge has no offsets: its cells stay empty.
      const kinematics::Vector6d e = r.converged ? r.error : kinematics::Vector6d::Constant(std::nan(""));
      const auto offset = [&](int axis) { return Cell::of(e[axis] / units::poseAxisUnit(axis).to_si); };
      if (r.converged) {
        const std::string at = formatNumber(elevation / kDeg) + " deg";
        if (safety != nullptr) checked.add(*safety, r.min_safety_factor, at);
        if (first_mode != nullptr) checked.add(*first_mode, modes.frequency, at);
        if (platform_mode != nullptr) checked.add(*platform_mode, modes.platform_frequency, at);
        const double decentre = std::hypot(e[0], e[1]) / kUm, tilt = std::hypot(e[3], e[4]) / kArcsec;
        if (!(decentre <= largest_decentre)) largest_decentre = decentre, decentre_at = at;
        if (!(tilt <= largest_tilt)) largest_tilt = tilt, tilt_at = at;
      }
      t.addRow({Cell::of(elevation / kDeg), offset(0), offset(1), offset(2), offset(3), offset(4), Cell::of(r.max_stress / units::kMPa),
                Cell::of(r.min_safety_factor), Cell::of(modes.frequency), Cell::of(modes.name.empty() ? std::string("-") : modes.name),
                Cell::of(modes.platform_frequency),
                Cell::of(modes.platform_name.empty() ? std::string("-") : modes.platform_name)},
               r.status);
      char line[160];
      std::snprintf(line, sizeof line, "%.6g %.9g %.9g %.9g %.9g %.9g\n", elevation / kDeg, e[0] / kUm, e[1] / kUm, e[2] / kUm,
                    e[3] / kArcsec, e[4] / kArcsec);
      data += line;
    }
    const Eigen::Vector3d& axis = config_.elevation_axis;
    t.notes = "Gravity turns about the hexapod's elevation axis [" + formatNumber(axis.x(), 4) + ", " + formatNumber(axis.y(), 4) +
              ", " + formatNumber(axis.z(), 4) + "] of the base (telescope.elevation_axis; 90 deg = zenith, gravity along -z of "
              "the base); "
              "decentre, piston and tilt are the platform's offsets from home under the home command (the tilts as "
              "components of the rotation vector). The first mode and the first platform mode (one that is not the "
              "legs' own) are those at the equilibrium of each row (kind modes). min_safety_factor_at_home is the smallest "
              "hinge safety factor (eq. 2) at the home command of the row; hinge_sweep and moves give the one at the stop.";
    result.tables.push_back(std::move(t));
    Plot plot;
    plot.name = "elevation_sweep";
    plot.title = "The platform's offsets from home under the home command against elevation, " + config_.payloadLabel();
    plot.data = data;
    plot.height = 900;
    // One panel per unit: decentres and piston in um, tilts in arcsec.
    plot.script = "set multiplot layout 2,1 title TITLE\nset grid\nset key below font ',9'\n"
                  "set xlabel 'telescope elevation (deg; 90 = zenith)'\nset xrange [0:90]\n"
                  "set title 'decentre and piston'\nset ylabel 'um'\n"
                  "plot 'DATA' using 1:2 with linespoints lt 1 title 'decentre x', 'DATA' using 1:3 with linespoints lt 2 "
                  "title 'decentre y', 'DATA' using 1:4 with linespoints lt 3 title 'piston z'\n"
                  "set title 'tilt'\nset ylabel 'arcsec'\n"
                  "plot 'DATA' using 1:5 with linespoints lt 4 title 'tilt alpha (about x)', 'DATA' using 1:6 with linespoints "
                  "lt 5 title 'tilt beta (about y)'\nunset multiplot\n";
    result.plots.push_back(std::move(plot));
    result.summary = std::to_string(count + 1) + " elevations from 0 to 90 deg";
    checked.appendTo(result.figures);
    if (std::isfinite(largest_decentre)) {
      result.figures.push_back(informativeFigure("largest decentre under the home command",
                                                 formatNumber(largest_decentre, 4) + " um (" + decentre_at + ")"));
      result.figures.push_back(informativeFigure("largest tilt under the home command",
                                                 formatNumber(largest_tilt, 4) + " arcsec (" + tilt_at + ")"));
    }
    return result;
  }
  Json inputs() const override { return {{"step_deg", step_ / kDeg}}; }

 private:
  HexapodConfig config_;
  StaticOptions solver_;
  double step_;
};

}  // namespace

ScenarioKind elevationSweepKind() {
  return {"elevation_sweep",
          "home command from horizon to zenith: decentre, tilt, piston, hinge stress and safety against elevation",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const double step = in.parameters.quantity("step_deg", Range::closed(0.1, 90));
            return std::make_unique<ElevationSweepJob>(in.context.hexapod, in.context.solver, step);
          }};
}

}  // namespace hexbench::sim
