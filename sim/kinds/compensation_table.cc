// compensation_table: elevation look-up tables of pose offsets that cancel the structure's
// deflection, fitted as one polynomial in elevation per axis, checked through the compliant
// model, and applied to perturbed hexapods (sim/model/compensation.h).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "common/text.h"
#include "common/units.h"
#include "sim/report/progress.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/pose_input.h"
#include "sim/model/compensation.h"

namespace hexbench::sim {
namespace {

using units::kArcsec;
using units::kDeg;
using units::kUm;

constexpr const char* kTableAxes[6] = {"x", "y", "z", "u", "v", "w"};

struct TableParameters {
  NamedPose pose;
  double from = 0.0, to = 90.0 * kDeg, step = 5.0 * kDeg;  // rad
  bool payload = true;
  int max_order = 4, order = 3;
  bool harmonic = false;  // the table written: a harmonic series in elevation, else a polynomial
  double mass_percent = 5.0, com_mm = 10.0, stiffness_percent = 10.0;
};

// Offsets in the table's units: x, y, z in um, u, v, w in deg.
double tableUnit(int axis) { return axis < 3 ? kUm : kDeg; }

class CompensationTableJob : public ScenarioJob {
 public:
  CompensationTableJob(HexapodConfig config, StaticOptions solver, TableParameters p)
      : config_(std::move(config)), solver_(solver), p_(std::move(p)) {}

