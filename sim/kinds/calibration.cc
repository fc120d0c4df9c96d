// calibration, measurement_simulation and measurement_plan: the model fitted to what was measured
// on a built hexapod, measurements of a hexapod drawn "as built" from tolerances, and the
// measurements worth taking (sim/calibration/calibration.h; inputs calibration_input.h).
//
// Tests: tests/sim/kinds/calibration_kinds_test.cc (the kinds end to end, every refusal),
//  tests/sim/calibration/calibration_test.cc (the fit on synthetic truths).
#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <sstream>

#include "common/config_error.h"
#include "common/random.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/limits.h"
#include "hexbench_revision.h"
#include "sim/calibration/calibration.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/hexapod_variation.h"
#include "sim/kinds/calibration_input.h"
#include "sim/kinds/key_distributions.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/pose_input.h"
#include "sim/model/modal.h"
#include "sim/report/plot.h"

namespace hexbench::sim {
namespace {

using calibration::Measurement;
using calibration::MeasurementKind;
using calibration::Parameter;
using calibration::Predictor;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- shared by the kinds ----

// A component's unit in the tables, and its factor from SI.
std::pair<std::string, double> componentUnit(const Measurement& m, int component) {
  switch (m.kind) {
    case MeasurementKind::kPose: return component < 3 ? std::make_pair("µm", units::kUm) : std::make_pair("arcsec", units::kArcsec);
    case MeasurementKind::kPoints:
    case MeasurementKind::kPush: return {"µm", units::kUm};
    case MeasurementKind::kFrequency: return {"Hz", 1.0};
  }
  return {"", 1.0};
}

// The stacked residuals "measured − model", NaN for the measurements whose prediction failed.
Eigen::VectorXd residualsOf(const Predictor& predictor, const calibration::Prediction& p) {
  if (p.failed.empty()) return Eigen::VectorXd::Constant(predictor.offsets().back(), kNaN);
  return predictor.residual(p);
}

// Each frequency row's mode checked at the nominal hexapod in its condition: a name resolved to
// its number (refused when no mode or several have it), a number refused beyond the model's modes,
// and a mode within 1 % of its neighbour refused (which of the two a measured frequency is cannot
// be told, and the derivative of one of a near-double pair is not that of a single mode). Bad
// input is a ConfigError; a nominal equilibrium that does not converge is said in the returned text.
std::string checkModes(std::vector<Measurement>& rows, const std::vector<std::string>& names, const HexapodConfig& config,
                       const StaticOptions& solver) {
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Measurement& m = rows[i];
    if (m.kind != MeasurementKind::kFrequency) continue;
    const std::string name = i < names.size() ? names[i] : "";
    const std::size_t colon = m.where.rfind(':');
    const auto refuse = [&](const std::string& value, const std::string& why) {
      throw ConfigError({{colon == std::string::npos ? m.where : m.where.substr(0, colon),
                          colon == std::string::npos ? 0 : std::atoi(m.where.substr(colon + 1).c_str()), 0, "mode", value,
                          why}});
    };
    ModelOptions options;
    options.elevation = m.elevation;
    options.payload = m.payload;
    const CompliantModel model(config, options);
    ModelWorkspace w(model, solver);
    const StaticSolution s = w.solve(m.motor_angles, m.guess);
    if (!s.converged()) return (m.where.empty() ? m.id : m.where) + ": the nominal equilibrium did not converge: " + s.message;
    ModalAnalysis modal;
    try {
      modal = modalAnalysis(w.linearize(), model.geometry().characteristicLength());
    } catch (const std::runtime_error& e) {
      return (m.where.empty() ? m.id : m.where) + ": no modes at the nominal equilibrium: " + e.what();
    }
    const int count = int(modal.modes.size());
    if (!name.empty()) {
      std::vector<int> found;
      std::string known;
      for (int k = 0; k < count; ++k) {
        if (modal.modes[std::size_t(k)].name == name) found.push_back(k);
        if (k < 12) known += (k ? "; " : "") + std::to_string(k + 1) + " " + modal.modes[std::size_t(k)].name;
      }
      if (found.empty()) refuse(name, "the nominal hexapod has no mode of this name in this condition (its lowest: " + known + ")");
      if (found.size() > 1)
        refuse(name, "names " + std::to_string(found.size()) + " modes of the nominal hexapod here (" + known +
                         "): give the mode's number");
      m.mode = found.front();
    }
    const std::string shown = name.empty() ? std::to_string(m.mode + 1) : name;
    if (m.mode >= count) refuse(shown, "the model has " + std::to_string(count) + " modes");
    for (int k : {m.mode - 1, m.mode + 1}) {
      if (k < 0 || k >= count) continue;
      const double f = modal.modes[std::size_t(m.mode)].frequency, g = modal.modes[std::size_t(k)].frequency;
      if (std::abs(f - g) < 0.01 * f)
        refuse(shown, "mode " + std::to_string(m.mode + 1) + " (" + formatNumber(f, 4) + " Hz) is within 1 % of mode " +
                          std::to_string(k + 1) + " (" + formatNumber(g, 4) +
                          " Hz) at the nominal hexapod: a measured frequency cannot be told to be the one or the other");
    }
  }
  return "";
}

std::string nowUtc() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

// ---- calibration ----

struct CalibrationParameters {
  IdentifiedParameters identified;
  MeasurementFile file;
  calibration::FitOptions fit;
  std::vector<bool> held_out;  // per row
  std::string hold_out_rule = "none";
};

class CalibrationJob : public ScenarioJob {
 public:
  CalibrationJob(ScenarioContext context, CalibrationParameters p) : context_(std::move(context)), p_(std::move(p)) {}

