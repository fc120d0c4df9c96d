// moves: any set of commanded poses in the compliant model, at each load case and elevation,
// commanded with the rigid IK (with and without the passive-spiral correction) and compensated
// for the structure's compliance; the reached pose, the error split into the sag at home and
// what the move adds, and the verdict against the hexapod's requirements. table3 is its preset:
// the paper's six single-axis moves, the same code path.
//
// Tests: tests/sim/kinds/table3_test.cc, moves_test.cc and the golden_regression test.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "common/sha256.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/limits.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/pose_input.h"
#include "sim/kinds/table3_moves.h"
#include "sim/model/compensation.h"
#include "sim/report/plot.h"
#include "sim/report/record.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using kinematics::Vector6d;
using units::kDeg;
using units::kMm;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The most moves one scenario commands: each is a few solves per load, elevation and command.
constexpr std::size_t kMaxMoves = 10000;

struct Move {
  std::string label;
  Vector6d offset = Vector6d::Zero();  // the commanded displacement from home, SI
};

// What one scenario of the kind asks for.
struct MovesPlan {
  std::string prefix = "moves";  // table and plot names: "moves", or "table3" for the preset
  std::vector<Move> moves;
  std::vector<bool> loads{false, true};
  std::vector<double> elevations{90 * kDeg};
  bool rigid = true, without_spiral = true, compensated = true;
  bool trajectory = false;  // the moves are a sequence: plotted along it
  Json inputs;
};

// How the moves are commanded: the rigid IK with or without the passive-spiral correction, or
// compensated for the structure's compliance (sim/model/compensation.h).
enum class Variant { kSpiral, kNoSpiral, kCompensated };

// A move's four Table 3 figures from an error vector (report units): along the commanded
// translations and rotations, and the parasitic of the kind the other kind's command bounds
// (rotations of a move commanding translations, translations of one commanding rotations); NaN
// for a figure no command gives.
struct Figures {
  double error_um = kNaN, parasitic_arcsec = kNaN, error_arcsec = kNaN, parasitic_um = kNaN;
};
Figures figuresOf(const Vector6d& error, const Vector6d& commanded) {
  Figures f;
  const auto largest = [&](int first, bool along) {
    double w = kNaN;
    for (int k = first; k < first + 3; ++k)
      if ((commanded[k] != 0.0) == along) {
        const double v = std::abs(error[k]) / units::poseAxisUnit(k).to_si;
        w = std::isnan(w) ? v : std::max(w, v);
      }
    return w;
  };
  const bool translations = commanded.head<3>().cwiseAbs().maxCoeff() > 0.0;
  const bool rotations = commanded.tail<3>().cwiseAbs().maxCoeff() > 0.0;
  if (translations) f.error_um = largest(0, true), f.parasitic_arcsec = largest(3, false);
  if (rotations) f.error_arcsec = largest(3, true), f.parasitic_um = largest(0, false);
  return f;
}

class MovesJob : public ScenarioJob {
 public:
  MovesJob(HexapodConfig config, StaticOptions solver, MovesPlan plan)
      : config_(std::move(config)), solver_(solver), plan_(std::move(plan)) {}

  ResultSet run() const override {
    ResultSet result;
    Solved solved;
    // Each table's part of the summary (and the plot) is read from its cells as it is made; then a
    // long table is kept as CSV lines, so that a pose table of ten thousand long-named moves is
    // never held as cells in more than one table at a time.
    const auto keep = [&](ResultTable t) {
      if (t.rowCount() > kRecordRowLimit) t.keepAsCsv();
      result.tables.push_back(std::move(t));
    };
    std::string moves_summary, compensated_summary, explained_summary;
    const std::vector<Variant> variants = chosenVariants();
    for (const Variant v : variants) {
      ResultTable t = table(v, result, v == Variant::kSpiral ? &solved : nullptr);
      if (v == Variant::kCompensated) compensated_summary = compensatedSummary(t);
      else if (v == variants.front()) moves_summary = movesSummary(t);
      keep(std::move(t));
    }
    if (plan_.rigid) {
      ResultTable t = explained(solved);
      result.plots.push_back(plot(t));
      explained_summary = explainedSummary(t);
      keep(std::move(t));
    }
    // The hinges' design case, the same for every move: their safety factor at the stop.
    std::string safety_summary;
    if (const Requirement* safety = config_.requirements.find(Quantity::kHingeSafetyFactor, LoadCase::kWithPayload)) {
      const double at_stop = safetyFactorAtStop(config_);
      if (!safety->met(at_stop))
        safety_summary = "the hinges' safety factor at the stop, " + formatNumber(at_stop, 3) + ", is below the requirement of " +
                         formatNumber(safety->reported(), 3);
    }
    for (const std::string* part : {&moves_summary, &compensated_summary, &safety_summary, &explained_summary})
      if (!part->empty()) result.summary += (result.summary.empty() ? "" : "; ") + *part;
    return result;
  }

  Json inputs() const override { return plan_.inputs; }

 private:
  // The solves behind the explanation, per elevation and load (in the order of the rows): each
  // move and the home command; and the unloaded hexapod's lateral stiffness along x and y at the
  // first elevation.
  struct Solved {
    std::vector<std::vector<MoveResult>> moves;  // [case][move]
    std::vector<MoveResult> home;                // [case]
    double lateral_x = kNaN, lateral_y = kNaN;   // N/um
  };

  std::vector<Variant> chosenVariants() const {
    std::vector<Variant> v;
    if (plan_.rigid) v.push_back(Variant::kSpiral);
    if (plan_.without_spiral) v.push_back(Variant::kNoSpiral);
    if (plan_.compensated) v.push_back(Variant::kCompensated);
    return v;
  }

  std::string tableName(Variant v) const {
    return plan_.prefix + (v == Variant::kSpiral ? "" : v == Variant::kNoSpiral ? "_without_spiral_correction" : "_compensated");
  }
  bool severalElevations() const { return plan_.elevations.size() > 1; }
  std::string loadName(bool loaded) const { return loaded ? config_.payloadLabel() : "platform alone"; }