  ResultSet run() const override {
    ResultSet result;
    std::vector<double> elevations;
    for (int k = 0; p_.from + k * p_.step <= p_.to + 1e-9; ++k) elevations.push_back(std::min(p_.to, p_.from + k * p_.step));
    // The range's end is always computed, when the step does not reach it exactly.
    if (elevations.back() < p_.to - 1e-9) elevations.push_back(p_.to);
    // The offsets that cancel the deflection at each elevation: the compensated command read as
    // a pose for the rigid kinematics, minus the desired pose.
    std::vector<kinematics::Vector6d> offsets;
    ResultTable deflection;
    deflection.name = "deflection";
    deflection.title = "Deflection of the rigid command and the offset that cancels it, against elevation";
    deflection.columns = {{"elevation_deg", 2, 1e-9}};
    for (int k = 0; k < 6; ++k)
      deflection.columns.push_back({std::string("deflection_") + kinematics::kPoseAxisNames[std::size_t(k)] +
                                        std::string(units::poseAxisUnit(k).suffix), 5, 2e-9});  // residual 1.4e-10
    // The offsets come from compensated commands, known only to the compensation's tolerance (1 nm,
    // 0.001 arcsec = 2.8e-7 deg); a tighter re-solve moves them by up to 3.8e-5 um and 3.1e-9 deg,
    // and the fits and checks made of them by up to 1.5e-5 um and 4.3e-6 arcsec (4.7e-6 for the
    // checks). The tolerances are about ten times those.
    for (int k = 0; k < 6; ++k)
      deflection.columns.push_back({std::string("offset_") + kTableAxes[k] + (k < 3 ? "_um" : "_deg"), k < 3 ? 5 : 9,
                                    k < 3 ? 5e-4 : 5e-8});
    bool all = true;
    for (std::size_t i = 0; i < elevations.size(); ++i) {
      const double e = elevations[i];
      reportProgress(i, elevations.size());
      const CompliantModel model(config_, options(e));
      ModelWorkspace workspace(model, solver_);
      const kinematics::Pose desired = model.geometry().homePose() + p_.pose.offset;
      const StaticSolution rigid = workspace.solve(model.motorAngles(desired, true), desired);
      const CompensatedCommand c = compensate(workspace, desired);
      tally(result, workspace);
      std::vector<Cell> cells{Cell::of(e / kDeg)};
      if (!rigid.converged() || !c.converged) {
        all = false;
        offsets.push_back(kinematics::Vector6d::Constant(std::nan("")));
        for (int k = 0; k < 12; ++k) cells.push_back(Cell::of(std::nan("")));
        deflection.addRow(std::move(cells), "not converged: " + (c.converged ? rigid.message : c.message));
        continue;
      }
      const kinematics::Vector6d d = kinematics::poseError(rigid.pose, desired);
      const kinematics::Vector6d o = rigidPoseOf(model, c.motor_angles, desired) - desired;
      offsets.push_back(o);
      for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(d[k] / units::poseAxisUnit(k).to_si));
      for (int k = 0; k < 6; ++k) cells.push_back(Cell::of(o[k] / tableUnit(k)));
      deflection.addRow(std::move(cells));
    }
    deflection.notes = "The rigid command (rigid IK with the passive-spiral correction) of " + config_.posePointName() +
                       (p_.pose.offset.isZero() ? " at home" : " at the given pose") + ", " + payloadText() +
                       ": its deflection (reached minus desired, rotations as the rotation vector), and the offset that, "
                       "added to the commanded pose, makes the compliant model reach the desired one (the compensated "
                       "command's screw angles read back through the rigid kinematics).";
    result.tables.push_back(std::move(deflection));
    if (!all) {
      result.summary = "no table: some elevations did not converge";
      return result;
    }
    // Fits per axis in both bases: polynomials in elevation of orders 1..max, and harmonic series
    // of orders 1..max (as many as the elevations allow).
    std::vector<double> x, e_rad;
    for (double e : elevations) x.push_back(e / kDeg), e_rad.push_back(e);
    ResultTable fits;
    fits.name = "fit_residuals";
    fits.title = "Largest fit residual at the computed elevations, per basis, order and axis";
    fits.columns = {{"basis", 0}, {"order", 0}};
    for (int k = 0; k < 6; ++k)
      fits.columns.push_back({std::string(kTableAxes[k]) + std::string(units::poseAxisUnit(k).suffix), 6, k < 3 ? 2e-4 : 5e-5});
    std::array<Eigen::VectorXd, 6> table;
    const int max_harmonic = std::min(p_.max_order, int(elevations.size() - 1) / 2);
    for (const bool harmonic : {false, true}) {
      for (int n = 1; n <= (harmonic ? max_harmonic : p_.max_order); ++n) {
        std::vector<Cell> cells{Cell::of(std::string(harmonic ? "harmonic" : "power")), Cell::of(n)};
        for (int k = 0; k < 6; ++k) {
          std::vector<double> y;
          for (const kinematics::Vector6d& o : offsets) y.push_back(o[k] / tableUnit(k));
          const Eigen::VectorXd c = harmonic ? fitHarmonic(e_rad, y, n) : fitPolynomial(x, y, n);
          if (harmonic == p_.harmonic && n == p_.order) table[std::size_t(k)] = c;
          double worst = 0.0;
          for (std::size_t i = 0; i < x.size(); ++i)
            worst = std::max(worst, std::abs((harmonic ? evaluateHarmonic(c, e_rad[i]) : evaluatePolynomial(c, x[i])) - y[i]));
          cells.push_back(Cell::of(k < 3 ? worst : worst * kDeg / kArcsec));
        }
        fits.addRow(std::move(cells));
      }
    }
    fits.notes = "Per axis, least squares over the computed elevations: power, offset = sum c_i el^i with el in deg; "
                 "harmonic, offset = c0 + sum a_k cos(k el) + b_k sin(k el), the physics' own form (gravity in the base "
                 "frame is g (cos(el) h + sin(el) z) about the elevation axis, so a response linear in gravity is exactly "
                 "the first harmonic, and its residual is the structure's nonlinearity). x, y, z in um, u, v, w in deg "
                 "(shown here in arcsec). The table written (elevation_table.yaml) is the " +
                 std::string(p_.harmonic ? "harmonic" : "power") + " one of order " + std::to_string(p_.order) + ".";
    result.tables.push_back(std::move(fits));
    const auto offsetAt = [&](double elevation) {
      kinematics::Vector6d o;
      for (int k = 0; k < 6; ++k)
        o[k] = (p_.harmonic ? evaluateHarmonic(table[std::size_t(k)], elevation)
                            : evaluatePolynomial(table[std::size_t(k)], elevation / kDeg)) *
               tableUnit(k);
      return o;
    };
    // The table checked: pose + table(el) commanded through the compliant model, at the
    // computed elevations and halfway between them.
    ResultTable check;
    check.name = "table_check";
    check.title = "The order-" + std::to_string(p_.order) + " " + basisName() + " table commanded through the compliant model";
    check.columns = {{"elevation_deg", 2, 1e-9}, {"between_fitted", 0}, {"uncompensated_um", 4, 5e-9},
                     {"uncompensated_arcsec", 4, 2e-9}, {"with_table_um", 4, 5e-4}, {"with_table_arcsec", 4, 5e-5},
                     {"required_um", 4}, {"required_arcsec", 4}, {"meets_requirement", 0}};
    // What compensation may leave, of the load case the table is for (the tightest over the axes).
    const LoadCase load = loadCaseOf(p_.payload);
    const auto tightest = [&](Quantity q, int first) {
      double best = std::nan("");
      for (int k = first; k < first + 3; ++k)
        if (const Requirement* r = config_.requirements.find(q, load, k)) best = std::isnan(best) ? r->reported() : std::min(best, r->reported());
      return best;
    };
    const double required_um = tightest(Quantity::kCompensatedTranslation, 0),
                 required_arcsec = tightest(Quantity::kCompensatedRotation, 3);
    std::string plot_data;
    double worst_um = 0.0, worst_arcsec = 0.0;
    RequirementTally residuals("with the table", "elevations");
    for (std::size_t i = 0; i < elevations.size(); ++i) {
      for (const bool between : {false, true}) {
        if (between && i + 1 == elevations.size()) continue;
        const double e = between ? 0.5 * (elevations[i] + elevations[i + 1]) : elevations[i];
        const Residual r = residualWith(config_, e, offsetAt(e), result);
        worst_um = std::max(worst_um, r.with_um);
        worst_arcsec = std::max(worst_arcsec, r.with_arcsec);
        // Each component against its own axis's requirement.
        MoveVerdict verdict;
        checkCompensated(config_.requirements, load, r.with, verdict);
        const bool declared = verdict.declared();
        const bool meets = verdict.met();
        if (r.status == "ok") residuals.add(verdict, formatNumber(e / kDeg) + " deg elevation", load);
        check.addRow({Cell::of(e / kDeg), Cell::of(std::string(between ? "yes" : "no")), Cell::of(r.without_um),
                      Cell::of(r.without_arcsec), Cell::of(r.with_um), Cell::of(r.with_arcsec), Cell::of(required_um),
                      Cell::of(required_arcsec),
                      Cell::of(std::string(!declared ? kNoRequirement : r.status != "ok" ? "-" : meets ? "yes" : "no"))},
                     r.status);
      }
      char line[400];
      int at = std::snprintf(line, sizeof line, "%.9g", elevations[i] / kDeg);
      for (int k = 0; k < 6; ++k)
        at += std::snprintf(line + at, sizeof line - std::size_t(at), " %.9g %.9g", offsets[i][k] / tableUnit(k),
                            offsetAt(elevations[i])[k] / tableUnit(k));
      plot_data += std::string(line) + "\n";
    }
    check.notes = "Largest pose error over the axes: uncompensated is the rigid command alone; with_table adds the "
                  "table's offset to the commanded pose before the rigid IK. required_um and required_arcsec are what "
                  "compensation may leave (the tightest over the axes); meets_requirement checks each component against "
                  "its own axis's. " +
                  requirementsSentence(config_.requirements, {Quantity::kCompensatedTranslation, Quantity::kCompensatedRotation});
    result.tables.push_back(std::move(check));
    // How good is a table computed on the nominal hexapod when the hexapod is not the nominal one.
    result.tables.push_back(robustness(offsetAt, elevations, result));
    result.files.push_back({"elevation_table.yaml", tableYaml(table, offsets.size())});
    result.plots.push_back(plot(plot_data));
    char line[200];
    std::snprintf(line, sizeof line, "order-%d %s table: largest residual %.3g um and %.3g arcsec over %zu elevations and between",
                  p_.order, basisName().c_str(), worst_um, worst_arcsec, elevations.size());
    result.summary = line;
    residuals.appendTo(result.figures);
    if (residuals.empty()) {
      const std::string on = std::string(", ") + loadText(load) + ", with the table";
      result.figures.push_back(checkedFigure("largest translation left" + on, worst_um, "um", nullptr));
      result.figures.push_back(checkedFigure("largest rotation left" + on, worst_arcsec, "arcsec", nullptr));
    }
    return result;
  }