  ResultSet run() const override {
    ResultSet result;
    const std::vector<Parameter>& parameters = p_.identified.parameters;
    std::vector<Measurement> rows = p_.file.rows;
    if (const std::string failed = checkModes(rows, p_.file.mode_names, context_.hexapod, context_.solver); !failed.empty()) {
      result.solves = result.failed_solves = 1;
      result.summary = failed;
      return result;
    }
    std::vector<int> fit_rows, held_rows;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      rows[i].held_out = p_.held_out[i];
      (p_.held_out[i] ? held_rows : fit_rows).push_back(int(i));
    }
    const Predictor all(builderOf(p_.identified.tree, parameters, context_.hexapod.source), parameters, rows, context_.solver);
    const Predictor fitted = all.subset(fit_rows);
    // Fewer measured numbers than parameters: said as bad input, with what the data can tell.
    if (fitted.offsets().back() < int(parameters.size())) {
      const calibration::Prediction at = fitted.predict(fitted.priorMean(), true);
      std::string report;
      if (at.ok()) {
        const calibration::Identifiability id =
            calibration::identifiability(at.jacobian, fitted.sigma(), parameters, p_.fit.threshold);
        report = "; the singular values of the scaled Jacobian:";
        for (Eigen::Index k = 0; k < id.singular_values.size(); ++k) report += " " + formatNumber(id.singular_values[k], 3);
        report += " (" + std::to_string(id.identified) + " at or above the threshold " + formatNumber(p_.fit.threshold) + ")";
      }
      const std::size_t colon = p_.identified.where.rfind(':');
      throw ConfigError({{p_.identified.where.substr(0, colon), std::atoi(p_.identified.where.substr(colon + 1).c_str()), 0,
                          "identify", std::to_string(parameters.size()) + " parameters",
                          std::to_string(fitted.offsets().back()) + " measured numbers in the fit identify at most " +
                              std::to_string(fitted.offsets().back()) + " combinations of the " +
                              std::to_string(parameters.size()) +
                              " parameters: measure more, or identify fewer (group: one for a shared factor)" + report}});
    }
    const calibration::FitResult r = calibration::fit(fitted, p_.fit);
    result.solves = 1;
    const calibration::Prediction before = all.predict(all.priorMean(), false);
    const calibration::Prediction after = r.converged ? all.predict(r.estimate, false) : calibration::Prediction{};
    const Eigen::VectorXd res_before = residualsOf(all, before);
    const Eigen::VectorXd res_after = r.converged && after.ok() ? residualsOf(all, after) : Eigen::VectorXd::Constant(all.offsets().back(), kNaN);
    std::string status = r.converged ? "ok" : "the fit did not converge: " + r.message;
    if (!r.converged) result.failed_solves = 1;
    // Measurements whose prediction failed (at the prior mean, or at the estimate): no numbers,
    // counted as failed solves, each said in its rows.
    std::vector<std::string> row_status(rows.size());
    for (const calibration::Prediction* p : {&before, &after}) {
      if (p->failed.empty()) continue;
      for (std::size_t i = 0; i < rows.size(); ++i)
        if (p->failed[i]) {
          ++result.failed_solves;
          row_status[i] = std::string(p == &before ? "the nominal model" : "the calibrated model") + " did not solve it";
        }
    }
    for (const std::string& f : before.failures) result.summary += (result.summary.empty() ? "" : "; ") + f;
    result.tables.push_back(parameterTable(r, status));
    result.tables.push_back(singularValueTable(r.identifiability));
    result.tables.push_back(correlationTable(r, status));
    result.tables.push_back(residualTable(all, res_before, res_after, status, row_status));
    result.tables.push_back(validationTable(all, res_before, res_after, status));
    result.plots.push_back(residualPlot(all, res_before, res_after));
    result.plots.push_back(singularValuePlot(r.identifiability));
    if (r.converged) result.plots.push_back(correlationPlot(r));
    if (r.converged && after.ok()) result.files.push_back({"calibrated_hexapod.yaml", calibratedFile(r)});
    const calibration::Identifiability& id = r.identifiability;
    const double fit_after = rmsOver(all, res_after, false);
    const std::string misfit =
        r.converged && fit_after > 3.0
            ? "; the fit leaves " + formatNumber(fit_after, 3) +
                  " σ (RMS), far above the noise: a measurement, its σ or the model is wrong (the residuals table)"
            : "";
    const std::string failures = result.summary;
    result.summary = !r.converged ? "the fit did not converge: " + r.message
                                  : std::to_string(parameters.size()) + " parameters, " + std::to_string(id.identified) +
                                        " directions identified, " + std::to_string(id.unseen.size()) +
                                        " held at the prior; fit residual rms " +
                                        formatNumber(rmsOver(all, res_before, false), 3) + " → " +
                                        formatNumber(rmsOver(all, res_after, false), 3) + " σ" +
                                        (held_rows.empty() ? "" : ", held out " + formatNumber(rmsOver(all, res_before, true), 3) +
                                                                     " → " + formatNumber(rmsOver(all, res_after, true), 3) + " σ") +
                                        misfit;
    if (!failures.empty()) result.summary += "; " + failures;
    if (!misfit.empty())
      for (std::string& st : result.tables[4].status)
        if (st == "ok") st = "the fit leaves residuals far above their σ";
    return result;
  }

  Json inputs() const override {
    Json parameters = Json::array();
    for (const Parameter& p : p_.identified.parameters)
      parameters.push_back({{"name", p.name}, {"paths", p.paths}, {"factor", p.factor}, {"unit", p.unit},
                            {"prior_mean", p.prior_mean}, {"prior_sigma", p.prior_sigma}});
    return {{"measurements", p_.file.path},
            {"measurements_sha256", p_.file.sha256},
            {"rows", p_.file.rows.size()},
            {"identify", parameters},
            {"threshold", p_.fit.threshold},
            {"robust_loss", p_.fit.loss == calibration::RobustLoss::kNone    ? "none"
                            : p_.fit.loss == calibration::RobustLoss::kHuber ? "huber"
                                                                             : "cauchy"},
            {"loss_scale_sigma", p_.fit.loss_scale},
            {"max_iterations", p_.fit.max_iterations},
            {"hold_out", p_.hold_out_rule}};
  }