  // The first cells of a row: the move, the elevation when there are several, the load.
  std::vector<Cell> rowStart(const Move& m, double elevation, bool loaded) const {
    std::vector<Cell> cells{Cell::of(m.label)};
    if (severalElevations()) cells.push_back(Cell::of(elevation / kDeg));
    cells.push_back(Cell::of(loadName(loaded)));
    return cells;
  }
  std::vector<Column> startColumns() const {
    std::vector<Column> c{{"move", 0}};
    if (severalElevations()) c.push_back({"elevation_deg", 3});
    c.push_back({"load", 0});
    return c;
  }

  ResultTable table(Variant variant, ResultSet& result, Solved* solved) const {
    const bool corrected = variant != Variant::kNoSpiral;
    const bool table3 = plan_.prefix == "table3";
    ResultTable t;
    t.name = tableName(variant);
    const std::string what = table3 ? "Table 3: commanded moves" : "Commanded moves";
    t.title = variant == Variant::kSpiral     ? what + " with the passive-spiral correction"
              : variant == Variant::kNoSpiral ? "The same moves commanded without the passive-spiral correction"
                                              : "The same moves compensated for the structure's compliance";
    // Tolerances, about ten times the residual a tighter re-solve measures (--update-golden) over
    // the default suite's table3 and moves: the rigid commands' errors move by at most 2e-10 um and
    // 7e-11 arcsec (the last printed digit), so 2e-9; their safety factors by 7e-10. A compensated
    // residual is only known to within the compensation's own tolerance (1 nm, 0.001 arcsec) and
    // its low digits follow the Newton path: measured dx 2.4e-5, dy 6.7e-6, dz 4.1e-5 um; dalpha
    // 2.0e-6, dbeta 5.8e-6, dgamma 2.4e-6, error 1.6e-6 arcsec; safety factor 2.2e-7.
    const bool compensated = variant == Variant::kCompensated;
    const auto tol = [&](double compensated_tolerance) { return compensated ? compensated_tolerance : 2e-9; };
    t.columns = startColumns();
    const std::vector<Column> rest = {{"dx_um", 4, tol(5e-4)},
                                      {"dy_um", 4, tol(1e-4)},
                                      {"dz_um", 4, tol(5e-4)},
                                      {"dalpha_arcsec", 4, tol(5e-5)},
                                      {"dbeta_arcsec", 4, tol(5e-5)},
                                      {"dgamma_arcsec", 4, tol(2e-5)},
                                      {"error_um", 4, tol(5e-4)},
                                      {"error_arcsec", 4, tol(2e-5)},
                                      {"parasitic_um", 4, tol(5e-4)},
                                      {"parasitic_arcsec", 4, tol(2e-5)},
                                      {"required_um", 2},
                                      {"required_arcsec", 2},
                                      {"min_safety_factor_at_pose", 3, compensated ? 2e-6 : 1e-8},
                                      {"safety_factor_at_stop", 3, 1e-12, 1e-12},
                                      {"required_min_safety_factor", 2},
                                      {"meets_requirements", 0}};
    t.columns.insert(t.columns.end(), rest.begin(), rest.end());
    t.worst_by = "error_um";
    const double safety_at_stop = safetyFactorAtStop(config_);
    // The key figures: each requirement's worst move, of the commands the telescope would use
    // (the rigid IK with the spiral correction, and compensated); the uncorrected commands are
    // the paper's comparison and give none.
    const bool figures = variant != Variant::kNoSpiral;
    RequirementTally checked(compensated ? "compensated commands" : "rigid commands", "moves");
    std::array<double, 2> worst_um{kNaN, kNaN}, worst_arcsec{kNaN, kNaN};
    for (const double elevation : plan_.elevations) {
      for (const bool loaded : plan_.loads) {
        ModelOptions options;
        options.payload = loaded;
        options.elevation = elevation;
        const CompliantModel model(config_, options);
        ModelWorkspace workspace(model, solver_);
        const LoadCase load = loadCaseOf(loaded);
        std::vector<MoveResult> solved_moves;
        for (const Move& m : plan_.moves) {
          const Pose desired = model.geometry().homePose() + m.offset;
          MoveResult r;
          if (compensated) {
            const CompensatedCommand c = compensate(workspace, desired);
            r = summarize(c.solution, desired, m.offset);
            if (!c.converged) {
              r = MoveResult{};
              r.status = "not converged (compensation): " + c.message;
            }
          } else {
            r = summarize(workspace.solve(model.motorAngles(desired, corrected), desired), desired, m.offset);
          }
          const AxisBounds bound = moveBounds(config_.requirements, load, m.offset);
          MoveVerdict verdict = checkMove(config_.requirements, load, m.offset, r.error, r.min_safety_factor);
          if (compensated) checkCompensated(config_.requirements, load, r.error, verdict);
          const Requirement* safety = config_.requirements.find(Quantity::kHingeSafetyFactor, load);
          const double nan_unless = r.converged ? 1.0 : kNaN;
          std::vector<Cell> cells = rowStart(m, elevation, loaded);
          for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(nan_unless * r.error[k] / units::poseAxisUnit(k).to_si));
          for (const double v : {r.error_um, r.error_arcsec, nan_unless * r.parasitic_um, nan_unless * r.parasitic_arcsec,
                                 bound.um, bound.arcsec, r.min_safety_factor, safety_at_stop,
                                 safety != nullptr ? safety->reported() : kNaN})
            cells.push_back(Cell::of(v));
          cells.push_back(Cell::of(std::string(!r.converged ? "-" : verdict.text())));
          t.addRow(std::move(cells), r.status);
          if (figures && !r.converged) {
            // Every requirement the move would have been checked on, counted as not computed.
            MoveVerdict none = checkMove(config_.requirements, load, m.offset, Vector6d::Constant(kNaN), kNaN);
            if (compensated) checkCompensated(config_.requirements, load, Vector6d::Constant(kNaN), none);
            checked.add(none, m.label, load);
          }
          if (figures && r.converged) {
            const std::string where = m.label + (severalElevations() ? " at " + formatNumber(elevation / kDeg) + " deg" : "");
            checked.add(verdict, where, load);
            const std::size_t l = loaded ? 1 : 0;
            if (std::isfinite(r.error_um) && !(r.error_um <= worst_um[l])) worst_um[l] = r.error_um;
            if (std::isfinite(r.error_arcsec) && !(r.error_arcsec <= worst_arcsec[l])) worst_arcsec[l] = r.error_arcsec;
          }
          solved_moves.push_back(r);
        }
        if (solved != nullptr) {
          solved->moves.push_back(std::move(solved_moves));
          // After the moves, so that the moves' warm starts are those of the moves alone.
          solved->home.push_back(solveMove(workspace, -1, 0.0, true));
          if (!loaded && elevation == plan_.elevations.front()) {
            solved->lateral_x = pushStiffness(workspace, 0, kLateralPush);  // N/um
            solved->lateral_y = pushStiffness(workspace, 1, kLateralPush);  // N/um
          }
        }
        tally(result, workspace);
      }
    }
    const std::string commanded =
        variant == Variant::kSpiral     ? "motor angles from the rigid inverse kinematics with the passive-spiral correction (eqs. 6-13)."
        : variant == Variant::kNoSpiral ? "motor angles from the rigid inverse kinematics WITHOUT the passive-spiral correction."
                                        : "motor angles compensated for the compliant structure at the same elevation and load "
                                          "(Newton on the screw angles until the equilibrium is the desired pose to 1 nm and "
                                          "0.001 arcsec): what remains of the errors above once the model is used to command.";
    if (figures) {
      checked.appendTo(result.figures);
      // Without requirements, the largest errors, marked as bounded by none.
      for (const bool loaded : plan_.loads) {
        if (!config_.requirements.empty()) break;
        const std::size_t l = loaded ? 1 : 0;
        const std::string how = std::string(", ") + (loaded ? "with the payload" : "platform alone") + ", " +
                                (compensated ? "compensated commands" : "rigid commands");
        if (std::isfinite(worst_um[l])) result.figures.push_back(checkedFigure("largest translation error" + how, worst_um[l], "um", nullptr));
        if (std::isfinite(worst_arcsec[l]))
          result.figures.push_back(checkedFigure("largest rotation error" + how, worst_arcsec[l], "arcsec", nullptr));
      }
      if (!compensated) {
        const Requirement* safety = config_.requirements.find(Quantity::kHingeSafetyFactor, LoadCase::kWithPayload);
        result.figures.push_back(checkedFigure("hinge safety factor at the stop (the design case)", safety_at_stop, "", safety, 3));
      }
    }
    std::string elevations;
    for (const double e : plan_.elevations) elevations += (elevations.empty() ? "" : ", ") + formatNumber(e / kDeg);
    t.notes = std::string("Output minus desired pose at static equilibrium under gravity (elevation ") + elevations +
              " deg), " + commanded +
              " dx, dy, dz are in B; dalpha, dbeta, dgamma are the rotation vector log(R R_desired^T) about B's fixed "
              "axes (the error rotation itself, not a difference of angle triples). error is the largest along the "
              "commanded axes (um for translations, arcsec for rotations); parasitic the largest of the axes not "
              "commanded. required_um and required_arcsec are the requirements on the figures the plot shows (the "
              "tightest over the commanded axes); meets_requirements checks every requirement that applies to the move "
              "(along each commanded axis its error requirement; the rotations a translation move does not command "
              "against its parasitic-rotation requirement, the translations a rotation move does not command against its "
              "parasitic-translation requirement; the smallest hinge safety factor at the pose against the safety "
              "requirement; a compensated move's every component against what compensation may leave). "
              "min_safety_factor_at_pose is the smallest over the twelve hinges at the commanded pose "
              "(eq. 2); safety_factor_at_stop the smallest with each hinge bent to its stop, the design case (the same on "
              "every row: it depends on the hinges alone; the summary says when it is below the requirement, which "
              "meets_requirements, a verdict on the move, leaves out). " +
              requirementsSentence(config_.requirements, {Quantity::kTranslationError, Quantity::kParasiticRotation,
                                                          Quantity::kRotationError, Quantity::kParasiticTranslation,
                                                          Quantity::kHingeSafetyFactor, Quantity::kCompensatedTranslation,
                                                          Quantity::kCompensatedRotation}) +
              " The z errors include the sag of the structure under its weight.";
    return t;
  }

  static constexpr double kLateralPush = 1000.0;  // N, within the linear range (lateral_stiffness: 2 kN)

  // Each move's bounded figures split into what the structure's sag at home already is and what
  // the move adds (its error relative to the sagged home pose, to first order: the difference of
  // the two error vectors), with the reason for every row outside a requirement; the note gives
  // the sag no geometry can beat with these hinges.
  ResultTable explained(const Solved& solved) const {
    ResultTable t;
    t.name = plan_.prefix + "_explained";
    t.title = plan_.prefix == "table3" ? "Table 3 explained: the sag at home and what each move adds"
                                       : "The moves explained: the sag at home and what each move adds";
    const double tol = 2e-9;  // as the moves (the same solves): residuals up to 2e-10 um, 5e-11 arcsec
    t.columns = startColumns();
    const std::vector<Column> rest = {{"error_um", 4, tol},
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
                                      {"required_um", 2},
                                      {"required_arcsec", 2},
                                      {"meets_requirements", 0},
                                      {"meets_from_sagged_home", 0},
                                      {"why", 0}};
    t.columns.insert(t.columns.end(), rest.begin(), rest.end());
    std::size_t index = 0;
    for (const double elevation : plan_.elevations) {
      for (const bool loaded : plan_.loads) {
        const MoveResult& home = solved.home[index];
        const LoadCase load = loadCaseOf(loaded);
        for (std::size_t i = 0; i < plan_.moves.size(); ++i) {
          const Move& m = plan_.moves[i];
          const MoveResult& r = solved.moves[index][i];
          const AxisBounds bound = moveBounds(config_.requirements, load, m.offset);
          std::vector<Cell> cells = rowStart(m, elevation, loaded);
          if (!r.converged || !home.converged) {
            for (int k = 0; k < 14; ++k) cells.push_back(Cell::of(k == 12 ? bound.um : k == 13 ? bound.arcsec : kNaN));
            for (int k = 0; k < 3; ++k) cells.push_back(Cell::of(std::string("-")));
            t.addRow(std::move(cells), !r.converged ? r.status : "not converged (home): " + home.status);
            continue;
          }
          const Vector6d added = r.error - home.error;
          const Figures whole = figuresOf(r.error, m.offset), at_home = figuresOf(home.error, m.offset),
                        by_move = figuresOf(added, m.offset);
          for (const auto member : {&Figures::error_um, &Figures::parasitic_arcsec, &Figures::error_arcsec, &Figures::parasitic_um})
            for (const Figures* f : {&whole, &at_home, &by_move}) cells.push_back(Cell::of(f->*member));
          const MoveVerdict verdict = checkMove(config_.requirements, load, m.offset, r.error, r.min_safety_factor);
          const MoveVerdict verdict_home = checkMove(config_.requirements, load, m.offset, home.error);
          const MoveVerdict verdict_added = checkMove(config_.requirements, load, m.offset, added);
          cells.push_back(Cell::of(bound.um));
          cells.push_back(Cell::of(bound.arcsec));
          cells.push_back(Cell::of(verdict.text()));
          cells.push_back(Cell::of(verdict_added.text()));
          // Why a row is outside a requirement: each failed check, split into the sag at home and
          // what the move adds (the three verdicts check the same errors in the same order; the
          // whole one the safety factor last).
          std::string why;
          for (std::size_t c = 0; c < verdict.checks.size(); ++c) {
            const RequirementCheck& check = verdict.checks[c];
            if (check.met) continue;
            if (check.axis < 0) {
              why += (why.empty() ? "" : "; ") + std::string("hinge safety factor ") + formatNumber(check.measured, 3) + " < " +
                     formatNumber(check.requirement->reported(), 3) + " at the pose";
              continue;
            }
            const RequirementCheck& h = verdict_home.checks[c];
            const RequirementCheck& a = verdict_added.checks[c];
            const std::string unit = std::string(" ") + check.requirement->info().unit;
            if (!why.empty()) why += "; ";
            // Three digits, or as many as tell the figure from its bound.
            int digits = 3;
            while (digits < 9 && formatNumber(check.measured, digits) == formatNumber(check.requirement->reported(), digits)) ++digits;
            why += std::string(check.requirement->info().name) + " " + formatNumber(check.measured, digits) + unit + " > " +
                   formatNumber(check.requirement->reported(), 4) + unit + ": at home the structure already " +
                   (h.axis < 3 ? "sags " : "tilts ") + formatNumber(h.measured, 3) + unit + " (" +
                   kinematics::kPoseAxisNames[std::size_t(h.axis)] + ", under " +
                   (loaded ? "the payload and its own weight" : "its own weight") + "), the move adds " +
                   formatNumber(a.measured, 3) + unit + (a.met ? ", within the requirement" : ", itself beyond the requirement");
          }
          cells.push_back(Cell::of(why));
          t.addRow(std::move(cells));
        }
        ++index;
      }
    }
    t.notes = sagFloorNote(solved);
    return t;
  }

  // The moves as bars (a sequence of more than kMaxBars moves, or a trajectory, as lines) against
  // the requirements: one panel per unit (um, arcsec) and load, each move's bounded figure of that
  // unit in it (the error along the commanded axes of that unit, the parasitic of that unit for a
  // move commanding none), the sag at home drawn inside each bar, the requirement as a dash.
  static constexpr std::size_t kMaxBars = 24;
  Plot plot(const ResultTable& t) const {
    Plot p;
    p.name = plan_.prefix;
    p.title = (plan_.prefix == "table3" ? std::string("Table 3") : std::string("The moves")) +
              " with the passive-spiral correction: each move's error and parasitic against the requirements" +
              (severalElevations() ? " (elevation " + formatNumber(plan_.elevations.front() / kDeg) + " deg, the first)" : "");
    const std::size_t n = plan_.moves.size();
    const bool bars = n <= kMaxBars && !plan_.trajectory;
    p.width = bars ? 1300 : 1500;
    p.height = 950;
    // At the first elevation only: the panels are per load.
    const auto column = [&](const std::string& name) { return t.columnIndex(name); };
    const std::size_t per_load = n;
    std::vector<bool> unbounded;  // per panel: a move without a requirement on its figure
    for (const bool micrometres : {true, false}) {
      for (std::size_t l = 0; l < plan_.loads.size(); ++l) {
        unbounded.push_back(false);
        for (std::size_t i = 0; i < n; ++i) {
          const std::vector<Cell>& row = t.rows[l * per_load + i];
          const Vector6d& c = plan_.moves[i].offset;
          const bool along = micrometres ? c.head<3>().cwiseAbs().maxCoeff() > 0.0 : c.tail<3>().cwiseAbs().maxCoeff() > 0.0;
          const std::string unit = micrometres ? "_um" : "_arcsec";
          const double whole = row[column((along ? "error" : "parasitic") + unit)].number;
          const double home = row[column((along ? "home_error" : "home_parasitic") + unit)].number;
          const double bound = row[column(micrometres ? "required_um" : "required_arcsec")].number;
          std::string label = plan_.moves[i].label + (along ? " error" : " parasitic");
          for (char& ch : label)
            if (ch == '"' || ch == '\\' || ch == '\'' || static_cast<unsigned char>(ch) < 0x20) ch = '_';
          if (!std::isfinite(bound)) unbounded.back() = true;
          // No requirement: a quoted "-", which gnuplot skips as no number and which does not make
          // the line a failed solve's.
          char bound_text[32] = "\"-\"";
          if (std::isfinite(bound)) std::snprintf(bound_text, sizeof bound_text, "%.9g", bound);
          // The label is as long as the move's name (a pose table's may be kilobytes): no fixed buffer.
          char numbers[160];
          std::snprintf(numbers, sizeof numbers, " %.9g %.9g %s %d\n", whole, std::min(home, whole), bound_text,
                        std::isfinite(bound) ? (whole <= bound ? 1 : 0) : 2);
          p.data += std::to_string(i) + " \"" + (bars ? label : std::string("-")) + "\"" + numbers;  // lines have no tics
        }
        p.data += "\n\n";
      }
    }
    const std::size_t loads = plan_.loads.size();
    std::string s = "set multiplot layout 2," + std::to_string(loads) +
                    " title TITLE\nset grid ytics\nset style fill solid 0.85 border -1\n"
                    "set boxwidth 0.6\nset xrange [-0.6:" + formatNumber(double(n) - 0.4) + "]\nset yrange [0:*]\n"
                    "set offsets 0, 0, graph 0.12, 0\nset key below horizontal font ',9'\n";
    s += bars ? "set xtics rotate by -30 font ',9'\n" : "set xlabel 'move (in the order given)'\n";
    for (std::size_t panel = 0; panel < 2 * loads; ++panel) {
      const bool micrometres = panel < loads;
      const bool loaded = plan_.loads[panel % loads];
      const std::string b = "'DATA' index " + std::to_string(panel);
      s += std::string("set title '") + (micrometres ? "translations (um)" : "rotations (arcsec)") + ", " +
           (loaded ? "with the payload" : "platform alone") + "'\nset ylabel '" + (micrometres ? "um" : "arcsec") + "'\n";
      if (bars) {
        s += "plot " + b + " using 1:($6 == 1 ? $3 : 1/0):xtic(2) with boxes lc " + gnuplotColour(kPlotColours[0]) +
             " title 'meets the requirement', " + b + " using 1:($6 == 0 ? $3 : 1/0):xtic(2) with boxes lc " +
             gnuplotColour(kPlotColours[3]) + " title 'outside the requirement', " +
             (unbounded[panel] ? b + " using 1:($6 == 2 ? $3 : 1/0):xtic(2) with boxes lc " + gnuplotColour(kPlotGrey) +
                                     " title '" + kNoRequirement + "', "
                               : std::string()) +
             b + " using 1:4 with boxes lc " + gnuplotColour(kPlotDarkGrey) +
             " fs transparent pattern 4 title 'of which: sag at home', " + b +
             " using 1:5:(0.4) with xerrorbars lc rgb 'black' lw 2 pt 0 title 'requirement'\n";
      } else {
        s += "plot " + b + " using 1:3 with lines lc " + gnuplotColour(kPlotColours[0]) + " lw 1.5 title 'error or parasitic', " + b +
             " using 1:($6 == 0 ? $3 : 1/0) with points pt 7 ps 0.5 lc " + gnuplotColour(kPlotColours[3]) +
             " title 'outside the requirement', " + b + " using 1:4 with lines lc " + gnuplotColour(kPlotDarkGrey) +
             " dt 2 title 'sag at home', " + b + " using 1:5 with steps lc rgb 'black' lw 1.5 title 'requirement'\n";
      }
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
    const double elevation = plan_.elevations.front();
    const double load = config_.payload.mass * 9.80665 * std::sin(elevation);
    const auto floor = [&](double lateral_sum) { return load / (sum_k - lateral_sum) / units::kUm; };
    std::string note = "Each bounded figure is split into the structure's sag at home (its weight, and the payload's) and "
                       "what the move adds: the move's error relative to the sagged home pose (the difference of the two "
                       "error vectors, to first order). The requirements apply to the whole. ";
    note += "The sag no layout can beat with these legs acting along their axes: the translational block of their K "
            "has trace sum(k_leg) = " + formatNumber(sum_k / units::kNPerUm, 4) +
            " N/um for any layout (each leg its two hinges and actuator in series, plus the screw-torsion coupling "
            "(lead/2 pi)^2 (1/k_t,base + 1/k_t,platform)), so K_z <= sum(k_leg) - K_x - K_y. The hinges' bending and "
            "shear stiffness, which this leaves out, add a little to K_x and K_y (hinge_sweep: bending from 300 to "
            "30000 N m/rad moves the lateral stiffness by 0.4 %), so the floor holds to about that. ";
    const std::string at = "at elevation " + formatNumber(elevation / kDeg) + " deg";
    if (std::isfinite(solved.lateral_x) && std::isfinite(solved.lateral_y))
      note += "With this model's lateral stiffness (" + formatNumber(solved.lateral_x, 5) + " / " + formatNumber(solved.lateral_y, 5) +
              " N/um) the " + config_.payloadLabel() + " sags at least " +
              formatNumber(floor((solved.lateral_x + solved.lateral_y) * units::kNPerUm), 4) + " um " + at;
    // A reference's lateral stiffness, where the file declares one: what sag it allows against the
    // z moves' requirement with the payload.
    const Reference* simulated = config_.requirements.reference(ReferenceId::kLateralStiffnessSimulated);
    const Requirement* z_loaded = config_.requirements.find(Quantity::kTranslationError, LoadCase::kWithPayload, 2);
    if (simulated != nullptr) {
      const double sag = floor(2.0 * simulated->value);
      note += "; with the reference's " + simulated->quoted() + ", at least " + formatNumber(sag, 4) + " um";
      if (z_loaded != nullptr && sag > z_loaded->reported())
        note += ", against the requirement of " + formatNumber(z_loaded->reported(), 4) + " um on the z moves with the "
                "payload, which that lateral stiffness and these legs therefore do not allow (but for the little the "
                "hinges' bending and shear add)";
    }
    const std::size_t first_alone = 0;
    const auto loaded_at = std::find(plan_.loads.begin(), plan_.loads.end(), true);
    const bool both = plan_.loads.size() == 2 && loaded_at != plan_.loads.end();
    if (both && solved.home[first_alone].converged && solved.home[first_alone + 1].converged) {
      const MoveResult& alone = solved.home[first_alone];
      const MoveResult& loaded = solved.home[first_alone + 1];
      const double sag_payload = std::abs(loaded.error[2] - alone.error[2]) / units::kUm;
      note += ". This model's payload sag at home: " + formatNumber(sag_payload, 4) + " um (the loaded home minus the unloaded)";
      // The platform's mass may be an assumption: at what mass would the unloaded rotation moves'
      // parasitic-translation requirement hold? The sag is linear in the load: the payload's sag per kg.
      Vector6d rotations = Vector6d::Zero();
      rotations.tail<3>().setOnes();
      const AxisBounds alone_bounds = moveBounds(config_.requirements, LoadCase::kPlatformAlone, rotations);
      const double per_kg = sag_payload / config_.payload.mass;
      const double own = std::abs(alone.error[2]) / units::kUm;
      const double limit = alone_bounds.um;
      if (std::isfinite(limit) && own >= limit && per_kg > 0.0)
        note += ". The structure's own sag (" + formatNumber(own, 3) + " um, platform " + formatNumber(config_.platform.mass, 4) +
                " kg with its legs) alone exceeds the " + formatNumber(limit, 4) +
                " um parasitic-translation requirement of the unloaded rotation moves; at the payload's sag per kg it would "
                "hold with a platform of at most " + formatNumber(std::max(0.0, config_.platform.mass - (own - limit) / per_kg), 3) +
                " kg";
    }
    return note + ".";
  }

  // The summary's part of the moves (the first table of rigid commands, with or without the
  // spiral correction): how many converged moves meet the requirements.
  std::string movesSummary(const ResultTable& main) const {
    const std::size_t rows = main.rows.size();
    int met = 0, converged = 0, declared = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      if (main.status[r].rfind("not converged", 0) == 0) continue;
      ++converged;
      const std::string v = main.cell(r, "meets_requirements").text;
      declared += v != kNoRequirement ? 1 : 0;
      met += v == "yes" ? 1 : 0;
    }
    const std::string how = plan_.rigid ? " (with the passive-spiral correction)" : " (without the passive-spiral correction)";
    if (converged == 0) return "no move converged" + how;
    if (declared == 0) return std::to_string(converged) + " of " + std::to_string(rows) + " moves converged" + how + "; " + kNoRequirement;
    return std::to_string(met) + " of " + std::to_string(converged) + " converged moves meet this hexapod's requirements" + how;
  }

  // What compensation leaves: the largest residual over the compensated moves that converged.
  std::string compensatedSummary(const ResultTable& compensated) const {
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
    const std::string total = std::to_string(compensated.rows.size());
    // Over no converged move there is no largest residual: said so, not printed as 0.
    char line[200];
    if (done == 0)
      std::snprintf(line, sizeof line, "compensated: none of %s converged", total.c_str());
    else
      std::snprintf(line, sizeof line, "compensated: %d of %s converged, largest residual %.2g um and %.2g arcsec", done,
                    total.c_str(), worst_um, worst_arcsec);
    std::string s = line;
    int met = 0, declared = 0;
    for (std::size_t r = 0; r < compensated.rows.size(); ++r) {
      const std::string v = compensated.cell(r, "meets_requirements").text;
      met += v == "yes" ? 1 : 0;
      declared += v == "yes" || v == "no" ? 1 : 0;
    }
    if (declared > 0) s += ", " + std::to_string(met) + " of " + std::to_string(declared) + " meet the requirements";
    return s;
  }

  // How many moves meet the requirements measured from the sagged home.
  static std::string explainedSummary(const ResultTable& explained_table) {
    int from_home = 0, declared = 0;
    for (std::size_t r = 0; r < explained_table.rows.size(); ++r) {
      const std::string v = explained_table.cell(r, "meets_from_sagged_home").text;
      from_home += v == "yes" ? 1 : 0;
      declared += v == "yes" || v == "no" ? 1 : 0;
    }
    if (declared == 0) return "";
    return std::to_string(from_home) + " of " + std::to_string(explained_table.rows.size()) + " meet them measured from the sagged home";
  }

  HexapodConfig config_;
  StaticOptions solver_;
  MovesPlan plan_;
};

