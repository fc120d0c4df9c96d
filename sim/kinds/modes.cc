// modes: natural frequencies, mode shapes and frequency responses of the hexapod at the
// equilibrium of a command (sim/model/modal.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <limits>

#include "common/text.h"
#include "common/units.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/pose_input.h"
#include "sim/model/modal.h"
#include "sim/report/plot.h"

namespace hexbench::sim {
namespace {

using units::kDeg;
using units::kMm;

constexpr const char* kAxes[6] = {"x", "y", "z", "rx", "ry", "rz"};
// The units of the pivot's motion in a mode shape and a compliance: um for x, y, z and urad for
// rx, ry, rz (a rotation times the hexapod's size is a motion of the same order).
constexpr double kShapeUnit[6] = {units::kUm, units::kUm, units::kUm, 1e-6, 1e-6, 1e-6};

struct ModesParameters {
  NamedPose pose;
  double elevation = 90.0 * kDeg;
  bool payload = true;
  int count = 12;                 // modes tabulated
  ModalDamping::Kind damping = ModalDamping::Kind::kModal;
  Eigen::Vector3d force_point = Eigen::Vector3d::Zero();  // m, in P from the pivot
  double min_frequency = 1.0, max_frequency = 1000.0;     // Hz
  int points = 500;
};

double phaseDeg(std::complex<double> z) { return std::arg(z) / kDeg; }

// The lines of a mode's picture, in mm: per leg the housing (base hinge to its top) and the screw
// to the nut at the platform hinge, and the platform's polygon through its hinges; undeformed,
// then deformed with the shape scaled so that its largest displacement of a drawn point is
// `largest` (m). Two data blocks for gnuplot's splot.
struct ShapePicture {
  std::string undeformed, deformed;
};
ShapePicture shapePicture(const ModalAnalysis& modal, const Mode& mode, double largest) {
  struct Point {
    Eigen::Vector3d at, moved;
  };
  const auto pointOn = [&](std::size_t b, const Eigen::Vector3d& p) {
    const kinematics::Vector6d& m = mode.bodies[b].motion;
    return Point{p, m.head<3>() + m.tail<3>().cross(p - modal.bodies[b].origin)};
  };
  const auto find = [&](const char* name, int leg) {
    for (std::size_t b = 0; b < modal.bodies.size(); ++b)
      if (modal.bodies[b].name == name && modal.bodies[b].leg == leg) return b;
    return std::size_t(0);
  };
  std::vector<std::vector<Point>> lines, ticks;
  std::vector<Point> platform, base;
  for (int leg = 0; leg < 6; ++leg) {
    const std::size_t housing = find("housing", leg), nut = find("nut", leg);
    const Linearization::Body& h = modal.bodies[housing];
    const Linearization::Body& n = modal.bodies[nut];
    const Point foot = pointOn(housing, h.origin);
    const Point top = pointOn(housing, h.origin + h.R_BF.col(2) * 0.25);  // the housing's 250 mm
    const Point end = pointOn(nut, n.origin);
    lines.push_back({foot, top});
    lines.push_back({top, end});
    // A tick across the housing's top and one across the nut: they show a body turning about its leg.
    ticks.push_back({top, pointOn(housing, top.at + 0.08 * h.R_BF.col(0))});
    const Eigen::Vector3d on_nut = n.origin - 0.1 * n.R_BF.col(2);
    ticks.push_back({pointOn(nut, on_nut), pointOn(nut, on_nut + 0.08 * n.R_BF.col(0))});
    platform.push_back(pointOn(0, n.origin));  // the platform's hinge there
    base.push_back({h.origin, Eigen::Vector3d::Zero()});  // the base, which does not move
  }
  platform.push_back(platform.front());
  base.push_back(base.front());
  lines.push_back(platform);
  // The scale from the structure's points; a tick's end is then held to 60 mm of its 80, so that
  // a turning body is seen to turn without its tick spinning round.
  double most = 0.0;
  for (const auto& line : lines)
    for (const Point& p : line) most = std::max(most, p.moved.norm());
  const double scale = most > 0.0 ? largest / most : 0.0;
  for (auto& tick : ticks) {
    const Eigen::Vector3d turn = scale * (tick[1].moved - tick[0].moved);
    if (turn.norm() > 0.06) tick[1].moved = tick[0].moved + (0.06 / turn.norm()) * (tick[1].moved - tick[0].moved);
    lines.push_back(tick);
  }
  // One row per segment, its start and its extent (splot's vectors: no grid is made of the rows).
  ShapePicture out;
  char text[160];
  const auto segment = [&](std::string& block, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    std::snprintf(text, sizeof text, "%.6g %.6g %.6g %.6g %.6g %.6g\n", a.x(), a.y(), a.z(), b.x() - a.x(), b.y() - a.y(),
                  b.z() - a.z());
    block += text;
  };
  for (const auto& line : lines)
    for (std::size_t k = 1; k < line.size(); ++k) {
      const Point& p = line[k - 1];
      const Point& q = line[k];
      segment(out.undeformed, p.at / units::kMm, q.at / units::kMm);
      segment(out.deformed, (p.at + scale * p.moved) / units::kMm, (q.at + scale * q.moved) / units::kMm);
    }
  for (std::size_t k = 1; k < base.size(); ++k) segment(out.undeformed, base[k - 1].at / units::kMm, base[k].at / units::kMm);
  return out;
}

class ModesJob : public ScenarioJob {
 public:
  ModesJob(HexapodConfig config, StaticOptions solver, ModesParameters p)
      : config_(std::move(config)), solver_(solver), p_(std::move(p)) {}