 private:
  // RMS of the residuals in σ over the fit's rows or the held-out ones.
  static double rmsOver(const Predictor& all, const Eigen::VectorXd& residual, bool held_out) {
    double sum = 0.0;
    int n = 0;
    const Eigen::VectorXd sigma = all.sigma();
    for (std::size_t i = 0; i < all.measurements().size(); ++i) {
      if (all.measurements()[i].held_out != held_out) continue;
      for (int c = 0; c < all.measurements()[i].size(); ++c) {
        const double z = residual[all.offsets()[i] + c] / sigma[all.offsets()[i] + c];
        if (!std::isfinite(z)) continue;  // a failed prediction, counted as such
        sum += z * z;
        ++n;
      }
    }
    return n > 0 ? std::sqrt(sum / n) : kNaN;
  }

  ResultTable parameterTable(const calibration::FitResult& r, const std::string& status) const {
    ResultTable t;
    t.name = "parameters";
    t.title = "Calibrated parameters";
    t.columns = {{"parameter", 0}, {"unit", 0},  {"prior_mean", 6},       {"prior_sigma", 6}, {"estimate", 6},
                 {"sigma", 6},     {"ci95_low", 6}, {"ci95_high", 6}, {"shift_in_prior_sigma", 3}, {"sigma_over_prior", 3}};
    const Eigen::VectorXd s = r.sigma();
    for (std::size_t k = 0; k < p_.identified.parameters.size(); ++k) {
      const Parameter& p = p_.identified.parameters[k];
      const Eigen::Index i = Eigen::Index(k);
      const double e = r.converged ? r.estimate[i] : kNaN, sigma = r.converged ? s[i] : kNaN;
      t.addRow({Cell::of(p.name), Cell::of(p.factor ? std::string("factor") : p.unit.empty() ? std::string("-") : p.unit),
                Cell::of(p.prior_mean), Cell::of(p.prior_sigma), Cell::of(e), Cell::of(sigma), Cell::of(e - 1.96 * sigma),
                Cell::of(e + 1.96 * sigma), Cell::of((e - p.prior_mean) / p.prior_sigma), Cell::of(sigma / p.prior_sigma)},
               status);
    }
    // What improved and what stays unknown, in words: the parameters the data told to better
    // than half their prior σ, and those they did not.
    std::string told, unknown;
    int told_count = 0, unknown_count = 0;
    for (std::size_t k = 0; k < p_.identified.parameters.size() && r.converged; ++k) {
      const Parameter& p = p_.identified.parameters[k];
      const double ratio = s[Eigen::Index(k)] / p.prior_sigma;
      std::string& list = ratio < 0.5 ? told : unknown;
      int& count = ratio < 0.5 ? told_count : unknown_count;
      if (++count <= 8)
        list += (list.empty() ? "" : ", ") + p.name + (ratio < 0.5 ? " (to " + formatNumber(100.0 * ratio, 2) + " % of its prior)" : "");
      else if (count == 9)
        list += " and more";
    }
    t.notes = (r.converged ? "Told by the measurements (σ below half the prior): " +
                                 (told.empty() ? std::string("none") : told) + ". Still unknown (σ at half the prior or more): " +
                                 (unknown.empty() ? std::string("none") : unknown) + ". "
                           : std::string()) +
              "Estimates with their σ from Ceres' covariance in the identified directions and the prior's in the "
              "directions held at it (singular_values); ci95 is estimate ± 1.96 σ. A factor multiplies every value its "
              "key path addresses.";
    return t;
  }

  ResultTable singularValueTable(const calibration::Identifiability& id) const {
    ResultTable t;
    t.name = "singular_values";
    t.title = "What the measurements can see: singular values of the scaled Jacobian";
    t.columns = {{"direction", 0}, {"singular_value", 6}, {"identified", 0}, {"parameters", 0}};
    std::size_t unseen = 0;
    for (Eigen::Index k = 0; k < id.singular_values.size(); ++k) {
      const bool seen = id.singular_values[k] >= id.threshold;
      t.addRow({Cell::of(int(k + 1)), Cell::of(id.singular_values[k]), Cell::of(std::string(seen ? "yes" : "no: held at the prior")),
                Cell::of(seen ? calibration::describeDirection(id.directions.col(k), p_.identified.parameters) : id.unseen[unseen++])});
    }
    t.notes = "The Jacobian of the measurements in their σ with respect to the parameters in their prior σ, at the prior "
              "mean. A singular value s means the data tell the direction to about 1/s of its prior σ; below the threshold "
              "(" + formatNumber(id.threshold) + ") a direction is held at its prior and not fitted to noise. " +
              std::to_string(id.measured_numbers) + " measured numbers in the fit.";
    return t;
  }