// "x 6 mm", "alpha -0.2 deg", "x 1 mm, beta 0.1 deg": a move's label from its offset.
std::string labelOf(const Vector6d& offset) {
  std::string s;
  for (int k = 0; k < 6; ++k) {
    if (offset[k] == 0.0) continue;
    const units::UnitSuffix unit = units::poseAxisInputUnit(k);
    s += (s.empty() ? "" : ", ") + std::string(kinematics::kPoseAxisNames[std::size_t(k)]) + " " +
         formatNumber(offset[k] / unit.to_si) + " " + std::string(unit.symbol);
  }
  return s.empty() ? "home" : s;
}

// The moves as the record lists them; more than 200 (a pose table) as their count, the first ten
// and the SHA-256 of the whole list's JSON, so that a record stays a record and not a copy of its
// input (which its input document names).
Json movesJson(const std::vector<Move>& moves) {
  Json list = Json::array();
  for (const Move& m : moves) list.push_back(poseJson({m.label, m.offset}));
  if (moves.size() <= 200) return list;
  Json first = Json::array();
  for (std::size_t k = 0; k < 10; ++k) first.push_back(list[k]);
  return {{"count", moves.size()}, {"first", first}, {"sha256", sha256Hex(list.dump())}};
}

// Every move from `from` on within the hexapod's limits, or the first one outside said at `key`
// of `where` (the key that gave it; empty: the map itself).
bool requireMovesReachable(KindInput& in, const YamlMap& where, const std::string& key, const std::vector<Move>& moves,
                           std::size_t from) {
  const kinematics::HexapodGeometry geometry = in.context.hexapod.geometry();
  for (std::size_t i = from; i < moves.size(); ++i) {
    const kinematics::LimitReport limits = kinematics::checkLimits(geometry, geometry.homePose() + moves[i].offset);
    if (limits.withinLimits()) continue;
    in.problem(where, key, "", "the move '" + moves[i].label + "' is outside the hexapod's limits: " + limits.violations[0].describe());
    return false;
  }
  return true;
}