  ResultSet run() const override {
    ModelOptions options;
    options.elevation = p_.elevation;
    options.payload = p_.payload;
    const CompliantModel model(config_, options);
    ModelWorkspace workspace(model, solver_);
    const kinematics::Pose pose = model.geometry().homePose() + p_.pose.offset;
    const StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
    ResultSet result;
    tally(result, workspace);
    // No equilibrium, or an unstable one: no modes. Every table says why and has no numbers.
    if (!s.converged())
      return noModes(result, std::string("the equilibrium did not converge: ") + s.message,
                     "no modes: the equilibrium did not converge");
    // A hinge on its stop: the modes are those of the stop's stiffness, not of the flexures.
    bool on_stop = false;
    for (const auto& h : s.hinges) on_stop = on_stop || h.stop_engaged;
    const std::string row_status = on_stop ? "a hinge is on its mechanical stop at this equilibrium" : "ok";
    const double length = model.geometry().characteristicLength();
    HexapodModes modes;
    try {
      modes = modesWithHingeDamping(workspace, p_.damping);
    } catch (const UnstableEquilibrium& e) {
      // A finding about the structure (it buckles under its load), not a failed solve: every row
      // says it, with no numbers.
      return noModes(result, std::string("no modes: ") + e.what(), std::string("no modes: ") + e.what());
    }
    const ModalAnalysis& modal = modes.modal;
    const ModalDamping& damping = modes.damping;
    const bool alike = modes.hinges_alike;
    Drawn drawn;
    result.tables.push_back(modesTable(modal, length, row_status, drawn));
    ResultTable checks = checksTable(modal, drawn);
    ResultTable response = responsesTable(modal, damping, pose, row_status, drawn);
    response.notes += " " + dampingText(damping, alike) + ".";
    checks.notes += " " + response.notes;
    result.tables.push_back(std::move(checks));
    result.tables.push_back(std::move(response));
    addPlots(result, modal, drawn);
    result.tables.push_back(bodiesTable(modal, drawn.shown, row_status));
    addShapePlots(result, modal, drawn.shown);
    result.summary = summaryLine(modal, on_stop);
    addModeFigures(result, modal);
    return result;
  }

  Json inputs() const override {
    return {{"pose", poseJson(p_.pose)},
            {"elevation_deg", p_.elevation / kDeg},
            {"payload", p_.payload},
            {"modes", p_.count},
            {"damping", p_.damping == ModalDamping::Kind::kModal ? "modal" : "stiffness_proportional"},
            {"force_point_mm", {p_.force_point.x() / kMm, p_.force_point.y() / kMm, p_.force_point.z() / kMm}},
            {"min_frequency_Hz", p_.min_frequency},
            {"max_frequency_Hz", p_.max_frequency},
            {"points", p_.points}};
  }

 private:
  // What the tables gather for the plots.
  struct Drawn {
    int shown = 0;                                                // modes tabulated
    kinematics::Vector6d shown_mass = kinematics::Vector6d::Zero();  // their effective mass
    kinematics::Vector6d shown_platform_mass = kinematics::Vector6d::Zero();  // and its platform-only form
    std::string mass_data;  // the first 24 modes' effective masses over the platform's
    std::string bode;       // per frequency: |H| and phase of each translation response
  };

  // Every table with one row that says why there are no modes, and no numbers.
  ResultSet noModes(ResultSet result, const std::string& why, const std::string& summary) const {
    for (ResultTable t : {modeTable(), massTable(), responseTable()}) {
      std::vector<Cell> cells;
      for (const Column& c : t.columns)
        cells.push_back(c.digits == 0 && c.name != "mode" ? Cell::of(std::string("-")) : Cell::of(std::nan("")));
      t.addRow(std::move(cells), why);
      result.tables.push_back(std::move(t));
    }
    result.summary = summary;
    return result;
  }