  ResultTable correlationTable(const calibration::FitResult& r, const std::string& status) const {
    ResultTable t;
    t.name = "correlation";
    t.title = "Correlation of the estimates";
    t.columns = {{"parameter", 0}};
    const std::size_t n = p_.identified.parameters.size();
    for (std::size_t k = 0; k < n; ++k) t.columns.push_back({"p" + std::to_string(k + 1), 3});
    const Eigen::MatrixXd c = r.correlation();
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<Cell> cells{Cell::of(std::to_string(i + 1) + " " + p_.identified.parameters[i].name)};
      for (std::size_t j = 0; j < n; ++j) cells.push_back(Cell::of(r.converged ? c(Eigen::Index(i), Eigen::Index(j)) : kNaN));
      t.addRow(cells, status);
    }
    t.in_report = n <= 12;
    return t;
  }

  ResultTable residualTable(const Predictor& all, const Eigen::VectorXd& before, const Eigen::VectorXd& after,
                            const std::string& status, const std::vector<std::string>& row_status) const {
    ResultTable t;
    t.name = "residuals";
    t.title = "Residuals (measured − model) before and after the fit";
    t.columns = {{"measurement", 0}, {"where", 0},    {"type", 0},    {"set", 0},          {"component", 0}, {"unit", 0},
                 {"sigma", 6},       {"before", 6},   {"after", 6},   {"before_in_sigma", 3}, {"after_in_sigma", 3}};
    const Eigen::VectorXd sigma = all.sigma();
    for (std::size_t i = 0; i < all.measurements().size(); ++i) {
      const Measurement& m = all.measurements()[i];
      const std::vector<std::string> names = m.componentNames();
      for (int c = 0; c < m.size(); ++c) {
        const int at = all.offsets()[i] + c;
        const auto [unit, factor] = componentUnit(m, c);
        t.addRow({Cell::of(m.id), Cell::of(m.where), Cell::of(std::string(calibration::nameOf(m.kind))),
                  Cell::of(std::string(m.held_out ? "held out" : "fit")), Cell::of(names[std::size_t(c)]), Cell::of(unit),
                  Cell::of(sigma[at] / factor), Cell::of(before[at] / factor), Cell::of(after[at] / factor),
                  Cell::of(before[at] / sigma[at]), Cell::of(after[at] / sigma[at])},
                 row_status[i].empty() ? status : row_status[i]);
      }
    }
    t.worst_by = "after_in_sigma";
    return t;
  }

  ResultTable validationTable(const Predictor& all, const Eigen::VectorXd& before, const Eigen::VectorXd& after,
                              const std::string& status) const {
    ResultTable t;
    t.name = "validation";
    t.title = "The fit and the measurements held out of it";
    t.columns = {{"set", 0}, {"measurements", 0}, {"rms_before_in_sigma", 3}, {"rms_after_in_sigma", 3},
                 {"rms_position_before_um", 4}, {"rms_position_after_um", 4}};
    for (bool held : {false, true}) {
      int count = 0;
      double p_before = 0.0, p_after = 0.0;
      int positions = 0;
      for (std::size_t i = 0; i < all.measurements().size(); ++i) {
        const Measurement& m = all.measurements()[i];
        if (m.held_out != held) continue;
        ++count;
        if (m.kind == MeasurementKind::kFrequency) continue;
        for (int c = 0; c < m.size(); ++c) {
          if (m.kind == MeasurementKind::kPose && c >= 3) continue;
          p_before += std::pow(before[all.offsets()[i] + c], 2);
          p_after += std::pow(after[all.offsets()[i] + c], 2);
          ++positions;
        }
      }
      const double rb = positions ? std::sqrt(p_before / positions) / units::kUm : kNaN;
      const double ra = positions ? std::sqrt(p_after / positions) / units::kUm : kNaN;
      t.addRow({Cell::of(std::string(held ? "held out" : "fit")), Cell::of(count), Cell::of(count ? rmsOver(all, before, held) : kNaN),
                Cell::of(count ? rmsOver(all, after, held) : kNaN), Cell::of(rb), Cell::of(ra)},
               count == 0 ? "none held out (hold_out)" : status);
    }
    t.notes = "RMS of the residuals in their σ (1 is the noise level) and of the position components alone (poses, "
              "tracker points, pushes) in µm. Held out by the scenario's hold_out: " + p_.hold_out_rule + ".";
    return t;
  }

  Plot residualPlot(const Predictor& all, const Eigen::VectorXd& before, const Eigen::VectorXd& after) const {
    Plot plot;
    plot.name = "residuals";
    plot.title = "Residuals before and after the fit";
    const Eigen::VectorXd sigma = all.sigma();
    std::ostringstream data;
    for (int pass = 0; pass < 3; ++pass) {
      for (std::size_t i = 0; i < all.measurements().size(); ++i) {
        const Measurement& m = all.measurements()[i];
        if ((pass == 2) != m.held_out) continue;
        for (int c = 0; c < m.size(); ++c) {
          const int at = all.offsets()[i] + c;
          const double v = (pass == 0 ? before[at] : after[at]) / sigma[at];
          if (std::isfinite(v)) data << at + 1 << " " << v << "\n";
        }
      }
      data << "\n\n";
    }
    plot.data = data.str();
    plot.script = "set title TITLE\nset xlabel 'measured number (in file order)'\nset ylabel 'residual / sigma'\n"
                  "set logscale y\nset format y '%g'\nset grid ytics\nset key outside bottom center horizontal\n"
                  "plot 'DATA' index 0 using 1:(abs($2)) with points pt 7 ps 0.5 lc " + gnuplotColour(kPlotGrey) +
                  " title 'before (nominal model)', 'DATA' index 1 using 1:(abs($2)) with points pt 7 ps 0.6 lc " +
                  gnuplotColour(kPlotColours[0]) + " title 'after, in the fit', 'DATA' index 2 using 1:(abs($2)) with points pt 9 ps 0.8 lc " +
                  gnuplotColour(kPlotColours[1]) + " title 'after, held out', 1 with lines dt 2 lc " +
                  gnuplotColour(kPlotColours[3]) + " title 'noise level (1 sigma)'\n";
    return plot;
  }

  Plot singularValuePlot(const calibration::Identifiability& id) const {
    Plot plot;
    plot.name = "singular_values";
    plot.title = "Singular values of the scaled Jacobian";
    std::ostringstream data;
    for (Eigen::Index k = 0; k < id.singular_values.size(); ++k)
      data << k + 1 << " " << std::max(id.singular_values[k], 1e-12) << " " << (id.singular_values[k] >= id.threshold ? 1 : 0) << "\n";
    plot.data = data.str();
    plot.script = "set title TITLE\nset xlabel 'direction'\nset ylabel 'singular value'\nset logscale y\nset format y '%g'\n"
                  "set grid ytics\nset style fill solid 0.8\nset boxwidth 0.7\nset key top right\n"
                  "plot 'DATA' using 1:($3 > 0 ? $2 : 1/0) with boxes lc " + gnuplotColour(kPlotColours[0]) +
                  " title 'identified', 'DATA' using 1:($3 > 0 ? 1/0 : $2) with boxes lc " + gnuplotColour(kPlotGrey) +
                  " title 'held at the prior', " + formatNumber(id.threshold) + " with lines dt 2 lc " +
                  gnuplotColour(kPlotColours[3]) + " title 'threshold'\n";
    return plot;
  }

  Plot correlationPlot(const calibration::FitResult& r) const {
    Plot plot;
    plot.name = "correlation";
    plot.title = "Correlation of the estimates";
    const Eigen::MatrixXd c = r.correlation();
    std::ostringstream data;
    for (Eigen::Index i = 0; i < c.rows(); ++i)
      for (Eigen::Index j = 0; j < c.cols(); ++j) data << j + 1 << " " << i + 1 << " " << c(i, j) << (j + 1 == c.cols() ? "\n\n" : "\n");
    plot.data = data.str();
    plot.width = plot.height = 900;
    plot.script = "set title TITLE\nset xlabel 'parameter (the parameters table)'\nset ylabel 'parameter'\n"
                  "set cbrange [-1:1]\nset palette defined (-1 '#0072B2', 0 '#FFFFFF', 1 '#D55E00')\nset size ratio -1\n"
                  "set xrange [0.5:" + std::to_string(c.cols()) + ".5]\nset yrange [" + std::to_string(c.rows()) + ".5:0.5]\n"
                  "plot 'DATA' using 1:2:3 with image notitle\n";
    return plot;
  }

  std::string calibratedFile(const calibration::FitResult& r) const {
    YAML::Node tree = treeWith(p_.identified.tree, p_.identified.parameters, r.estimate);
    YAML::Emitter out;
    out << tree;
    std::ostringstream head;
    head << "# A hexapod calibrated by hexbench " << HEXBENCH_VERSION << " (build " << HEXBENCH_GIT_REVISION << ") on "
         << nowUtc() << "\n"
         << "# scenario: " << context_.source << "\n"
         << "# from: " << context_.hexapod.source << "\n"
         << "# measurements: " << p_.file.path << " (SHA-256 " << p_.file.sha256 << ", " << p_.file.rows.size() << " rows, hold_out "
         << p_.hold_out_rule << ")\n"
         << "# " << r.identifiability.identified << " of " << p_.identified.parameters.size()
         << " directions identified; the others are at their prior mean. Estimates (σ):\n";
    const Eigen::VectorXd s = r.sigma();
    for (std::size_t k = 0; k < p_.identified.parameters.size(); ++k)
      head << "#   " << p_.identified.parameters[k].name << " = " << formatNumber(r.estimate[Eigen::Index(k)], 9) << " ("
           << formatNumber(s[Eigen::Index(k)], 3) << ")\n";
    return head.str() + out.c_str() + "\n";
  }

  ScenarioContext context_;
  CalibrationParameters p_;
};