// The CSV file `key` of `map` names, relative to the scenario file.
std::vector<Move> csvMoves(KindInput& in, YamlMap& map, const std::string& key) {
  const std::string name = map.text(key);
  std::vector<Move> moves;
  if (name.empty()) return moves;
  const std::filesystem::path path = (std::filesystem::path(in.context.source).parent_path() / name).lexically_normal();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) {
    in.problem(map, key, name, "no such pose file: " + path.string() + " (a path is relative to the scenario file)");
    return moves;
  }
  const kinematics::HexapodGeometry geometry = in.context.hexapod.geometry();
  for (const NamedPose& p : readPoseCsv(in.document, path.string(), kMaxMoves, &geometry)) moves.push_back({p.name, p.offset});
  return moves;
}

// `poses: [{name, x_mm, ...}]`: named poses, a displacement from home each.
std::vector<Move> listedMoves(YamlMap& map, const std::string& key) {
  std::vector<Move> moves;
  for (YamlMap entry : map.mapList(key)) {
    const bool named = entry.has("name");
    const NamedPose p = readPose(entry, named);
    moves.push_back({named ? p.name : labelOf(p.offset), p.offset});
  }
  return moves;
}

// `plus_minus: {translation_mm, rotation_deg, axes}`: each axis moved by + and − the amount.
std::vector<Move> plusMinusMoves(KindInput& in, YamlMap map) {
  const double translation = map.optionalQuantity("translation_mm", kMoveRange_mm).value_or(kNaN);
  const double rotation = map.optionalQuantity("rotation_deg", kTiltRange_deg).value_or(kNaN);
  std::vector<std::string> names(kinematics::kPoseAxisNames.begin(), kinematics::kPoseAxisNames.end());
  const std::vector<std::string> axes = map.has("axes") ? map.choiceList("axes", names) : names;
  std::vector<Move> moves;
  for (int k = 0; k < 6; ++k) {
    if (std::find(axes.begin(), axes.end(), names[std::size_t(k)]) == axes.end()) continue;
    const double amount = k < 3 ? translation : rotation;
    if (!map.has(k < 3 ? "translation_mm" : "rotation_deg")) {
      in.problem(map, k < 3 ? "translation_mm" : "rotation_deg", "",
                 std::string("is needed for the ") + names[std::size_t(k)] + " moves (or leave the axis out of axes)");
      break;
    }
    for (const double sign : {1.0, -1.0}) {
      Move m;
      m.offset[k] = sign * amount;
      m.label = labelOf(m.offset);
      moves.push_back(m);
    }
  }
  map.finish();
  return moves;
}