  Json inputs() const override {
    return {{"pose", poseJson(p_.pose)},
            {"elevation", {{"from_deg", p_.from / kDeg}, {"to_deg", p_.to / kDeg}, {"step_deg", p_.step / kDeg}}},
            {"payload", p_.payload},
            {"max_order", p_.max_order},
            {"order", p_.order},
            {"perturbations",
             {{"payload_mass_percent", p_.mass_percent}, {"payload_com_mm", p_.com_mm}, {"hinge_stiffness_percent", p_.stiffness_percent}}}};
  }

 private:
  struct Residual {
    double without_um = std::nan(""), without_arcsec = std::nan(""), with_um = std::nan(""), with_arcsec = std::nan("");
    kinematics::Vector6d with = kinematics::Vector6d::Constant(std::nan(""));  // the error with the table, SI
    std::string status = "ok";
  };

  ModelOptions options(double elevation) const {
    ModelOptions o;
    o.elevation = elevation;
    o.payload = p_.payload;
    return o;
  }
  std::string payloadText() const { return p_.payload ? config_.payloadLabel() : std::string("platform alone"); }
  std::string basisName() const { return p_.harmonic ? "harmonic" : "power"; }

  // The desired pose commanded by the rigid IK alone and with `offset` added, on `hexapod`.
  Residual residualWith(const HexapodConfig& hexapod, double elevation, const kinematics::Vector6d& offset,
                        ResultSet& result) const {
    const CompliantModel model(hexapod, options(elevation));
    ModelWorkspace workspace(model, solver_);
    const kinematics::Pose desired = model.geometry().homePose() + p_.pose.offset;
    const StaticSolution without = workspace.solve(model.motorAngles(desired, true), desired);
    const StaticSolution with = workspace.solve(model.motorAngles(desired + offset, true), desired);
    tally(result, workspace);
    Residual r;
    if (!without.converged() || !with.converged()) {
      r.status = "not converged: " + (with.converged() ? without.message : with.message);
      return r;
    }
    const kinematics::Vector6d a = kinematics::poseError(without.pose, desired), b = kinematics::poseError(with.pose, desired);
    r.without_um = a.head<3>().cwiseAbs().maxCoeff() / kUm;
    r.without_arcsec = a.tail<3>().cwiseAbs().maxCoeff() / kArcsec;
    r.with = b;
    r.with_um = b.head<3>().cwiseAbs().maxCoeff() / kUm;
    r.with_arcsec = b.tail<3>().cwiseAbs().maxCoeff() / kArcsec;
    return r;
  }