calibration::FitOptions readFitOptions(KindInput& in) {
  calibration::FitOptions o;
  o.threshold = in.parameters.optionalQuantity("threshold", Range::physical(1e-6, 1e3, "a singular value between 1e-6 and 1000"))
                    .value_or(1.0);
  o.max_iterations = in.parameters.has("max_iterations") ? in.parameters.integer("max_iterations", Range::closed(1, 1000)) : 50;
  if (in.parameters.has("robust_loss")) {
    YamlMap loss = in.parameters.map("robust_loss");
    const std::string type = loss.choice("type", {"none", "huber", "cauchy"});
    o.loss = type == "huber" ? calibration::RobustLoss::kHuber : type == "cauchy" ? calibration::RobustLoss::kCauchy : calibration::RobustLoss::kNone;
    o.loss_scale = loss.optionalQuantity("scale_sigma", Range::physical(0.1, 100, "between 0.1 and 100 sigma")).value_or(3.0);
    if (type == "none" && loss.has("scale_sigma"))
      in.problem(loss, "scale_sigma", formatNumber(o.loss_scale), "is the scale of a robust loss, and type is none");
    loss.finish();
  }
  return o;
}

std::unique_ptr<ScenarioJob> readCalibration(KindInput& in) {
  CalibrationParameters p;
  const std::vector<Eigen::Vector3d> targets = readTargets(in);
  std::optional<IdentifiedParameters> identified = readIdentified(in, "identify");
  std::optional<MeasurementFile> file = readMeasurementFile(in, in.parameters, "measurements", targets);
  p.fit = readFitOptions(in);
  if (!identified || !file) return nullptr;
  p.identified = std::move(*identified);
  p.file = std::move(*file);
  if (!targets.empty() && std::none_of(p.file.rows.begin(), p.file.rows.end(),
                                       [](const Measurement& m) { return m.kind == MeasurementKind::kPoints; }))
    in.problem(in.parameters, "targets_mm", std::to_string(targets.size()) + " targets",
               "are read by points rows only, and " + p.file.path + " has none");
  p.held_out.assign(p.file.rows.size(), false);
  if (in.parameters.has("hold_out")) {
    YamlMap hold = in.parameters.map("hold_out");
    if (hold.has("every")) {
      const int every = hold.integer("every", Range::closed(2, 1e6));
      for (std::size_t i = 0; i < p.held_out.size(); ++i) p.held_out[i] = every > 1 && (i + 1) % std::size_t(every) == 0;
      p.hold_out_rule = "every " + std::to_string(every) + "th measurement";
    }
    if (hold.has("ids")) {
      std::vector<std::string> ids = hold.textList("ids");
      for (const std::string& id : ids) {
        bool found = false;
        for (std::size_t i = 0; i < p.file.rows.size(); ++i)
          if (p.file.rows[i].id == id) p.held_out[i] = found = true;
        if (!found) in.problem(hold, "ids", id, "no measurement has this id in " + p.file.path);
      }
      std::string listed;
      for (const std::string& id : ids) listed += (listed.empty() ? "" : ", ") + id;
      p.hold_out_rule = (p.hold_out_rule == "none" ? "" : p.hold_out_rule + " and ") + "the ids " + listed;
    }
    if (!hold.has("every") && !hold.has("ids")) in.problem(hold, "", "", "give every: N or ids: [...]");
    hold.finish();
  }
  if (std::count(p.held_out.begin(), p.held_out.end(), false) == 0)
    in.problem(in.parameters, "hold_out", "", "holds out every measurement: none is left to fit");
  if (!in.clean()) return nullptr;
  return std::make_unique<CalibrationJob>(in.context, std::move(p));
}