// `grid: {x_mm: {from, to, points}, alpha_deg: {...}}`: every combination, the first axis slowest.
std::vector<Move> gridMoves(KindInput& in, YamlMap map) {
  std::vector<std::pair<int, std::vector<double>>> axes;
  std::size_t total = 1;
  for (int k = 0; k < 6; ++k) {
    const std::string key = kPoseKeys[std::size_t(k)];
    if (!map.has(key)) {
      map.claim(key);  // known, so that a misspelt axis is told them all
      continue;
    }
    YamlMap axis = map.map(key);
    const Range range = k < 3 ? Range::closed(-1e4, 1e4) : Range::closed(-180, 180);
    const double from = axis.quantity("from", range, key), to = axis.quantity("to", range, key);
    const int points = axis.integer("points", Range::closed(1, 1000));
    axis.finish();
    if (!(std::isfinite(from) && std::isfinite(to)) || points < 1) continue;
    std::vector<double> values;
    for (int i = 0; i < points; ++i) values.push_back(points == 1 ? from : from + (to - from) * i / (points - 1));
    axes.push_back({k, values});
    total *= values.size();
  }
  if (axes.empty() && in.clean()) in.problem(map, "", "", "names no axis: give x_mm, ..., gamma_deg, each {from, to, points}");
  map.finish();
  std::vector<Move> moves;
  if (axes.empty() || total > kMaxMoves) {
    if (total > kMaxMoves) in.problem(map, "", std::to_string(total) + " poses", "is more than " + std::to_string(kMaxMoves) + " poses");
    return moves;
  }
  std::vector<std::size_t> at(axes.size(), 0);
  for (std::size_t n = 0; n < total; ++n) {
    Move m;
    for (std::size_t a = 0; a < axes.size(); ++a) m.offset[axes[a].first] = axes[a].second[at[a]];
    m.label = labelOf(m.offset);
    moves.push_back(m);
    for (std::size_t a = axes.size(); a-- > 0;) {
      if (++at[a] < axes[a].second.size()) break;
      at[a] = 0;
    }
  }
  return moves;
}

