// hinge_sweep: Table 3 errors and lateral stiffness against each hinge stiffness.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/text.h"
#include "common/units.h"
#include "sim/report/progress.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/moves.h"

namespace hexbench::sim {
namespace {

using units::kDeg;
using units::kMm;

class HingeSweepJob : public ScenarioJob {
 public:
  HingeSweepJob(HexapodConfig config, StaticOptions solver, std::vector<double> factors, double translation,
                double rotation)
      : config_(std::move(config)), solver_(solver), factors_(std::move(factors)), translation_(translation),
        rotation_(rotation) {}

  ResultSet run() const override {
    ResultSet result;
    ResultTable t;
    t.name = "hinge_sweep";
    t.title = "Table 3 errors (" + config_.payloadLabel() + ") and lateral stiffness against hinge stiffness";
    const double tol = 1e-6;
    t.columns = {{"stiffness", 0},
                 {"factor", 3, 1e-12},
                 {"max_translation_error_um", 4, tol},
                 {"max_parasitic_rotation_arcsec", 4, tol},
                 {"max_rotation_error_arcsec", 4, tol},
                 {"max_parasitic_translation_um", 4, tol},
                 // Residuals of a tighter re-solve (--update-golden): lateral stiffness 1.1e-6 N/um
                 // (8e-9 relative), the first modes 1.8e-5 Hz (1.8e-7 relative); about ten times that.
                 {"lateral_stiffness_N_per_um", 3, 0.0, 1e-7},
                 {"first_mode_Hz", 3, 1e-6, 2e-6},
                 {"first_mode", 0},
                 {"first_platform_mode_Hz", 3, 1e-6, 2e-6},
                 {"first_platform_mode", 0}};
    // Torsion and shear are assumed values (not in the paper), so they are swept beside the two
    // the paper's FEA gives.
    constexpr int kGroups = 4;
    const char* names[kGroups] = {"bending", "torsion", "axial", "shear"};
    const int coordinates[kGroups][2] = {
        {hinge::kBendX, hinge::kBendY}, {hinge::kTorsion, -1}, {hinge::kAxial, -1}, {hinge::kShearX, hinge::kShearY}};
    std::string data;
    for (int q = 0; q < kGroups; ++q) {
      for (std::size_t f = 0; f < factors_.size(); ++f) {
        const double factor = factors_[f];
        reportProgress(std::size_t(q) * factors_.size() + f, kGroups * factors_.size());
        HexapodConfig c = config_;
        hinge::Vector6d scale = hinge::Vector6d::Ones();
        for (const int index : coordinates[q])
          if (index >= 0) scale[index] = factor;
        // Every hinge, a leg's own too; couplings of a 6x6 hinge scale with it.
        c.changeEveryHinge([&](const hinge::HingeModel& h) {
          hinge::HingeModelParameters p = h.parameters();
          p.stiffness = p.stiffness.scaledPerCoordinate(scale);
          return hinge::HingeModel(p);
        });
        const CompliantModel model(c, ModelOptions{});
        ModelWorkspace workspace(model, solver_);
        double worst[4] = {0, 0, 0, 0};
        std::string status = "ok";
        for (int axis = 0; axis < 6; ++axis) {
          const MoveResult r = solveMove(workspace, axis, axis < 3 ? translation_ : rotation_, true);
          if (!r.converged) {
            status = r.status;
            continue;
          }
          if (axis < 3) {
            worst[0] = std::max(worst[0], r.error_um);
            worst[1] = std::max(worst[1], r.parasitic_arcsec);
          } else {
            worst[2] = std::max(worst[2], r.error_arcsec);
            worst[3] = std::max(worst[3], r.parasitic_um);
          }
        }
        const double lateral = pushStiffness(workspace, 0, 1000.0);
        const FirstModes modes = firstModesAtHome(workspace);
        tally(result, workspace);
        // The largest errors over the six moves exist only when every move converged.
        if (status != "ok") std::fill(std::begin(worst), std::end(worst), std::nan(""));
        if (status == "ok" && !std::isfinite(lateral)) status = "the lateral push did not converge";
        if (status == "ok" && !std::isfinite(modes.frequency)) status = "the home equilibrium for the modes did not converge";
        t.addRow({Cell::of(std::string(names[q])), Cell::of(factor), Cell::of(worst[0]), Cell::of(worst[1]),
                  Cell::of(worst[2]), Cell::of(worst[3]), Cell::of(lateral), Cell::of(modes.frequency),
                  Cell::of(modes.name.empty() ? std::string("-") : modes.name), Cell::of(modes.platform_frequency),
                  Cell::of(modes.platform_name.empty() ? std::string("-") : modes.platform_name)},
                 status);
        char line[160];
        std::snprintf(line, sizeof line, "%.6g %.9g %.9g %.9g\n", factor, lateral, worst[0], worst[2]);
        data += line;
      }
      data += "\n\n";
    }
    t.notes = "Each row scales one hinge stiffness of all twelve hinges by the factor (bending and shear scale both axes); "
              "the Table 3 moves are solved with the passive-spiral correction and the payload at zenith; the lateral "
              "stiffness is a 1000 N push along x at " + config_.posePointName() + ". The first mode and the first "
              "platform mode (one that is not the legs' own) are those at the home command's equilibrium (kind modes).";
    result.tables.push_back(std::move(t));
    Plot plot;
    plot.name = "hinge_sweep";
    plot.title = "Hinge stiffness sweep";
    plot.data = data;
    plot.script = "set logscale x\nset xlabel 'stiffness factor'\nset ylabel 'lateral stiffness (N/um)'\nset grid\n"
                  "plot 'DATA' index 0 using 1:2 with linespoints title 'bending', 'DATA' index 1 using 1:2 with linespoints "
                  "title 'torsion', 'DATA' index 2 using 1:2 with linespoints title 'axial', 'DATA' index 3 using 1:2 with "
                  "linespoints title 'shear'\n";
    result.plots.push_back(std::move(plot));
    result.summary = std::to_string(kGroups * factors_.size()) + " hinge variants";
    return result;
  }
  Json inputs() const override {
    return {{"factors", factors_}, {"translation_mm", translation_ / kMm}, {"rotation_deg", rotation_ / kDeg}};
  }

 private:
  HexapodConfig config_;
  StaticOptions solver_;
  std::vector<double> factors_;
  double translation_, rotation_;
};

}  // namespace

ScenarioKind hingeSweepKind() {
  return {"hinge_sweep",
          "bending, torsion, axial and shear hinge stiffness scaled 0.1x to 10x: Table 3 errors and lateral stiffness",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            YamlMap& parameters = in.parameters;
            const double low = parameters.quantity("lowest_factor", Range::positive(1e3));
            const double high = parameters.quantity("highest_factor", Range::positive(1e3));
            const int points = parameters.integer("points", Range::closed(2, 100));
            const double translation = parameters.quantity("translation_mm", Range::positive(1e3));
            const double rotation = parameters.quantity("rotation_deg", Range::positive(45));
            if (!in.clean()) return nullptr;
            if (!(high > low)) {
              in.problem(parameters, "highest_factor", formatNumber(high),
                         "must be above lowest_factor (" + formatNumber(low) + ")");
              return nullptr;
            }
            std::vector<double> factors;
            for (int k = 0; k < points; ++k) factors.push_back(low * std::pow(high / low, double(k) / (points - 1)));
            return std::make_unique<HingeSweepJob>(in.context.hexapod, in.context.solver, factors, translation, rotation);
          }};
}

}  // namespace hexbench::sim