  template <typename OffsetAt>
  ResultTable robustness(const OffsetAt& offsetAt, const std::vector<double>& elevations, ResultSet& result) const {
    ResultTable t;
    t.name = "robustness";
    t.title = "The nominal table on hexapods that are not the nominal one";
    t.columns = {{"perturbation", 0}, {"worst_with_table_um", 4, 5e-4}, {"worst_with_table_arcsec", 4, 5e-5},
                 {"at_elevation_deg", 1, 1e-9}, {"worst_uncompensated_um", 4, 2e-9}};
    struct Case {
      std::string name;
      HexapodConfig hexapod;
    };
    std::vector<Case> cases;
    for (const double sign : {1.0, -1.0}) {
      const std::string pm = sign > 0 ? "+" : "-";
      HexapodConfig stiff = config_;
      const double factor = 1.0 + sign * p_.stiffness_percent / 100.0;
      stiff.changeEveryHinge([&](const hinge::HingeModel& h) {
        hinge::HingeModelParameters q = h.parameters();
        q.stiffness = q.stiffness.scaledPerCoordinate(hinge::Vector6d::Constant(factor));
        return hinge::HingeModel(q);
      });
      if (!p_.payload) {  // no payload to perturb
        cases.push_back({"hinge stiffness (all six terms) " + pm + formatNumber(p_.stiffness_percent) + " %", stiff});
        continue;
      }
      HexapodConfig mass = config_;
      mass.payload.mass *= 1.0 + sign * p_.mass_percent / 100.0;
      cases.push_back({"payload mass " + pm + formatNumber(p_.mass_percent) + " %", mass});
      for (int axis : {0, 2}) {
        HexapodConfig com = config_;
        com.payload.center_of_mass[axis] += sign * p_.com_mm * units::kMm;
        cases.push_back({std::string("payload centre of mass ") + (axis == 0 ? "x " : "z ") + pm + formatNumber(p_.com_mm) + " mm", com});
      }
      cases.push_back({"hinge stiffness (all six terms) " + pm + formatNumber(p_.stiffness_percent) + " %", stiff});
    }
    for (const Case& c : cases) {
      double worst_um = 0.0, worst_arcsec = 0.0, at = 0.0, raw = 0.0;
      std::string status = "ok";
      for (const double e : elevations) {
        const Residual r = residualWith(c.hexapod, e, offsetAt(e), result);
        if (r.status != "ok") {
          status = r.status;
          continue;
        }
        if (r.with_um > worst_um) {
          worst_um = r.with_um;
          at = e / kDeg;
        }
        worst_arcsec = std::max(worst_arcsec, r.with_arcsec);
        raw = std::max(raw, r.without_um);
      }
      if (status != "ok") worst_um = worst_arcsec = at = raw = std::nan("");
      t.addRow({Cell::of(c.name), Cell::of(worst_um), Cell::of(worst_arcsec), Cell::of(at), Cell::of(raw)}, status);
    }
    t.notes = "The order-" + std::to_string(p_.order) + " " + basisName() +
              " table computed on the nominal hexapod, commanded on a hexapod with one value changed, at every computed "
              "elevation: the largest remaining error, where it occurs, and the uncompensated error for scale. It tells "
              "how well the payload and hinges must be known for a model-based table to reach a given accuracy.";
    return t;
  }