// `trajectory: {poses | csv | helix_points, steps_between}`: waypoints in order, with
// `steps_between` poses interpolated linearly between neighbours.
std::vector<Move> trajectoryMoves(KindInput& in, YamlMap map) {
  std::vector<Move> waypoints;
  const int sources = (map.has("poses") ? 1 : 0) + (map.has("csv") ? 1 : 0) + (map.has("helix_points") ? 1 : 0);
  if (sources != 1) {
    in.problem(map, "", "", "give the waypoints as poses: [...], csv: FILE or helix_points: N (the helix of eq. 14), one of them");
    map.claimAll();
  } else if (map.has("helix_points")) {
    // The helix kind's path as a trajectory: N points of eq. 14 from t = 0 to 1.
    const int n = map.integer("helix_points", Range::closed(2, int(kMaxMoves)));
    for (int k = 0; k < n; ++k) {
      const double t = double(k) / (n - 1);
      waypoints.push_back({"helix t " + formatNumber(t, 4), helixOffset(t)});
    }
  } else {
    waypoints = map.has("poses") ? listedMoves(map, "poses") : csvMoves(in, map, "csv");
  }
  const int between = map.has("steps_between") ? map.integer("steps_between", Range::closed(0, 1000)) : 0;
  map.finish();
  std::vector<Move> moves;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    moves.push_back(waypoints[i]);
    if (i + 1 == waypoints.size()) break;
    for (int s = 1; s <= between; ++s) {
      Move m;
      m.offset = waypoints[i].offset + (waypoints[i + 1].offset - waypoints[i].offset) * (double(s) / (between + 1));
      m.label = waypoints[i].label + " +" + std::to_string(s) + "/" + std::to_string(between + 1);
      moves.push_back(m);
    }
  }
  if (moves.size() > kMaxMoves) {
    in.problem(map, "steps_between", std::to_string(between), "makes more than " + std::to_string(kMaxMoves) + " poses");
    moves.clear();
  }
  return moves;
}

