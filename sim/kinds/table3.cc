// table3: the paper's Table 3 moves in the compliant model, with and without the passive-spiral
// correction, and compensated for the structure's compliance.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "common/paper.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/limits.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"
#include "sim/report/plot.h"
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
    Solved solved;
    result.tables.push_back(table(Variant::kSpiral, result, &solved));
    for (const Variant v : {Variant::kNoSpiral, Variant::kCompensated}) result.tables.push_back(table(v, result));
    result.tables.push_back(explained(solved, result));
    result.plots.push_back(plot(result.tables.back()));
    int from_home = 0;  // rows within the bounds from the sagged home (column within_from_sagged_home)
    const ResultTable& explained_table = result.tables.back();
    for (std::size_t r = 0; r < explained_table.rows.size(); ++r)
      from_home += explained_table.cell(r, "within_from_sagged_home").text == "yes" ? 1 : 0;
    // Over the moves whose solve converged (a failed one is neither within nor beyond a bound).
    int met = 0, converged = 0;
    const ResultTable& corrected = result.table("table3");
    for (std::size_t r = 0; r < corrected.rows.size(); ++r) {
      if (corrected.status[r].rfind("not converged", 0) == 0) continue;
      ++converged;
      met += corrected.cell(r, "within_paper_bounds").text == "yes" ? 1 : 0;
    }
    result.summary = converged == 0 ? std::string("no move converged (with the passive-spiral correction)")
                                    : std::to_string(met) + " of " + std::to_string(converged) + " converged moves within " +
                                          "the bounds the paper set its hexapod" +
                                          " (with the passive-spiral correction)";
    // What compensation leaves: the largest residual over the compensated moves that converged.
    const ResultTable& compensated = result.table("table3_compensated");
    double worst_um = 0.0, worst_arcsec = 0.0;
    int done = 0;
    for (std::size_t r = 0; r < compensated.rows.size(); ++r) {
      if (compensated.status[r].rfind("not converged", 0) == 0) continue;
      ++done;
      for (int k = 0; k < 6; ++k) {
        const std::string column = std::string("d") + kinematics::kPoseAxisNames[std::size_t(k)] +
                                   std::string(units::poseAxisUnit(k).suffix);
        double& worst = k < 3 ? worst_um : worst_arcsec;
        worst = std::max(worst, std::abs(compensated.cell(r, column).number));
      }
    }
    // Over no converged move there is no largest residual: said so, not printed as 0.
    char line[160];
    if (done == 0)
      std::snprintf(line, sizeof line, "; compensated: none of 12 converged");
    else
      std::snprintf(line, sizeof line, "; compensated: %d of 12 converged, largest residual %.2g um and %.2g arcsec", done,
                    worst_um, worst_arcsec);
    result.summary += line;
    result.summary += "; " + std::to_string(from_home) + " of 12 within the bounds measured from the sagged home";
    return result;
  }

  Json inputs() const override {
    return {{"translation_mm", translation_ / kMm}, {"rotation_deg", rotation_ / kDeg}, {"elevation_deg", elevation_ / kDeg}};
  }

 private:
  // How the moves are commanded: the rigid IK with or without the passive-spiral correction, or
  // compensated for the structure's compliance (sim/model/compensation.h).
  enum class Variant { kSpiral, kNoSpiral, kCompensated };

  // The solves behind the explanation: per load (alone, loaded), the six moves and the home
  // command, and the unloaded hexapod's lateral stiffness along x and y.
  struct Solved {
    std::array<std::array<MoveResult, 6>, 2> moves;
    std::array<MoveResult, 2> home;
    double lateral_x = std::numeric_limits<double>::quiet_NaN(), lateral_y = std::numeric_limits<double>::quiet_NaN();  // N/um
  };

  ResultTable table(Variant variant, ResultSet& result, Solved* solved = nullptr) const {
    const bool corrected = variant != Variant::kNoSpiral;
    ResultTable t;
    t.name = variant == Variant::kSpiral ? "table3" : variant == Variant::kNoSpiral ? "table3_without_spiral_correction"
                                                                                   : "table3_compensated";
    t.title = variant == Variant::kSpiral     ? "Table 3: commanded moves with the passive-spiral correction"
              : variant == Variant::kNoSpiral ? "The same moves commanded without the passive-spiral correction"
                                              : "The same moves compensated for the structure's compliance";
    // Tolerances, about ten times the residual a tighter re-solve measures (--update-golden): the
    // rigid commands' errors move by at most 2e-10 um and 7e-11 arcsec (the last printed digit),
    // so 2e-9. A compensated residual is only known to within the compensation's own tolerance (1
    // nm, 0.001 arcsec) and its low digits follow the Newton path: measured dx 2.4e-5, dy 6.7e-6,
    // dz 1.2e-5 um; dalpha 2.0e-6, dbeta 1.5e-6, dgamma 3.0e-7, error 5.4e-9 arcsec.
    const bool compensated = variant == Variant::kCompensated;
    const auto tol = [&](double compensated_tolerance) { return compensated ? compensated_tolerance : 2e-9; };
    t.columns = {{"move", 0},
                 {"load", 0},
                 {"dx_um", 4, tol(5e-4)},
                 {"dy_um", 4, tol(1e-4)},
                 {"dz_um", 4, tol(2e-4)},
                 {"dalpha_arcsec", 4, tol(5e-5)},
                 {"dbeta_arcsec", 4, tol(2e-5)},
                 {"dgamma_arcsec", 4, tol(5e-6)},
                 {"error_um", 4, tol(5e-4)},
                 {"error_arcsec", 4, tol(1e-7)},
                 {"parasitic_um", 4, tol(2e-4)},
                 {"parasitic_arcsec", 4, tol(5e-6)},
                 {"paper_bound_um", 2},
                 {"paper_bound_arcsec", 2},
                 // Measured 1e-10 (2e-8 compensated).
                 {"min_safety_factor", 3, compensated ? 2e-7 : 1e-9},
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
        for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(nan_unless * r.error[k] / units::poseAxisUnit(k).to_si));
        for (const double v : {r.error_um, r.error_arcsec, nan_unless * r.parasitic_um, nan_unless * r.parasitic_arcsec,
                               bound.um, bound.arcsec, r.min_safety_factor})
          cells.push_back(Cell::of(v));
        cells.push_back(Cell::of(std::string(r.converged ? (meets ? "yes" : "no") : "-")));
        t.addRow(std::move(cells), r.status);
        if (solved != nullptr) solved->moves[loaded ? 1 : 0][std::size_t(axis)] = r;
      }
      if (solved != nullptr) {
        // After the moves, so that the moves' warm starts are those of table3 alone.
        solved->home[loaded ? 1 : 0] = solveMove(workspace, -1, 0.0, true);
        if (!loaded) {
          solved->lateral_x = pushStiffness(workspace, 0, kLateralPush);  // N/um
          solved->lateral_y = pushStiffness(workspace, 1, kLateralPush);  // N/um
        }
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
              "The bounds below are the paper's for its hexapod, for scale. " +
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

  static constexpr double kLateralPush = 1000.0;  // N, within the linear range (lateral_stiffness: 2 kN)

  // Table 3 explained: each bounded quantity split into what the structure's sag at home already
  // is and what the move adds (its error relative to the sagged home pose, to first order: the
  // difference of the two error vectors), with the reason for every row outside a bound; the
  // note gives the sag no geometry can beat with these hinges.
  ResultTable explained(const Solved& solved, ResultSet& result) const {
    ResultTable t;
    t.name = "table3_explained";
    t.title = "Table 3 explained: the sag at home and what each move adds";
    const double tol = 2e-9;  // as table3 (the same solves): residuals up to 2e-10 um, 5e-11 arcsec
    t.columns = {{"move", 0},
                 {"load", 0},
                 {"error_um", 4, tol},
                 {"home_error_um", 4, tol},
                 {"move_error_um", 4, tol},
                 {"parasitic_arcsec", 4, tol},
                 {"home_parasitic_arcsec", 4, tol},
                 {"move_parasitic_arcsec", 4, tol},
                 {"error_arcsec", 4, tol},
                 {"home_error_arcsec", 4, tol},
                 {"move_error_arcsec", 4, tol},
                 {"parasitic_um", 4, tol},
                 {"home_parasitic_um", 4, tol},
                 {"move_parasitic_um", 4, tol},
                 {"paper_bound_um", 2},
                 {"paper_bound_arcsec", 2},
                 {"within_paper_bounds", 0},
                 {"within_from_sagged_home", 0},
                 {"why", 0}};
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const bool loaded : {false, true}) {
      const MoveResult& home = solved.home[loaded ? 1 : 0];
      for (int axis = 0; axis < 6; ++axis) {
        const MoveResult& r = solved.moves[loaded ? 1 : 0][std::size_t(axis)];
        const bool translation = axis < 3;
        const PaperBound bound = paperBound(loaded, translation);
        const std::string move = std::string(kinematics::kPoseAxisNames[std::size_t(axis)]) + " " +
                                 (translation ? formatNumber(translation_ / kMm) + " mm" : formatNumber(rotation_ / kDeg) + " deg");
        const std::string load = loaded ? config_.payloadLabel() : "platform alone";
        std::vector<Cell> cells{Cell::of(move), Cell::of(load)};
        if (!r.converged || !home.converged) {
          for (int k = 0; k < 14; ++k) cells.push_back(Cell::of(k == 12 ? bound.um : k == 13 ? bound.arcsec : nan));
          for (int k = 0; k < 3; ++k) cells.push_back(Cell::of(std::string("-")));
          t.addRow(std::move(cells), !r.converged ? r.status : "not converged (home): " + home.status);
          continue;
        }
        // Along the commanded axis, and the largest of the other kind (rotations for a
        // translation move, translations for a rotation move), each whole, at home and added.
        const kinematics::Vector6d added = r.error - home.error;
        const double along = std::abs(r.error[axis]) / units::poseAxisUnit(axis).to_si, along_home = std::abs(home.error[axis]) / units::poseAxisUnit(axis).to_si,
                     along_added = std::abs(added[axis]) / units::poseAxisUnit(axis).to_si;
        double other = 0, other_home = 0, other_added = 0;
        int other_axis = translation ? 3 : 0, other_home_axis = other_axis;
        for (int k = translation ? 3 : 0; k < (translation ? 6 : 3); ++k) {
          if (std::abs(r.error[k]) / units::poseAxisUnit(k).to_si > other) other = std::abs(r.error[k]) / units::poseAxisUnit(k).to_si, other_axis = k;
          if (std::abs(home.error[k]) / units::poseAxisUnit(k).to_si > other_home)
            other_home = std::abs(home.error[k]) / units::poseAxisUnit(k).to_si, other_home_axis = k;
          other_added = std::max(other_added, std::abs(added[k]) / units::poseAxisUnit(k).to_si);
        }
        const double error_bound = translation ? bound.um : bound.arcsec, other_bound = translation ? bound.arcsec : bound.um;
        const char* error_unit = translation ? "um" : "arcsec";
        const char* other_unit = translation ? "arcsec" : "um";
        const bool meets = along < error_bound && other < other_bound;
        const bool meets_from_home = along_added < error_bound && other_added < other_bound;
        const std::array<double, 6> triple{along, along_home, along_added, other, other_home, other_added};
        for (int k = 0; k < 12; ++k) {
          // Columns: translation-move error (um) and parasitic (arcsec), then rotation-move error
          // (arcsec) and parasitic (um); the other move kind's columns stay empty.
          const bool mine = translation ? k < 6 : k >= 6;
          cells.push_back(Cell::of(mine ? triple[std::size_t(k % 6)] : nan));
        }
        cells.push_back(Cell::of(bound.um));
        cells.push_back(Cell::of(bound.arcsec));
        cells.push_back(Cell::of(std::string(meets ? "yes" : "no")));
        cells.push_back(Cell::of(std::string(meets_from_home ? "yes" : "no")));
        // Why a row is outside a bound: whichever quantity exceeds it, split into the sag at home
        // and what the move adds.
        std::string why;
        const auto explain = [&](const char* what, double whole, double at_home, double by_move, double limit,
                                 const char* unit, int home_axis) {
          if (whole < limit) return;
          if (!why.empty()) why += "; ";
          why += std::string(what) + " " + formatNumber(whole, 3) + " " + unit + " > " + formatNumber(limit, 4) + " " + unit +
                 ": at home the structure already " + (home_axis < 3 ? "sags " : "tilts ") + formatNumber(at_home, 3) + " " +
                 unit + " (" + kinematics::kPoseAxisNames[std::size_t(home_axis)] + ", under " +
                 (loaded ? "the payload and its own weight" : "its own weight") + "), the move adds " + formatNumber(by_move, 3) +
                 " " + unit + (by_move < limit ? ", within the bound" : ", itself beyond the bound");
        };
        explain("error", along, along_home, along_added, error_bound, error_unit, axis);
        explain(translation ? "parasitic rotation" : "parasitic translation", other, other_home, other_added, other_bound,
                other_unit, other_home_axis);
        (void)other_axis;
        cells.push_back(Cell::of(why));
        t.addRow(std::move(cells));
      }
    }
    t.notes = sagFloorNote(solved);
    (void)result;
    return t;
  }

  // Table 3 as bars against the paper's bounds: one panel per unit (um, arcsec) and load, each
  // move's bounded quantity in it (the error along a commanded axis of that unit, the parasitic
  // of that unit for the others), the sag at home drawn inside each bar, the bound as a dash.
  Plot plot(const ResultTable& t) const {
    Plot p;
    p.name = "table3";
    p.title = "Table 3 with the passive-spiral correction: each move's error and parasitic against the paper's bounds";
    p.width = 1300;
    p.height = 950;
    const auto column = [&](const std::string& name) { return t.columnIndex(name); };
    // Blocks: um alone, um loaded, arcsec alone, arcsec loaded.
    for (const bool micrometres : {true, false}) {
      for (const bool loaded : {false, true}) {
        for (int axis = 0; axis < 6; ++axis) {
          const std::vector<Cell>& row = t.rows[std::size_t((loaded ? 6 : 0) + axis)];
          const bool translation = axis < 3;
          const bool error = translation == micrometres;  // the error is in this panel's unit
          const std::string unit = micrometres ? "_um" : "_arcsec";
          const double whole = row[column((error ? "error" : "parasitic") + unit)].number;
          const double home = row[column((error ? "home_error" : "home_parasitic") + unit)].number;
          const double bound = row[column(micrometres ? "paper_bound_um" : "paper_bound_arcsec")].number;
          char line[200];
          std::snprintf(line, sizeof line, "%d \"%s %s\" %.9g %.9g %.9g %d\n", axis,
                        kinematics::kPoseAxisNames[std::size_t(axis)], error ? "error" : "parasitic", whole,
                        std::min(home, whole), bound, whole < bound ? 1 : 0);
          p.data += line;
        }
        p.data += "\n\n";
      }
    }
    std::string s = "set multiplot layout 2,2 title TITLE\nset grid ytics\nset style fill solid 0.85 border -1\n"
                    "set boxwidth 0.6\nset xrange [-0.6:5.6]\nset yrange [0:*]\nset offsets 0, 0, graph 0.12, 0\n"
                    "set key below horizontal font ',9'\n"
                    "set xtics rotate by -30 font ',9'\n";
    const char* loads[2] = {"platform alone", "with the payload"};
    for (int panel = 0; panel < 4; ++panel) {
      const bool micrometres = panel < 2;
      const std::string b = "'DATA' index " + std::to_string(panel);
      s += std::string("set title '") + (micrometres ? "translations (um)" : "rotations (arcsec)") + ", " + loads[panel % 2] +
           "'\nset ylabel '" + (micrometres ? "um" : "arcsec") + "'\nplot " + b +
           " using 1:($6 == 1 ? $3 : 1/0):xtic(2) with boxes lc " + gnuplotColour(kPlotColours[0]) + " title 'within the bound', " + b +
           " using 1:($6 == 0 ? $3 : 1/0):xtic(2) with boxes lc " + gnuplotColour(kPlotColours[3]) + " title 'outside the bound', " + b +
           " using 1:4 with boxes lc " + gnuplotColour(kPlotDarkGrey) + " fs transparent pattern 4 title 'of which: sag at home', " + b +
           " using 1:5:(0.4) with xerrorbars lc rgb 'black' lw 2 pt 0 title 'paper bound'\n";
    }
    p.script = s + "unset multiplot\n";
    return p;
  }

  // The sag no geometry can beat (docs/physics.md, "What the paper's figures imply"): the translational
  // block of K = J^T diag(k) J has trace sum(k_i) whatever the layout, and the lateral stiffness
  // with the platform free to rotate is at most the block's, so K_z <= sum(k_i) - K_x - K_y and
  // a vertical load F sags at least F / (sum(k_i) - K_x - K_y). Each leg's k_i: its two hinges'
  // axial stiffness and its actuator in series, and the screw-torsion coupling, which adds
  // (lead/2 pi)^2 (1/k_t,base + 1/k_t,platform) to its compliance (the passive spiral, eq. 13).
  std::string sagFloorNote(const Solved& solved) const {
    double sum_k = 0.0;
    for (int i = 0; i < kinematics::kNumLegs; ++i) {
      const double lead = config_.legActuator(i).screw_lead / (2.0 * units::kPi);
      const auto& base = config_.baseHinge(i).parameters().stiffness;
      const auto& platform = config_.platformHinge(i).parameters().stiffness;
      const double compliance = 1.0 / base(hinge::kAxial, hinge::kAxial) + 1.0 / platform(hinge::kAxial, hinge::kAxial) +
                                1.0 / config_.legActuatorStiffness(i) +
                                lead * lead * (1.0 / base(hinge::kTorsion, hinge::kTorsion) + 1.0 / platform(hinge::kTorsion, hinge::kTorsion));
      sum_k += 1.0 / compliance;
    }
    const double load = config_.payload.mass * 9.80665 * std::sin(elevation_);
    const auto floor = [&](double lateral_sum) { return load / (sum_k - lateral_sum) / units::kUm; };
    const MoveResult& alone = solved.home[0];
    const MoveResult& loaded = solved.home[1];
    std::string note = "Each bounded quantity is split into the structure's sag at home (its weight, and the payload's) and "
                       "what the move adds: the move's error relative to the sagged home pose (the difference of the two "
                       "error vectors, to first order). The bounds apply to the whole, as the paper's do. ";
    note += "The sag no layout can beat with these legs acting along their axes: the translational block of their K "
            "has trace sum(k_leg) = " + formatNumber(sum_k / units::kNPerUm, 4) +
            " N/um for any layout (each leg its two hinges and actuator in series, plus the screw-torsion coupling "
            "(lead/2 pi)^2 (1/k_t,base + 1/k_t,platform)), so K_z <= sum(k_leg) - K_x - K_y. The hinges' bending and "
            "shear stiffness, which this leaves out, add a little to K_x and K_y (hinge_sweep: bending from 300 to "
            "30000 N m/rad moves the lateral stiffness by 0.4 %), so the floor holds to about that. ";
    if (std::isfinite(solved.lateral_x) && std::isfinite(solved.lateral_y))
      note += "With this model's lateral stiffness (" + formatNumber(solved.lateral_x, 5) + " / " + formatNumber(solved.lateral_y, 5) +
              " N/um) the " + config_.payloadLabel() + " sags at least " +
              formatNumber(floor((solved.lateral_x + solved.lateral_y) * units::kNPerUm), 4) + " um";
    // The paper's own figures, whichever hexapod this is: its lateral stiffness forbids its sag bound.
    note += "; with the paper's " + std::string(paper::kSimulatedLateralStiffness.printed) + " N/um, at least " +
              formatNumber(floor(2.0 * paper::kSimulatedLateralStiffness.value * units::kNPerUm), 4) + " um, against the paper's < " +
              paper::kTranslationMoveErrorLoaded.printed + " um, which its lateral stiffness and hinge stiffness "
              "therefore do not allow (but for the little the hinges' bending and shear add)";
    if (alone.converged && loaded.converged) {
      const double sag_payload = std::abs(loaded.error[2] - alone.error[2]) / units::kUm;
      note += ". This model's payload sag at home: " + formatNumber(sag_payload, 4) + " um (the loaded home minus the unloaded)";
      // The platform's mass is assumed: at what mass would the unloaded rotation moves' 1.3 um
      // parasitic-translation bound hold? The sag is linear in the load: the payload's sag per kg.
      const double per_kg = sag_payload / config_.payload.mass;
      const double own = std::abs(alone.error[2]) / units::kUm;
      const double limit = paper::kRotationMoveParasitic.value;
      if (own >= limit && per_kg > 0.0)
        note += ". The structure's own sag (" + formatNumber(own, 3) + " um, platform " + formatNumber(config_.platform.mass, 4) +
                " kg with its legs) alone exceeds the " + paper::kRotationMoveParasitic.printed +
                " um parasitic-translation bound of the unloaded rotation moves; at the payload's sag per kg it would hold with "
                "a platform of at most " + formatNumber(std::max(0.0, config_.platform.mass - (own - limit) / per_kg), 3) +
                " kg (the platform mass is an assumption)";
    }
    return note + ".";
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
            const double translation = in.parameters.quantity("translation_mm", kMoveRange_mm);
            const double rotation = in.parameters.quantity("rotation_deg", kTiltRange_deg);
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
