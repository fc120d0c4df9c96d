// table3: the paper's Table 3 moves in the compliant model, with and without the passive-spiral
// correction, and compensated for the structure's compliance.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/paper.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/limits.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/moves.h"
#include "sim/model/compensation.h"
#include "sim/kinds/pose_input.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using units::kDeg;
using units::kMm;

class Table3Job : public ScenarioJob {
 public:
  Table3Job(HexapodConfig config, StaticOptions solver, double translation, double rotation, double elevation)
      : config_(std::move(config)), solver_(solver), translation_(translation), rotation_(rotation),
        elevation_(elevation) {}

  ResultSet run() const override {
    ResultSet result;
    for (const Variant v : {Variant::kSpiral, Variant::kNoSpiral, Variant::kCompensated})
      result.tables.push_back(table(v, result));
    // Over the moves whose solve converged (a failed one is neither within nor beyond a bound).
    int met = 0, converged = 0;
    const ResultTable& corrected = result.tables[0];
    for (std::size_t r = 0; r < corrected.rows.size(); ++r) {
      if (corrected.status[r].rfind("not converged", 0) == 0) continue;
      ++converged;
      met += corrected.rows[r].back().text == "yes" ? 1 : 0;
    }
    result.summary = converged == 0 ? std::string("no move converged (with the passive-spiral correction)")
                                    : std::to_string(met) + " of " + std::to_string(converged) + " converged moves within " +
                                          (config_.isDefaultHexapod() ? "the paper's bounds" : "the bounds the paper set its hexapod") +
                                          " (with the passive-spiral correction)";
    // What compensation leaves: the largest residual over the compensated moves that converged.
    const ResultTable& compensated = result.tables[2];
    double worst_um = 0.0, worst_arcsec = 0.0;
    int done = 0;
    for (std::size_t r = 0; r < compensated.rows.size(); ++r) {
      if (compensated.status[r].rfind("not converged", 0) == 0) continue;
      ++done;
      for (int k = 0; k < 6; ++k) (k < 3 ? worst_um : worst_arcsec) =
          std::max(k < 3 ? worst_um : worst_arcsec, std::abs(compensated.rows[r][std::size_t(2 + k)].number));
    }
    char line[160];
    std::snprintf(line, sizeof line, "; compensated: %d of 12 converged, largest residual %.2g um and %.2g arcsec", done,
                  worst_um, worst_arcsec);
    result.summary += line;
    return result;
  }

  Json inputs() const override {
    return {{"translation_mm", translation_ / kMm}, {"rotation_deg", rotation_ / kDeg}, {"elevation_deg", elevation_ / kDeg}};
  }

 private:
  // How the moves are commanded: the rigid IK with or without the passive-spiral correction, or
  // compensated for the structure's compliance (sim/model/compensation.h).
  enum class Variant { kSpiral, kNoSpiral, kCompensated };