// The keys both readers share: payload, elevations and the commands.
void readCommon(KindInput& in, MovesPlan& plan, bool table3) {
  YamlMap& p = in.parameters;
  const std::vector<double> elevations =
      p.optionalQuantities("elevation_deg", Range::closed(0, 90)).value_or(std::vector<double>{90 * kDeg});
  if (table3 && elevations.size() > 1) in.problem(p, "elevation_deg", "[...]", "table3 takes one elevation; the moves kind takes a list");
  plan.elevations = elevations;
  if (table3) return;
  if (p.has("payload")) {
    const std::string payload = p.choice("payload", {"on", "off", "both"});
    plan.loads = payload == "both" ? std::vector<bool>{false, true} : std::vector<bool>{payload == "on"};
  }
  if (p.has("commands")) {
    const std::vector<std::string> commands = p.choiceList("commands", {"rigid", "rigid_without_spiral_correction", "compensated"});
    const auto has = [&](const char* c) { return std::find(commands.begin(), commands.end(), c) != commands.end(); };
    plan.rigid = has("rigid");
    plan.without_spiral = has("rigid_without_spiral_correction");
    plan.compensated = has("compensated");
  }
}

}  // namespace

ScenarioKind movesKind() {
  return {"moves",
          "any set of commanded poses (a list, +- single-axis moves, a grid, a CSV file, a trajectory) in the compliant "
          "model per load and elevation: reached pose, error split into the sag at home and the move, rigid and "
          "compensated, with verdicts against the hexapod's requirements",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            MovesPlan plan;
            YamlMap& p = in.parameters;
            std::vector<std::string> sources;
            const auto add = [&](const char* key, std::vector<Move> moves) {
              const std::size_t from = plan.moves.size();
              plan.moves.insert(plan.moves.end(), moves.begin(), moves.end());
              sources.push_back(key);
              if (in.clean()) (void)requireMovesReachable(in, p, key, plan.moves, from);
            };
            if (p.has("poses")) add("poses", listedMoves(p, "poses"));
            if (p.has("plus_minus")) add("plus_minus", plusMinusMoves(in, p.map("plus_minus")));
            if (p.has("grid")) add("grid", gridMoves(in, p.map("grid")));
            if (p.has("csv")) add("csv", csvMoves(in, p, "csv"));
            if (p.has("trajectory")) {
              if (!sources.empty()) in.problem(p, "trajectory", "", "a trajectory is a sequence of its own: give it alone");
              add("trajectory", trajectoryMoves(in, p.map("trajectory")));
              plan.trajectory = true;
            }
            for (const char* key : {"poses", "plus_minus", "grid", "csv", "trajectory"}) p.claim(key);
            if (sources.empty()) in.problem(p, "", "", "gives no moves: add poses, plus_minus, grid, csv or trajectory");
            if (plan.moves.size() > kMaxMoves)
              in.problem(p, "", std::to_string(plan.moves.size()) + " moves", "is more than " + std::to_string(kMaxMoves));
            readCommon(in, plan, false);
            if (!plan.rigid && !plan.without_spiral && !plan.compensated) in.problem(p, "commands", "[]", "names no command");
            if (!in.clean()) return nullptr;
            Json elevations = Json::array();
            for (const double e : plan.elevations) elevations.push_back(e / kDeg);
            Json loads = Json::array();
            for (const bool l : plan.loads) loads.push_back(l ? "on" : "off");
            plan.inputs = {{"moves", movesJson(plan.moves)},
                           {"elevation_deg", elevations},
                           {"payload", loads},
                           {"commands", {{"rigid", plan.rigid},
                                         {"rigid_without_spiral_correction", plan.without_spiral},
                                         {"compensated", plan.compensated}}},
                           {"trajectory", plan.trajectory}};
            return std::make_unique<MovesJob>(in.context.hexapod, in.context.solver, std::move(plan));
          }};
}