// ---- the measurements a simulation or a plan takes ----

// `commands` (poses, elevations, payload) × `measure` (pose, points, push, frequency), with the
// noise each reading has: every measurement the scenario describes, commanded through the nominal
// hexapod's inverse kinematics, its measured values zero.
std::vector<Measurement> readDesign(KindInput& in, const std::vector<Eigen::Vector3d>& targets) {
  std::vector<Measurement> rows;
  YamlMap& parameters = in.parameters;
  const HexapodConfig& config = in.context.hexapod;
  const kinematics::HexapodGeometry geometry = config.geometry();
  std::vector<NamedPose> poses;
  YamlMap commands = parameters.map("commands");
  if (commands.has("random")) {
    YamlMap random = commands.map("random");
    const int count = random.integer("count", Range::closed(1, 10000));
    const double translation = random.quantity("translation_mm", kMoveRange_mm);
    const double rotation = random.quantity("rotation_deg", kTiltRange_deg);
    RandomStream rng(in.context.seed, 1000);
    for (int i = 0; i < count && in.clean(); ++i) {  // the first pose beyond the limits is said
      NamedPose p;
      p.name = "pose " + std::to_string(i + 1);
      for (int k = 0; k < 6; ++k) p.offset[k] = rng.uniform(-1.0, 1.0) * (k < 3 ? translation : rotation);
      if (std::isfinite(translation) && std::isfinite(rotation)) requireReachable(in, random, geometry, geometry.homePose() + p.offset);
      poses.push_back(p);
    }
    random.finish();
  }
  if (commands.has("poses"))
    for (YamlMap& m : commands.mapList("poses")) {
      poses.push_back(readPose(m, true));
      if (in.clean()) requireReachable(in, m, geometry, geometry.homePose() + poses.back().offset);
    }
  if (poses.empty()) poses.push_back({"home", kinematics::Pose::Zero()});
  const std::vector<double> elevations =
      commands.optionalQuantities("elevations_deg", Range::closed(0, 180)).value_or(std::vector<double>{units::kPi / 2});
  const bool payload = !commands.has("payload") || commands.choice("payload", {"yes", "no"}) == "yes";
  commands.finish();
  const std::vector<std::string> measure = parameters.choiceList("measure", {"pose", "points", "push", "frequency"});
  const auto chosen = [&](const char* m) { return std::find(measure.begin(), measure.end(), m) != measure.end(); };
  const Range sigma_range = Range::physical(1e-6, 1e6, "a measurement's sigma above 0");
  const double sp = chosen("pose") || chosen("points") ? parameters.quantity("sigma_position_um", sigma_range) : 0.0;
  // A push is read by displacement sensors, far finer than a tracker.
  const double spush = chosen("push") ? parameters.quantity("sigma_push_um", sigma_range) : 0.0;
  const double sr = chosen("pose") ? parameters.quantity("sigma_rotation_arcsec", sigma_range) : 0.0;
  const double sf = chosen("frequency") ? parameters.quantity("sigma_frequency_Hz", Range::physical(1e-9, 100, "above 0 Hz")) : 0.0;
  if (!chosen("points") && !targets.empty())
    in.problem(parameters, "targets_mm", std::to_string(targets.size()) + " targets", "are read by points only, and measure has none");
  if (chosen("points") && targets.size() < 3)
    in.problem(parameters, "targets_mm", std::to_string(targets.size()), "points need 3 or more targets on the platform (targets_mm)");
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> pushes;
  if (chosen("push"))
    for (YamlMap& m : parameters.mapList("pushes")) {
      const Eigen::Vector3d force = m.vector3("force_N", Range::closed(-1e6, 1e6));
      const Eigen::Vector3d point = m.optionalVector3("point_mm", Range::closed(-1e4, 1e4)).value_or(Eigen::Vector3d::Zero());
      if (!(force.norm() > 0.0)) in.problem(m, "force_N", "0", "a push needs a force");
      m.finish();
      pushes.emplace_back(force, point);
    }
  std::vector<int> modes;
  if (chosen("frequency"))
    for (double k : parameters.optionalQuantities("modes", Range::closed(1, 100)).value_or(std::vector<double>{1})) {
      if (k != std::floor(k)) in.problem(parameters, "modes", formatNumber(k), "a mode is a whole number from 1 (the lowest)");
      modes.push_back(int(k) - 1);
    }
  if (!in.clean()) return rows;
  // Where a designed measurement comes from, for what is said about it: the scenario's measure
  // key (a mode: its modes key).
  const std::string file = in.document.fileOf(parameters.path());
  const std::string where_measure = file + ":" + std::to_string(parameters.markOf("measure").line + 1);
  const std::string where_modes =
      parameters.has("modes") ? file + ":" + std::to_string(parameters.markOf("modes").line + 1) : where_measure;
  const CompliantModel model(config);
  for (double elevation : elevations) {
    const std::string at = " at " + formatNumber(elevation / units::kDeg) + " deg";
    const auto base = [&](MeasurementKind kind, const NamedPose& pose, const std::string& id) {
      Measurement m;
      m.kind = kind;
      m.id = id + at;
      m.command = pose.offset;
      m.guess = geometry.homePose() + pose.offset;
      m.motor_angles = model.motorAngles(m.guess, true);
      m.elevation = elevation;
      m.payload = payload;
      m.where = kind == MeasurementKind::kFrequency ? where_modes : where_measure;
      return m;
    };
    for (const NamedPose& pose : poses) {
      if (chosen("pose")) {
        Measurement m = base(MeasurementKind::kPose, pose, pose.name + " pose");
        m.measured = Eigen::VectorXd::Zero(6);
        m.sigma = Eigen::VectorXd(6);
        m.sigma << sp, sp, sp, sr, sr, sr;
        rows.push_back(m);
      }
      if (chosen("points")) {
        Measurement m = base(MeasurementKind::kPoints, pose, pose.name + " points");
        m.targets = targets;
        m.measured = Eigen::VectorXd::Zero(m.size());
        m.sigma = Eigen::VectorXd::Constant(m.size(), sp);
        rows.push_back(m);
      }
    }
    for (std::size_t k = 0; k < pushes.size(); ++k) {
      Measurement m = base(MeasurementKind::kPush, {"home", kinematics::Pose::Zero()}, "push " + std::to_string(k + 1));
      m.force = pushes[k].first;
      m.point = pushes[k].second;
      m.measured = Eigen::VectorXd::Zero(3);
      m.sigma = Eigen::VectorXd::Constant(3, spush);
      rows.push_back(m);
    }
    for (int mode : modes) {
      Measurement m = base(MeasurementKind::kFrequency, {"home", kinematics::Pose::Zero()}, "mode " + std::to_string(mode + 1));
      m.mode = mode;
      m.measured = Eigen::VectorXd::Zero(1);
      m.sigma = Eigen::VectorXd::Constant(1, sf);
      rows.push_back(m);
    }
  }
  return rows;
}