  // What the responses' damping is, in words.
  std::string dampingText(const ModalDamping& damping, bool alike) const {
    if (!alike)
      return std::string("the hinges' damping differs (a leg's own damping_ratio): each mode's ratio is each hinge's ") +
             (p_.damping == ModalDamping::Kind::kModal ? "damping_ratio" : "stiffness-proportional ratio zeta f_i/f_ref") +
             " weighed by its share of the mode's hinge strain energy (phi^T K_h phi), from " +
             formatNumber(*std::min_element(damping.per_mode.begin(), damping.per_mode.end())) + " to " +
             formatNumber(*std::max_element(damping.per_mode.begin(), damping.per_mode.end()));
    return p_.damping == ModalDamping::Kind::kModal
               ? "every mode damped at the hinges' damping_ratio " + formatNumber(damping.ratio)
               : "stiffness-proportional damping C = (2 zeta/omega_ref) K (zeta " + formatNumber(damping.ratio) + ", f_ref " +
                     formatNumber(damping.reference_frequency) + " Hz), so mode i has zeta f_i/f_ref";
  }

  // The modes with their shapes and effective masses.
  ResultTable modesTable(const ModalAnalysis& modal, double length, const std::string& row_status, Drawn& drawn) const {
    ResultTable t = modeTable();
    drawn.shown = std::min<int>(p_.count, int(modal.modes.size()));
    for (int i = 0; i < drawn.shown; ++i) {
      const Mode& m = modal.modes[std::size_t(i)];
      // The pivot's motion scaled so that its largest component (rotations times L) is 1 um.
      kinematics::Vector6d weighed = m.pivot.cwiseAbs();
      weighed.tail<3>() *= length;
      const double scale = weighed.maxCoeff() > 0.0 ? 1e-6 / weighed.maxCoeff() : 0.0;
      std::vector<Cell> cells{Cell::of(i + 1), Cell::of(m.frequency), Cell::of(m.name), Cell::of(m.platform_energy),
                              Cell::of(std::string(m.character()))};
      for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(scale * m.pivot[k] / kShapeUnit[k]));
      for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(m.effective_mass[k]));
      for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(m.platform_effective_mass[k]));
      cells.push_back(Cell::of(m.description));
      t.addRow(std::move(cells), row_status);
      drawn.shown_mass += m.effective_mass;
      drawn.shown_platform_mass += m.platform_effective_mass;
      char line[200];
      if (i < 24) {  // the plot shows the first 24, labelled with their frequencies
        std::snprintf(line, sizeof line, "%d %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n", i + 1, m.frequency,
                      m.effective_mass[0] / modal.total_mass[0], m.effective_mass[1] / modal.total_mass[1],
                      m.effective_mass[2] / modal.total_mass[2], m.effective_mass[3] / modal.total_mass[3],
                      m.effective_mass[4] / modal.total_mass[4], m.effective_mass[5] / modal.total_mass[5]);
        drawn.mass_data += line;
      }
    }
    t.notes = "Modes of the linearized structure about the static equilibrium of the command (pose of " +
              config_.posePointName() + ", elevation " + formatNumber(p_.elevation / kDeg) + " deg, " +
              (p_.payload ? config_.payloadLabel() : std::string("platform alone")) +
              "), screws held at their commanded angles. Shape: the pivot's motion in B when its largest component "
              "is 1 um (rotations in urad, weighed by L = " + formatNumber(length / kMm, 4) +
              " mm, the platform hinges' mean distance from the pivot). meff: effective modal mass per pivot "
              "direction as finite-element codes give it (NASTRAN, Abaqus), (phi^T M r)^2 with r the rigid motion of "
              "a base motion along the direction, every body moving with the base (rotations about the pivot); over "
              "all " + std::to_string(modal.modes.size()) + " modes it adds up to the whole mobile mass (" +
              formatNumber(modal.total_mass[0], 5) + " kg) and its inertia about the pivot. platform_meff: the same "
              "with r the unit rigid motion of the platform alone, the legs still (adds up to the platform's and "
              "payload's " + formatNumber(modal.platform_total_mass[0], 5) + " kg). moving: the bodies' shares of the "
              "mode's kinetic energy and how they move (a leg body turning about the leg, sliding along it or "
              "swaying); mode_bodies gives each body's motion. platform_energy: the share of the mode's kinetic energy in the platform; character: platform "
              "at " + formatNumber(Mode::kPlatformMode) + " or more, leg-local below " + formatNumber(Mode::kLegLocal) +
              ", coupled between (the legs' motion carrying some of the platform's).";
    return t;
  }

  // How much of each direction's mass the shown modes carry, and the checks of the analysis.
  ResultTable checksTable(const ModalAnalysis& modal, const Drawn& drawn) const {
    ResultTable checks = massTable();
    checks.title = "Effective mass of the first " + std::to_string(drawn.shown) + " modes and the checks of the analysis";
    for (int k = 0; k < 6; ++k) {
      const char* unit = k < 3 ? "kg" : "kg*m^2";
      checks.addRow({Cell::of(std::string("meff ") + kAxes[k] + ", first " + std::to_string(drawn.shown) + " modes"),
                     Cell::of(drawn.shown_mass[k]), Cell::of(std::string(unit))});
      checks.addRow({Cell::of(std::string("mobile mass/inertia ") + kAxes[k] + " about the pivot"), Cell::of(modal.total_mass[k]),
                     Cell::of(std::string(unit))});
      checks.addRow({Cell::of(std::string("platform_meff ") + kAxes[k] + ", first " + std::to_string(drawn.shown) + " modes"),
                     Cell::of(drawn.shown_platform_mass[k]), Cell::of(std::string(unit))});
      checks.addRow({Cell::of(std::string("platform mass/inertia ") + kAxes[k] + " about the pivot"),
                     Cell::of(modal.platform_total_mass[k]), Cell::of(std::string(unit))});
    }
    checks.notes = "Over all " + std::to_string(modal.modes.size()) +
                   " modes meff adds up to the mobile mass (platform, payload and legs) and platform_meff to the "
                   "platform's and payload's. The tangent stiffness comes from central "
                   "differences of the generalized forces (q <- q + N dx); before it was symmetrized its asymmetry "
                   "max|K - K^T| / max|K| was " + formatNumber(modal.asymmetry, 3) +
                   " (the differencing error and any non-conservative part of the load), and the modes are "
                   "M-orthonormal to max|Phi^T M Phi - I| = " + formatNumber(modal.orthonormality_error, 3) + ".";
    return checks;
  }

  // The compliance and the transmissibility over the frequencies.
  ResultTable responsesTable(const ModalAnalysis& modal, const ModalDamping& damping, const kinematics::Pose& pose,
                             const std::string& row_status, Drawn& drawn) const {
    ResultTable response = responseTable();
    const Eigen::Vector3d p_CQ_B = kinematics::transformFromPose(pose).R_BP * p_.force_point;
    // Phases unwrapped along the frequencies, so that a curve has no jumps of 360 deg.
    std::array<double, 9> last_phase{};
    const auto unwrapped = [&](int k, std::complex<double> z, int j) {
      double phase = phaseDeg(z);
      if (j > 0) phase -= 360.0 * std::round((phase - last_phase[std::size_t(k)]) / 360.0);
      last_phase[std::size_t(k)] = phase;
      return phase;
    };
    for (int j = 0; j < p_.points; ++j) {
      const double f = p_.min_frequency *
                       std::pow(p_.max_frequency / p_.min_frequency, p_.points > 1 ? double(j) / (p_.points - 1) : 0.0);
      const Matrix6c C = complianceAt(modal, damping, f, p_CQ_B);
      const Matrix6c T = transmissibility(modal, damping, f);
      std::vector<Cell> cells{Cell::of(f)}, rotations;
      char line[400];
      int at = std::snprintf(line, sizeof line, "%.9g", f);
      for (int k = 0; k < 9; ++k) {
        // x, y, z from forces (um/N), rx, ry, rz from moments (urad/(N*m)), then the base's x, y, z.
        const std::complex<double> z = k < 6 ? C(k, k) / kShapeUnit[k] : T(k - 6, k - 6);
        const double phase = unwrapped(k, z, j);
        if (k < 3 || k >= 6) {  // the plots' data: translations
          cells.push_back(Cell::of(std::abs(z)));
          cells.push_back(Cell::of(phase));
          at += std::snprintf(line + at, sizeof line - std::size_t(at), " %.9g %.9g", std::abs(z), phase);
        } else {
          rotations.push_back(Cell::of(std::abs(z)));
          rotations.push_back(Cell::of(phase));
        }
      }
      cells.insert(cells.begin() + 7, rotations.begin(), rotations.end());
      response.addRow(std::move(cells), row_status);
      drawn.bode += std::string(line) + "\n";
    }
    response.notes = "Compliance: the pivot's motion along x, y, z per unit force along the same axis, and its rotation "
                     "about x, y, z per unit moment about the same axis, at " +
                     formatNumber(p_.force_point.x() / kMm) + ", " + formatNumber(p_.force_point.y() / kMm) + ", " +
                     formatNumber(p_.force_point.z() / kMm) + " mm from the pivot (in P). Transmissibility: the pivot's "
                     "absolute motion along an axis per unit rigid base motion along it. Sums over all " +
                     std::to_string(modal.modes.size()) + " modes,";
    return response;
  }

  // Effective mass per mode, and Bode plots of compliance and transmissibility with the platform
  // modes marked.
  void addPlots(ResultSet& result, const ModalAnalysis& modal, const Drawn& drawn) const {
    std::string marks;
    int marked = 0;
    for (const Mode& m : modal.modes) {
      if (!m.platformMode() || m.frequency > p_.max_frequency || m.frequency < p_.min_frequency || marked == 8) continue;
      ++marked;
      marks += "set arrow from " + formatNumber(m.frequency, 6) + ", graph 0 to " + formatNumber(m.frequency, 6) +
               ", graph 1 nohead dashtype 3 lc " + gnuplotColour(kPlotGrey) + "\n";
    }
    const std::string title = conditionsTitle();
    Plot mass;
    mass.name = "modal_mass";
    mass.title = title + ": effective modal mass (FE convention) over the mobile mass or inertia";
    mass.data = drawn.mass_data;
    // The six directions in the palette's order of distinguishable colours.
    constexpr int kAxisColour[6] = {0, 1, 2, 5, 3, 4};
    mass.script = "set xlabel 'mode: frequency'\n"
                  "set ylabel 'effective mass / mobile mass (-)'\nset yrange [0:1.05]\nset grid\nset key top left\n"
                  "set style data histograms\nset style histogram clustered gap 1\nset style fill solid 0.8 border -1\n"
                  "set boxwidth 0.9\nset xtics rotate by -45\nset bmargin 8\nplot ";
    for (int k = 0; k < 6; ++k)
      mass.script += std::string(k == 0 ? "'DATA' using 3:xtic(sprintf('%d: %.1f Hz', int($1), $2))" : ", '' using " + std::to_string(k + 3)) +
                     " title '" + kAxes[k] + "' lc " + gnuplotColour(kPlotColours[kAxisColour[k]]);
    mass.script += "\n";
    result.plots.push_back(std::move(mass));
    const std::string bode_style = "set logscale x\nset grid\nset xlabel 'frequency (Hz)'\nset xrange [" +
                                   formatNumber(p_.min_frequency, 9) + ":" + formatNumber(p_.max_frequency, 9) +
                                   "]\nset format y '%g'\nset lmargin 12\nset multiplot layout 2,1 title TITLE\n" + marks;
    Plot compliance;
    compliance.name = "compliance";
    compliance.title = title + ": compliance at the pivot, force at (" + formatNumber(p_.force_point.x() / kMm) + ", " +
                       formatNumber(p_.force_point.y() / kMm) + ", " + formatNumber(p_.force_point.z() / kMm) +
                       ") mm from it in P (platform modes dotted)";
    compliance.data = drawn.bode;
    const auto panel = [&](int column) {  // one panel's plot command, x, y and z from `column` on
      return "plot 'DATA' using 1:" + std::to_string(column) + " with lines lw 2 lc " + gnuplotColour(kPlotColours[0]) +
             " title 'x', '' using 1:" + std::to_string(column + 2) + " with lines lw 2 dt 2 lc " +
             gnuplotColour(kPlotColours[1]) + " title 'y', '' using 1:" + std::to_string(column + 4) + " with lines lw 2 lc " +
             gnuplotColour(kPlotColours[2]) + " title 'z'\n";
    };
    compliance.script = bode_style + "set title 'magnitude'\nset logscale y\nset ylabel 'magnitude (um/N)'\nset key top right\n" +
                        panel(2) + "unset logscale y\nset title 'phase'\nset ylabel 'phase (deg)'\nset format y '%g'\n" + panel(3) +
                        "unset multiplot\n";
    result.plots.push_back(std::move(compliance));
    Plot transmit;
    transmit.name = "transmissibility";
    transmit.title = title + ": transmissibility from the base, each axis from the same axis (platform modes dotted)";
    transmit.data = drawn.bode;
    transmit.script = bode_style + "set title 'magnitude'\nset logscale y\nset ylabel 'magnitude (-)'\nset key bottom left\n" +
                      panel(8) + "unset logscale y\nset title 'phase'\nset ylabel 'phase (deg)'\n" + panel(9) + "unset multiplot\n";
    result.plots.push_back(std::move(transmit));
  }

  std::string summaryLine(const ModalAnalysis& modal, bool on_stop) const {
    const Mode& first = modal.modes.front();
    const Mode* platform = nullptr;
    for (const Mode& m : modal.modes)
      if (m.platformMode()) {
        platform = &m;
        break;
      }
    char line[200];
    std::snprintf(line, sizeof line, "first mode %.2f Hz (%s); first platform mode %.2f Hz (%s)", first.frequency,
                  first.name.c_str(), platform ? platform->frequency : std::nan(""), platform ? platform->name.c_str() : "none");
    return std::string(line) + (on_stop ? " (a hinge is on its stop)" : "") +
           (p_.count > int(modal.modes.size()) ? "; " + std::to_string(modal.modes.size()) + " modes exist, all shown" : "") +
           modeVerdicts(first.frequency, platform ? platform->frequency : std::nan(""));
  }

  // Each body's motion in each mode shown, the shape scaled so that the largest displacement of a
  // body's origin is 1 mm, and its share of the mode's kinetic energy.
  ResultTable bodiesTable(const ModalAnalysis& modal, int shown, const std::string& row_status) const {
    ResultTable t;
    t.name = "mode_bodies";
    t.title = "Each body's motion in the modes";
    // Tolerances about ten times what a tighter re-solve moves (--update-golden): translations,
    // normalised to a largest of 1 mm, less than 2e-5 mm; energy shares 2.6e-4 %; rotations 0.035
    // mrad (a housing turning about its leg in a leg-local mode turns by radians per mm of the
    // largest translation, and its low digits follow the solver).
    t.columns = {{"mode", 0}, {"frequency_Hz", 4, 5e-6}, {"body", 0}, {"leg", 0}, {"energy_percent", 4, 3e-3}, {"motion", 0}};
    for (const char* c : {"dx_mm", "dy_mm", "dz_mm"}) t.columns.push_back({c, 4, 2e-4});
    for (const char* c : {"rx_mrad", "ry_mrad", "rz_mrad"}) t.columns.push_back({c, 4, 0.4});
    t.worst_by = "energy_percent";
    for (int i = 0; i < shown; ++i) {
      const Mode& m = modal.modes[std::size_t(i)];
      double most = 0.0;
      for (const BodyInMode& b : m.bodies) most = std::max(most, b.motion.head<3>().norm());
      const double scale = most > 0.0 ? units::kMm / most : 0.0;
      for (std::size_t b = 0; b < m.bodies.size(); ++b) {
        const Linearization::Body& body = modal.bodies[b];
        const BodyInMode& in = m.bodies[b];
        std::vector<Cell> cells{Cell::of(i + 1), Cell::of(m.frequency), Cell::of(body.name),
                                body.leg < 0 ? Cell::of(std::string("-")) : Cell::of(body.leg + 1), Cell::of(100.0 * in.energy),
                                Cell::of(std::string(body.leg < 0 ? "-" : in.how()))};
        for (int k = 0; k < 3; ++k) cells.push_back(Cell::of(scale * in.motion[k] / units::kMm));
        for (int k = 3; k < 6; ++k) cells.push_back(Cell::of(scale * in.motion[k] / 1e-3));
        t.addRow(std::move(cells), row_status);
      }
    }
    t.notes = "Per mode, every body's motion in B: its origin's translation (the platform's origin is the pivot; a "
              "housing's is its base hinge, a nut's its platform hinge) and its rotation, the shape scaled so that the "
              "largest translation of a body's origin is 1 mm. energy_percent: the body's share of the mode's kinetic "
              "energy, from its own velocity and inertia. motion: where most of a leg body's own energy is, turning "
              "about the leg, sliding along it, or swaying (the rest).";
    return t;
  }

  // The pictures: every mode shown (up to twelve) in one grid, and the first two platform modes
  // on their own; grey the structure at rest, coloured the mode's shape.
  void addShapePlots(ResultSet& result, const ModalAnalysis& modal, int shown) const {
    // The drawn shape's largest displacement: a fifth of the platform hinges' mean distance from the pivot.
    const double largest = 0.2 * config_.geometry().characteristicLength();
    const std::string style = "set view 62, 28\nset view equal xyz\nunset key\nset xyplane at 0\n"
                              "set xtics font ',7'\nset ytics font ',7'\nset ztics font ',7'\n";
    const auto panel = [&](const Mode& m, int index, int block, bool named) {
      std::string title = "mode " + std::to_string(index + 1) + ", " + formatNumber(m.frequency, 4) + " Hz";
      if (named) title += ": " + m.name + "\n" + m.description;
      else title += "\n" + m.description.substr(0, m.description.find(';'));  // what moves most
      return "set title " + gnuplotString(title) + " font '," + (named ? "10" : "9") + "'\nsplot 'DATA' index " +
             std::to_string(2 * block) + " using 1:2:3:4:5:6 with vectors nohead lw 1 lc " + gnuplotColour(kPlotGrey) +
             ", '' index " + std::to_string(2 * block + 1) + " using 1:2:3:4:5:6 with vectors nohead lw 2 lc " +
             gnuplotColour(kPlotColours[m.platformMode() ? 0 : 3]) + "\n";
    };
    const int drawn = std::min(shown, 12);
    Plot grid;
    grid.name = "mode_shapes";
    grid.title = conditionsTitle() + ": the first " + std::to_string(drawn) +
                 " mode shapes (blue platform modes, vermillion the legs' own and coupled), grey at rest\neach scaled to "
                 "its drawn points' largest displacement; the ticks across housings and nuts show them turning";
    const int columns = drawn <= 4 ? drawn : drawn <= 9 ? 3 : 4, rows = (drawn + columns - 1) / columns;
    grid.width = 420 * columns;
    grid.height = 400 * rows + 60;
    grid.script = "set multiplot layout " + std::to_string(rows) + "," + std::to_string(columns) + " title TITLE\n" + style +
                  "unset xtics\nunset ytics\nunset ztics\nunset border\n";
    for (int i = 0; i < drawn; ++i) {
      const ShapePicture p = shapePicture(modal, modal.modes[std::size_t(i)], largest);
      grid.data += p.undeformed + "\n\n" + p.deformed + "\n\n";
      grid.script += panel(modal.modes[std::size_t(i)], i, i, false);
    }
    grid.script += "unset multiplot\n";
    result.plots.push_back(std::move(grid));
    std::vector<int> platform;
    for (int i = 0; i < int(modal.modes.size()) && platform.size() < 2; ++i)
      if (modal.modes[std::size_t(i)].platformMode()) platform.push_back(i);
    if (platform.empty()) return;
    Plot first;
    first.name = "platform_modes";
    first.title = conditionsTitle() + ": the first platform modes' shapes (mm; the shape drawn " +
                  formatNumber(largest / units::kMm, 3) + " mm at its largest), grey at rest";
    first.width = 700 * int(platform.size());
    first.height = 720;
    first.script = "set multiplot layout 1," + std::to_string(platform.size()) + " title TITLE\n" + style +
                   "set xlabel 'x (mm)' font ',8'\nset ylabel 'y (mm)' font ',8'\nset zlabel 'z (mm)' font ',8' rotate\n";
    for (std::size_t k = 0; k < platform.size(); ++k) {
      const Mode& m = modal.modes[std::size_t(platform[k])];
      const ShapePicture p = shapePicture(modal, m, largest);
      first.data += p.undeformed + "\n\n" + p.deformed + "\n\n";
      first.script += panel(m, platform[k], int(k), true);
    }
    first.script += "unset multiplot\n";
    result.plots.push_back(std::move(first));
  }

  // The first mode and the first platform mode against their requirements at this load case.
  void addModeFigures(ResultSet& result, const ModalAnalysis& modal) const {
    const LoadCase load = loadCaseOf(p_.payload);
    const Mode* platform = nullptr;
    for (const Mode& m : modal.modes)
      if (m.platformMode() && platform == nullptr) platform = &m;
    const std::string at = std::string(", ") + loadText(load);
    KeyFigure first = checkedFigure("first natural frequency" + at, modal.modes.front().frequency, "Hz",
                                    config_.requirements.find(Quantity::kFirstMode, load));
    first.value += " (" + modal.modes.front().name + ")";
    result.figures.push_back(std::move(first));
    KeyFigure lowest = checkedFigure("first platform mode" + at, platform ? platform->frequency : std::nan(""), "Hz",
                                     config_.requirements.find(Quantity::kFirstPlatformMode, load));
    if (platform != nullptr) lowest.value += " (" + platform->name + ")";
    else lowest.value = "none among the modes computed";
    result.figures.push_back(std::move(lowest));
  }

  // "; the first natural frequency meets its requirement, at least 40 Hz (...)" for each mode
  // requirement at this load case, or that none is declared.
  std::string modeVerdicts(double first, double platform) const {
    const LoadCase load = loadCaseOf(p_.payload);
    std::string s;
    for (const auto& [quantity, value] : {std::pair{Quantity::kFirstMode, first}, std::pair{Quantity::kFirstPlatformMode, platform}}) {
      const Requirement* r = config_.requirements.find(quantity, load);
      if (r == nullptr) continue;
      s += "; the " + r->what() + (!std::isfinite(value) ? " does not exist, so it does not meet its requirement"
                                   : r->met(value)        ? " meets its requirement"
                                                          : " does not meet its requirement") +
           ", " + r->bound();
    }
    return s.empty() ? std::string("; ") + kNoRequirement + " on the modes" : s;
  }

  static ResultTable massTable() {
    ResultTable t;
    t.name = "modal_mass";
    t.title = "Effective mass of the modes and the checks of the analysis";
    // kg and kg*m^2 of 250 to 1300: a tighter re-solve moves them by up to 3.2e-6.
    t.columns = {{"quantity", 0}, {"value", 6, 5e-5}, {"unit", 0}};
    return t;
  }
  static ResultTable responseTable() {
    ResultTable t;
    t.name = "frequency_response";
    t.worst_by = "compliance_x_um_per_N";  // the report shows the rows about the resonances
    t.title = "Compliance at the pivot and base transmissibility";
    t.in_report = false;
    t.columns = {{"frequency_Hz", 6, 0.0, 1e-9}};
    // Magnitudes: a tighter re-solve (--update-golden) moves them by up to 2.1e-7 relative, at
    // the resonances; 3e-6 is about fifteen times that. Phases: 2.3e-5 deg against 1e-3.
    constexpr double kMagnitude = 3e-6;
    constexpr double kPhase = 5e-4;  // deg: the phases move by up to 2.3e-5 deg
    for (const char* a : {"x", "y", "z"}) {
      t.columns.push_back({std::string("compliance_") + a + "_um_per_N", 6, 0.0, kMagnitude});
      t.columns.push_back({std::string("compliance_") + a + "_phase_deg", 3, kPhase});
    }
    for (const char* a : {"rx", "ry", "rz"}) {
      t.columns.push_back({std::string("compliance_") + a + "_urad_per_Nm", 6, 0.0, kMagnitude});
      t.columns.push_back({std::string("compliance_") + a + "_phase_deg", 3, kPhase});
    }
    for (const char* a : {"x", "y", "z"}) {
      t.columns.push_back({std::string("transmissibility_") + a, 6, 0.0, kMagnitude});
      t.columns.push_back({std::string("transmissibility_") + a + "_phase_deg", 3, kPhase});
    }
    return t;
  }
  ResultTable modeTable() const {
    ResultTable t;
    t.name = "modes";
    t.title = "Natural frequencies and mode shapes, " + (p_.payload ? config_.payloadLabel() : std::string("platform alone"));
    // Frequencies move by up to 2.2e-7 Hz in a tighter re-solve, platform energies by 2e-8.
    t.columns = {{"mode", 0}, {"frequency_Hz", 4, 5e-6}, {"name", 0}, {"platform_energy", 4, 5e-7}, {"character", 0}};
    // Shapes are normalised to their largest component: a tighter re-solve moves them by up to
    // 1.3e-5; 2e-4 is about fifteen times that.
    for (int k = 0; k < 6; ++k) t.columns.push_back({std::string("shape_") + kAxes[k] + (k < 3 ? "_um" : "_urad"), 4, 2e-4});
    // Effective masses: up to 2.5e-5 kg and 3.3e-6 kg*m^2.
    for (int k = 0; k < 6; ++k)
      t.columns.push_back({std::string("meff_") + kAxes[k] + (k < 3 ? "_kg" : "_kg_m2"), 3, k < 3 ? 5e-4 : 5e-5});
    for (int k = 0; k < 6; ++k)
      t.columns.push_back({std::string("platform_meff_") + kAxes[k] + (k < 3 ? "_kg" : "_kg_m2"), 3, k < 3 ? 5e-4 : 5e-5});
    t.columns.push_back({"moving", 0});
    return t;
  }
  // The hexapod and the conditions, for plot titles.
  // The conditions of the analysis, for the plot titles (their second line names the hexapod).
  std::string conditionsTitle() const {
    return std::string(p_.payload ? config_.payloadLabel() : std::string("platform alone")) + ", elevation " +
           formatNumber(p_.elevation / kDeg) + " deg";
  }

  HexapodConfig config_;
  StaticOptions solver_;
  ModesParameters p_;
};

}  // namespace