  ResultTable table(Variant variant, ResultSet& result) const {
    const bool corrected = variant != Variant::kNoSpiral;
    ResultTable t;
    t.name = variant == Variant::kSpiral ? "table3" : variant == Variant::kNoSpiral ? "table3_without_spiral_correction"
                                                                                   : "table3_compensated";
    t.title = variant == Variant::kSpiral     ? "Table 3: commanded moves with the passive-spiral correction"
              : variant == Variant::kNoSpiral ? "The same moves commanded without the passive-spiral correction"
                                              : "The same moves compensated for the structure's compliance";
    // Deterministic to the solver's tolerance (1e-12 m and rad): 1e-6 µm and arcsec, far above it.
    // A compensated residual is only known to be within the compensation's tolerance (1 nm and
    // 0.001 arcsec): its digits below that depend on the Newton path.
    const double tol = variant == Variant::kCompensated ? 1e-3 : 1e-6;
    t.columns = {{"move", 0},
                 {"load", 0},
                 {"dx_um", 4, tol},
                 {"dy_um", 4, tol},
                 {"dz_um", 4, tol},
                 {"dalpha_arcsec", 4, tol},
                 {"dbeta_arcsec", 4, tol},
                 {"dgamma_arcsec", 4, tol},
                 {"error_um", 4, tol},
                 {"error_arcsec", 4, tol},
                 {"parasitic_um", 4, tol},
                 {"parasitic_arcsec", 4, tol},
                 {"paper_bound_um", 2},
                 {"paper_bound_arcsec", 2},
                 {"min_safety_factor", 3, 1e-6},
                 {"within_paper_bounds", 0}};
    for (const bool loaded : {false, true}) {
      ModelOptions options;
      options.payload = loaded;
      options.elevation = elevation_;
      const CompliantModel model(config_, options);
      ModelWorkspace workspace(model, solver_);
      for (int axis = 0; axis < 6; ++axis) {
        const bool translation = axis < 3;
        MoveResult r;
        if (variant == Variant::kCompensated) {
          kinematics::Pose desired = model.geometry().homePose();
          desired[axis] += translation ? translation_ : rotation_;
          const CompensatedCommand c = compensate(workspace, desired);
          r = summarize(c.solution, desired, axis);
          if (!c.converged) {
            r = MoveResult{};
            r.status = "not converged (compensation): " + c.message;
          }
        } else {
          r = solveMove(workspace, axis, translation ? translation_ : rotation_, corrected);
        }
        const std::string move = std::string(kinematics::kPoseAxisNames[std::size_t(axis)]) + " " +
                                 (translation ? formatNumber(translation_ / kMm) + " mm" : formatNumber(rotation_ / kDeg) + " deg");
        const std::string load = loaded ? config_.payloadLabel() : "platform alone";
        const PaperBound bound = paperBound(loaded, translation);
        const bool meets = r.converged && (translation ? (r.error_um < bound.um && r.parasitic_arcsec < bound.arcsec)
                                                       : (r.parasitic_um < bound.um && r.error_arcsec < bound.arcsec));
        const double nan_unless = r.converged ? 1.0 : std::numeric_limits<double>::quiet_NaN();
        std::vector<Cell> cells{Cell::of(move), Cell::of(load)};
        for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(nan_unless * r.error[k] / reportUnit(k)));
        for (const double v : {r.error_um, r.error_arcsec, nan_unless * r.parasitic_um, nan_unless * r.parasitic_arcsec,
                               bound.um, bound.arcsec, r.min_safety_factor})
          cells.push_back(Cell::of(v));
        cells.push_back(Cell::of(std::string(r.converged ? (meets ? "yes" : "no") : "-")));
        t.addRow(std::move(cells), r.status);
      }
      tally(result, workspace);
    }
    const std::string commanded =
        variant == Variant::kSpiral     ? "motor angles from the rigid inverse kinematics with the passive-spiral correction (eqs. 6-13)."
        : variant == Variant::kNoSpiral ? "motor angles from the rigid inverse kinematics WITHOUT the passive-spiral correction."
                                        : "motor angles compensated for the compliant structure at the same elevation and load "
                                          "(Newton on the screw angles until the equilibrium is the desired pose to 1 nm and "
                                          "0.001 arcsec): what remains of the errors above once the model is used to command.";
    t.notes = std::string("Output minus desired pose at static equilibrium under gravity (elevation ") +
              formatNumber(elevation_ / kDeg) + " deg), " + commanded +
              " dx, dy, dz are in B; dalpha, dbeta, dgamma are the rotation vector log(R R_desired^T) about B's fixed "
              "axes (the error rotation itself, not a difference of angle triples). error is along the "
              "commanded axis; parasitic is the largest of the other translations or rotations. " +
              (config_.isDefaultHexapod() ? std::string("")
                                          : std::string("This is not the paper's hexapod: its bounds below are the paper's "
                                                        "hexapod's, for scale. ")) +
              "The paper's Table 3 values are not available; its bounds (section " + paper::kTranslationMoveError.section + ") are: " +
              paper::kTable3Translation.printed + " mm moves, error < " + paper::kTranslationMoveError.printed +
              " um and parasitic rotation < " + paper::kTranslationMoveParasitic.printed + " arcsec without load, < " +
              paper::kTranslationMoveErrorLoaded.printed + " um and < " + paper::kTranslationMoveParasiticLoaded.printed +
              " arcsec with 1.2 t; " + paper::kTable3Rotation.printed + " deg moves, error < " +
              paper::kRotationMoveError.printed + " arcsec and parasitic translation < " +
              paper::kRotationMoveParasitic.printed + " um without load, < " + paper::kRotationMoveErrorLoaded.printed +
              " arcsec and < " + paper::kRotationMoveParasiticLoaded.printed +
              " um with 1.2 t. The z errors include the sag of the structure under its weight, as the paper's do.";
    return t;
  }

  HexapodConfig config_;
  StaticOptions solver_;
  double translation_, rotation_, elevation_;
};

}  // namespace

ScenarioKind table3Kind() {
  return {"table3",
          "the paper's Table 3: 6 mm and 0.6 deg moves on each axis, with and without payload, solved in the compliant "
          "model, with and without the passive-spiral correction",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const double translation = in.parameters.quantity("translation_mm", Range::positive(1e3));
            const double rotation = in.parameters.quantity("rotation_deg", Range::positive(45));
            const double elevation =
                in.parameters.optionalQuantity("elevation_deg", Range::closed(0, 90)).value_or(90 * kDeg);
            if (!in.clean()) return nullptr;
            const kinematics::HexapodGeometry geometry = in.context.hexapod.geometry();
            for (int axis = 0; axis < 6; ++axis) {
              Pose pose = geometry.homePose();
              pose[axis] += axis < 3 ? translation : rotation;
              const kinematics::LimitReport limits = kinematics::checkLimits(geometry, pose);
              if (!limits.withinLimits()) {
                in.problem(in.parameters, "", "",
                           std::string("the ") + kinematics::kPoseAxisNames[std::size_t(axis)] +
                               " move is outside the hexapod's limits: " + limits.violations[0].describe());
                return nullptr;
              }
            }
            return std::make_unique<Table3Job>(in.context.hexapod, in.context.solver, translation, rotation, elevation);
          }};
}

}  // namespace hexbench::sim