// ---- measurement_simulation ----

class SimulationJob : public ScenarioJob {
 public:
  SimulationJob(ScenarioContext context, KeyDistributions truth, std::vector<Measurement> rows)
      : context_(std::move(context)), truth_(std::move(truth)), rows_(std::move(rows)) {}

  ResultSet run() const override {
    ResultSet result;
    RandomStream rng(context_.seed, 1);
    std::vector<std::pair<std::string, double>> drawn;
    for (const Input& input : truth_.inputs) drawn.emplace_back(input.path, input.draw(rng));
    const HexapodConfig built = readWithValues(truth_.tree, drawn, "the hexapod as built", context_.hexapod.source);
    std::vector<Measurement> rows = rows_;
    if (const std::string failed = checkModes(rows, {}, context_.hexapod, context_.solver); !failed.empty()) {
      result.solves = result.failed_solves = 1;
      result.summary = failed;
      return result;
    }
    const Predictor predictor([built](const Eigen::VectorXd&) { return built; }, {}, rows, context_.solver);
    const calibration::Prediction p = predictor.predict(Eigen::VectorXd(), false);
    result.solves = 1;
    ResultTable truth;
    truth.name = "as_built";
    truth.title = "The hexapod as built: the drawn values";
    truth.columns = {{"key", 0}, {"unit", 0}, {"nominal", 6}, {"as_built", 9}, {"distribution", 0}, {"spread", 6}};
    for (std::size_t k = 0; k < truth_.inputs.size(); ++k) {
      const Input& in = truth_.inputs[k];
      truth.addRow({Cell::of(in.path), Cell::of(unitSymbol(in.key).empty() ? std::string("-") : unitSymbol(in.key)),
                    Cell::of(in.nominal), Cell::of(drawn[k].second), Cell::of(std::string(nameOf(in.distribution))),
                    Cell::of(in.spread)});
    }
    result.tables.push_back(truth);
    if (!p.ok()) {
      result.failed_solves = 1;
      result.summary = "the built hexapod's measurements could not be computed: " + p.failures.front();
      return result;
    }
    RandomStream noise(context_.seed, 2);
    const Eigen::VectorXd measured = calibration::withNoise(predictor, p.values, [&] { return noise.normal(); });
    result.files.push_back({"measurements.csv", "# measurements of a hexapod as built, simulated by hexbench from " + context_.source +
                                                    " (seed " + std::to_string(context_.seed) + ")\n" +
                                                    measurementCsv(rows_, measured, CompliantModel(context_.hexapod).geometry().homePose())});
    YAML::Node tree = YAML::Clone(truth_.tree);
    for (const auto& [path, value] : drawn) writeValue(tree, path, value);
    YAML::Emitter out;
    out << tree;
    result.files.push_back({"as_built_hexapod.yaml", "# the hexapod as built, drawn by hexbench from " + context_.source + "\n" +
                                                         std::string(out.c_str()) + "\n"});
    result.summary = std::to_string(rows_.size()) + " measurements of a hexapod with " + std::to_string(truth_.inputs.size()) +
                     " values drawn";
    return result;
  }

  Json inputs() const override {
    Json vary = Json::array();
    for (const Input& in : truth_.inputs)
      vary.push_back({{"path", in.path}, {"distribution", nameOf(in.distribution)}, {"mean", in.mean}, {"spread", in.spread}});
    return {{"vary", vary}, {"measurements", rows_.size()}};
  }

 private:
  ScenarioContext context_;
  KeyDistributions truth_;
  std::vector<Measurement> rows_;
};