  // A string for a double-quoted YAML scalar.
  static std::string yamlEscaped(const std::string& text) {
    std::string out;
    for (const char ch : text) {
      if (ch == '"' || ch == '\\') out += '\\';
      if (static_cast<unsigned char>(ch) >= 0x20) out += ch;
    }
    return out;
  }

  std::string tableYaml(const std::array<Eigen::VectorXd, 6>& table, std::size_t points) const {
    std::string text =
        "# Elevation look-up table of pose offsets from hexbench (kind compensation_table), order " + std::to_string(p_.order) +
        ", fitted to " + std::to_string(points) + " elevations from " + formatNumber(p_.from / kDeg) + " to " +
        formatNumber(p_.to / kDeg) + " deg, " + payloadText() + ".\n" +
        (p_.harmonic ? "# offset = c0 + sum_k a_k cos(k el) + b_k sin(k el), coefficients [c0, a1, b1, a2, b2, ...], el the\n"
                       "# elevation (its cosine and sine: the coefficients hold in any angle unit); x, y, z in um; u, v, w in deg.\n"
                     : "# offset = sum_i c_i * el^i with el the elevation in deg; x, y, z in um; u, v, w in deg.\n") +
        "# The offset is added to the commanded pose of " + config_.posePointName() +
        " before the rigid inverse kinematics: u, v, w to hexbench's alpha, beta, gamma, the angles of\n"
        "# R = Rz(gamma) Ry(beta) Rx(alpha) about the base's fixed x, y, z axes (eq. 4 of the paper).\n"
        "hexapod: \"" + yamlEscaped(config_.source) + "\"\n" +
        "pose_from_home: {x_mm: " + formatNumber(p_.pose.offset[0] / units::kMm, 17) + ", y_mm: " +
        formatNumber(p_.pose.offset[1] / units::kMm, 17) + ", z_mm: " + formatNumber(p_.pose.offset[2] / units::kMm, 17) +
        ", alpha_deg: " + formatNumber(p_.pose.offset[3] / kDeg, 17) + ", beta_deg: " + formatNumber(p_.pose.offset[4] / kDeg, 17) +
        ", gamma_deg: " + formatNumber(p_.pose.offset[5] / kDeg, 17) + "}\n" +
        "payload: " + (p_.payload ? "on" : "off") + "\n" + "basis: " + basisName() + "\n" + "order: " + std::to_string(p_.order) + "\n" +
        "elevation_range_deg: [" + formatNumber(p_.from / kDeg) + ", " + formatNumber(p_.to / kDeg) + "]\n" +
        "units: {elevation: deg, x: um, y: um, z: um, u: deg, v: deg, w: deg}\n" +
        (p_.harmonic ? "elevation_harmonics:\n" : "elevation_coeffs:\n");
    for (int k = 0; k < 6; ++k) {
      text += std::string("  ") + kTableAxes[k] + ": [";
      for (Eigen::Index i = 0; i < table[std::size_t(k)].size(); ++i)
        text += (i ? ", " : "") + formatNumber(table[std::size_t(k)][i], 17);
      text += "]\n";
    }
    return text;
  }