ScenarioKind table3Kind() {
  return {"table3",
          "the paper's Table 3 (a preset of moves): 6 mm and 0.6 deg moves on each axis, with and without payload, solved "
          "in the compliant model, with and without the passive-spiral correction",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            MovesPlan plan;
            plan.prefix = "table3";
            const double translation = in.parameters.quantity("translation_mm", kMoveRange_mm);
            const double rotation = in.parameters.quantity("rotation_deg", kTiltRange_deg);
            readCommon(in, plan, true);
            if (!in.clean()) return nullptr;
            for (int axis = 0; axis < 6; ++axis) {
              Move m;
              m.offset[axis] = axis < 3 ? translation : rotation;
              m.label = std::string(kinematics::kPoseAxisNames[std::size_t(axis)]) + " " +
                        (axis < 3 ? formatNumber(translation / kMm) + " mm" : formatNumber(rotation / kDeg) + " deg");
              plan.moves.push_back(m);
            }
            if (!requireMovesReachable(in, in.parameters, "", plan.moves, 0)) return nullptr;
            plan.inputs = {{"translation_mm", translation / kMm},
                           {"rotation_deg", rotation / kDeg},
                           {"elevation_deg", plan.elevations.front() / kDeg}};
            return std::make_unique<MovesJob>(in.context.hexapod, in.context.solver, std::move(plan));
          }};
}

}  // namespace hexbench::sim