ScenarioKind modesKind() {
  return {"modes",
          "natural frequencies, mode shapes, effective masses and frequency responses at the equilibrium of a command",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            ModesParameters p;
            p.pose = readOptionalPose(in);
            p.elevation = in.parameters.quantity("elevation_deg", Range::closed(0, 90));
            p.payload = in.parameters.choice("payload", {"on", "off"}) == "on";
            p.count = in.parameters.integer("modes", Range::closed(1, 1000));
            p.damping = in.parameters.choice("damping", {"modal", "stiffness_proportional"}) == "modal"
                            ? ModalDamping::Kind::kModal
                            : ModalDamping::Kind::kStiffnessProportional;
            YamlMap response = in.parameters.map("response");
            p.force_point = response.vector3("force_point_mm", Range::closed(-1e4, 1e4));
            p.min_frequency = response.quantity("min_frequency_Hz", Range::physical(1e-3, 1e6, "between 1 mHz and 1 MHz"));
            p.max_frequency = response.quantity("max_frequency_Hz", Range::physical(1e-3, 1e6, "between 1 mHz and 1 MHz"));
            p.points = response.integer("points", Range::closed(2, 100000));
            if (in.clean() && !(p.max_frequency > p.min_frequency))
              in.problem(response, "max_frequency_Hz", formatNumber(p.max_frequency) + " Hz",
                         "must be above min_frequency_Hz (" + formatNumber(p.min_frequency) + " Hz)");
            response.finish();
            return std::make_unique<ModesJob>(in.context.hexapod, in.context.solver, p);
          }};
}

}  // namespace hexbench::sim