  Plot plot(const std::string& data) const {
    Plot p;
    p.name = "elevation_table";
    p.title = "Elevation table, " + payloadText() + ": offsets that cancel the deflection, computed (points) and the order-" +
              std::to_string(p_.order) + " " + basisName() + " fit (lines)";
    p.data = data;
    p.height = 900;
    std::string script = "set multiplot layout 2,1 title TITLE\nset grid\nset xlabel 'elevation (deg)'\nset key inside top right\n"
                         "set lmargin 12\nset xrange [" + formatNumber(p_.from / kDeg) + ":" + formatNumber(p_.to / kDeg) +
                         "]\nset title 'translations'\nset ylabel 'offset (um)'\nplot ";
    const char* colours[6] = {"#0072B2", "#E69F00", "#009E73", "#0072B2", "#E69F00", "#009E73"};
    for (int k = 0; k < 3; ++k)
      script += std::string(k ? ", " : "") + "'DATA' using 1:" + std::to_string(2 + 2 * k) + " with points pt 7 lc rgb '" +
                colours[k] + "' title '" + kTableAxes[k] + "', '' using 1:" + std::to_string(3 + 2 * k) +
                " with lines lc rgb '" + colours[k] + "' notitle";
    script += "\nset title 'rotations'\nset ylabel 'offset (arcsec)'\nplot ";
    for (int k = 3; k < 6; ++k)
      script += std::string(k > 3 ? ", " : "") + "'DATA' using 1:($" + std::to_string(2 + 2 * k) + "*3600) with points pt 7 lc rgb '" +
                colours[k] + "' title '" + kTableAxes[k] + " (" + kinematics::kPoseAxisNames[std::size_t(k)] + ")', '' using 1:($" + std::to_string(3 + 2 * k) +
                "*3600) with lines lc rgb '" + colours[k] + "' notitle";
    p.script = script + "\nunset multiplot\n";
    return p;
  }

  HexapodConfig config_;
  StaticOptions solver_;
  TableParameters p_;
};

}  // namespace

ScenarioKind compensationTableKind() {
  return {"compensation_table",
          "elevation look-up table of pose offsets that cancel the deflection: polynomial fits per axis, checked through "
          "the compliant model, and the nominal table on perturbed hexapods",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            TableParameters p;
            p.pose = readOptionalPose(in);
            YamlMap elevation = in.parameters.map("elevation");
            p.from = elevation.quantity("from_deg", Range::closed(0, 90));
            p.to = elevation.quantity("to_deg", Range::closed(0, 90));
            p.step = elevation.quantity("step_deg", Range::closed(0.1, 90));
            if (in.clean() && !(p.to > p.from))
              in.problem(elevation, "to_deg", formatNumber(p.to / kDeg) + " deg",
                         "must be above from_deg (" + formatNumber(p.from / kDeg) + " deg)");
            elevation.finish();
            p.payload = in.parameters.choice("payload", {"on", "off"}) == "on";
            p.max_order = in.parameters.integer("max_order", Range::closed(1, 8));
            p.order = in.parameters.integer("order", Range::closed(1, 8));
            p.harmonic = in.parameters.has("basis") && in.parameters.choice("basis", {"power", "harmonic"}) == "harmonic";
            if (in.clean() && p.order > p.max_order)
              in.problem(in.parameters, "order", std::to_string(p.order), "must be at most max_order (" + std::to_string(p.max_order) + ")");
            int points = in.clean() ? int(std::floor((p.to - p.from) / p.step + 1e-9)) + 1 : 0;
            if (in.clean() && p.from + (points - 1) * p.step < p.to - 1e-9) ++points;  // the end is added
            if (in.clean() && points <= p.max_order)
              in.problem(in.parameters, "max_order", std::to_string(p.max_order),
                         "needs more elevations than its order: the range gives " + std::to_string(points));
            if (in.clean() && p.harmonic && points <= 2 * p.order + 1)
              in.problem(in.parameters, "order", std::to_string(p.order),
                         "a harmonic table of this order has " + std::to_string(2 * p.order + 1) +
                             " coefficients per axis and needs more elevations: the range gives " + std::to_string(points));
            YamlMap perturbations = in.parameters.map("perturbations");
            // The payload's perturbations need the payload on; without it they would change nothing.
            if (p.payload) {
              p.mass_percent = perturbations.quantity("payload_mass_percent", Range::physical(0.01, 50, "between 0.01 and 50 percent"));
              p.com_mm = perturbations.quantity("payload_com_mm", Range::physical(1e-3, 1000, "between 1 um and 1 m")) / units::kMm;
            } else {
              p.mass_percent = p.com_mm = 0.0;
              for (const char* key : {"payload_mass_percent", "payload_com_mm"})
                if (perturbations.has(key)) {
                  perturbations.claim(key);
                  in.problem(perturbations, key, "", "the payload is off (payload: off): leave this out");
                }
            }
            p.stiffness_percent = perturbations.quantity("hinge_stiffness_percent", Range::physical(0.01, 50, "between 0.01 and 50 percent"));
            perturbations.finish();
            return std::make_unique<CompensationTableJob>(in.context.hexapod, in.context.solver, p);
          }};
}

}  // namespace hexbench::sim