std::unique_ptr<ScenarioJob> readSimulation(KindInput& in) {
  const std::vector<Eigen::Vector3d> targets = readTargets(in);
  std::optional<KeyDistributions> truth = readKeyDistributions(in, "vary");
  std::vector<Measurement> rows = readDesign(in, targets);
  if (!truth || !in.clean()) return nullptr;
  return std::make_unique<SimulationJob>(in.context, std::move(*truth), std::move(rows));
}

// ---- measurement_plan ----

class PlanJob : public ScenarioJob {
 public:
  PlanJob(ScenarioContext context, IdentifiedParameters identified, std::vector<Measurement> rows, int count)
      : context_(std::move(context)), identified_(std::move(identified)), rows_(std::move(rows)), count_(count) {}

  ResultSet run() const override {
    ResultSet result;
    std::vector<Measurement> rows = rows_;
    result.solves = 1;
    if (const std::string failed = checkModes(rows, {}, context_.hexapod, context_.solver); !failed.empty()) {
      result.failed_solves = 1;
      result.summary = failed;
      return result;
    }
    const Predictor candidates(builderOf(identified_.tree, identified_.parameters, context_.hexapod.source),
                               identified_.parameters, rows, context_.solver);
    calibration::Plan plan;
    try {
      plan = calibration::planMeasurements(candidates, count_);
    } catch (const std::runtime_error& e) {  // a candidate the model does not solve
      result.failed_solves = 1;
      result.summary = std::string("no plan: ") + e.what();
      return result;
    }
    ResultTable chosen;
    chosen.name = "plan";
    chosen.title = "The measurements to take, in order of what they add (D-optimal, greedy)";
    chosen.columns = {{"rank", 0}, {"measurement", 0}, {"type", 0}, {"elevation_deg", 1}, {"log_det_gain", 4}};
    std::vector<Measurement> picked;
    for (std::size_t k = 0; k < plan.chosen.size(); ++k) {
      const Measurement& m = rows_[std::size_t(plan.chosen[k])];
      picked.push_back(m);
      chosen.addRow({Cell::of(int(k + 1)), Cell::of(m.id), Cell::of(std::string(calibration::nameOf(m.kind))),
                     Cell::of(m.elevation / units::kDeg), Cell::of(plan.log_det_gain[k])});
    }
    chosen.notes = "From " + std::to_string(rows_.size()) + " candidates, the " + std::to_string(plan.chosen.size()) +
                   " that most raise log det of the Fisher information (prior included), each given the ones before.";
    ResultTable sigma;
    sigma.name = "expected_sigma";
    sigma.title = "Each parameter's σ expected from the plan";
    sigma.columns = {{"parameter", 0}, {"unit", 0}, {"prior_sigma", 6}, {"expected_sigma", 6}, {"expected_over_prior", 3}};
    for (std::size_t k = 0; k < identified_.parameters.size(); ++k) {
      const Parameter& p = identified_.parameters[k];
      const double e = plan.expected_sigma[Eigen::Index(k)];
      sigma.addRow({Cell::of(p.name), Cell::of(p.factor ? std::string("factor") : p.unit.empty() ? std::string("-") : p.unit),
                    Cell::of(p.prior_sigma), Cell::of(e), Cell::of(e / p.prior_sigma)});
    }
    sigma.notes = "The σ a calibration from the planned measurements would report (linearized at the prior mean, each "
                  "measurement with its σ): near 1 of the prior, the plan does not tell the parameter.";
    result.tables.push_back(chosen);
    result.tables.push_back(sigma);
    result.files.push_back({"planned_measurements.csv", "# the planned measurements: fill in the measured values (hexbench measurement_plan, " +
                                            context_.source + ")\n" +
                                            measurementCsv(picked, Eigen::VectorXd::Constant(candidates.offsets().back(), kNaN),
                                                           CompliantModel(context_.hexapod).geometry().homePose())});
    result.summary = std::to_string(plan.chosen.size()) + " of " + std::to_string(rows_.size()) + " candidate measurements chosen";
    return result;
  }

  Json inputs() const override { return {{"candidates", rows_.size()}, {"count", count_}, {"parameters", identified_.parameters.size()}}; }

 private:
  ScenarioContext context_;
  IdentifiedParameters identified_;
  std::vector<Measurement> rows_;
  int count_;
};

std::unique_ptr<ScenarioJob> readPlan(KindInput& in) {
  const std::vector<Eigen::Vector3d> targets = readTargets(in);
  std::optional<IdentifiedParameters> identified = readIdentified(in, "identify");
  std::vector<Measurement> rows = readDesign(in, targets);
  const int count = in.parameters.integer("count", Range::closed(1, 10000));
  if (!identified || !in.clean()) return nullptr;
  if (std::size_t(count) > rows.size())
    in.problem(in.parameters, "count", std::to_string(count), "more than the " + std::to_string(rows.size()) + " candidates");
  if (!in.clean()) return nullptr;
  return std::make_unique<PlanJob>(in.context, std::move(*identified), std::move(rows), count);
}

}  // namespace

ScenarioKind calibrationKind() {
  return {"calibration",
          "fits numbers of the hexapod file (key paths, with priors) to measured poses, tracker points, pushes and "
          "frequencies; says what the measurements cannot tell",
          readCalibration};
}

}  // namespace hexbench::sim

namespace hexbench::sim {

ScenarioKind measurementSimulationKind() {
  return {"measurement_simulation",
          "draws a hexapod as built from tolerances (vary, as monte_carlo) and writes what a laser tracker, pushes and "
          "frequencies would read, with noise",
          readSimulation};
}

ScenarioKind measurementPlanKind() {
  return {"measurement_plan",
          "picks the N measurements that tell the most about the parameters to identify (D-optimal) and their "
          "expected sigma",
          readPlan};
}

}  // namespace hexbench::sim
