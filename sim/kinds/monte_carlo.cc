// monte_carlo: a tolerance study. Distributions on numbers of the hexapod description (joint
// coordinates, per-leg and per-hinge values, masses, ...) addressed by key path
// (sim/config/hexapod_variation.h); N samples, each a new hexapod read by the strict reader and
// a new compliant model; per sample the metrics chosen from what the other kinds compute. Sample
// i's draws come from RandomStream(seed, i) alone, and every table and plot is computed from the
// sample rows, so shards merge into exactly one run's results (SampledJob).
//
// This file: the job (a sample's hexapod, its metrics, the tables from the rows). The study and
// its metrics: monte_carlo_study.h; reading the scenario: monte_carlo_reader.cc; the plots:
// monte_carlo_plots.cc.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <mutex>
#include <set>

#include "common/config_error.h"
#include "common/parallel.h"
#include "common/random.h"
#include "common/sample_statistics.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/geometry.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/hexapod_variation.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/monte_carlo_study.h"
#include "sim/kinds/table3_moves.h"
#include "sim/model/compensation.h"
#include "sim/report/plot.h"
#include "sim/report/progress.h"

namespace hexbench::sim {
namespace {

using namespace monte_carlo;
using units::kDeg;
using units::kMm;

// What one hexapod gives: each metric's value (NaN where not computed) and a status.
struct Evaluation {
  std::vector<double> values;
  std::string status = "ok";
  long solves = 0, failed_solves = 0;
};

class MonteCarloJob : public SampledJob {
 public:
  explicit MonteCarloJob(Study study) : s_(std::move(study)) {}

  std::size_t sampleCount() const override { return s_.samples; }
  std::size_t valuesPerRow() const override { return s_.inputs.size() + s_.metrics.size(); }

  // A row read back from a shard: its draws are the ones its index makes (they depend on the seed
  // and the index alone), a row nothing was evaluated on holds no metric, and an ok row no failed
  // solve.
  std::string rowProblem(const Json& row) const override {
    const std::size_t index = row["index"].get<std::size_t>();
    RandomStream rng(s_.seed, index);
    const Json& values = row["values"];
    for (std::size_t k = 0; k < s_.inputs.size(); ++k) {
      const double drawn = s_.inputs[k].draw(rng);
      if (!values[k].is_number() || values[k].get<double>() != drawn)
        return "its draw of " + s_.inputs[k].path + " (" + values[k].dump() + ") is not the one sample " + std::to_string(index) +
               " makes (" + formatNumber(drawn, 17) + ")";
    }
    const std::string status = row["status"].get<std::string>();
    const bool nothing_evaluated = status.rfind("the drawn hexapod is not valid", 0) == 0 || status.rfind("not evaluated", 0) == 0;
    for (std::size_t m = 0; nothing_evaluated && m < s_.metrics.size(); ++m)
      if (!values[s_.inputs.size() + m].is_null())
        return "its status says that nothing was evaluated (" + status.substr(0, 60) + "), yet it carries " + s_.metrics[m].name;
    if (status == "ok" && row["failed_solves"].get<long long>() != 0) return "its status is ok, yet it counts failed solves";
    return "";
  }

  Json sampleRows(std::size_t begin, std::size_t end, int threads) const override {
    // The nominal hexapod's commands are the same for every call: computed once per job.
    std::call_once(commands_once_, [&] { commands_ = nominalCommands(); });
    const Commands& commands = commands_;
    std::vector<Json> rows(end - begin);
    std::atomic<std::size_t> done{0};
    parallelFor(begin, end, threads, [&](std::size_t i, int slot) {
      if (stopRequested()) throw std::runtime_error("the run was stopped");
      rows[i - begin] = sampleRow(i, commands);
      ++done;
      if (slot == 0) reportProgress(done.load(), end - begin);  // the sink is the calling thread's
    });
    return Json(rows);
  }

  ResultSet assemble(const Json& rows) const override;

  Json inputs() const override {
    Json vary = Json::array();
    for (const Input& in : s_.inputs)
      vary.push_back({{"key", in.path},
                      {"distribution", nameOf(in.distribution)},
                      {"nominal", in.nominal},
                      {"mean", in.mean},
                      {in.distribution == Distribution::kUniform ? "half_width" : "sigma", in.spread},
                      {"lower", std::isfinite(in.lower) ? Json(in.lower) : Json()},
                      {"upper", std::isfinite(in.upper) ? Json(in.upper) : Json()},
                      {"unit", unitSymbol(in.key)}});
    return {{"samples", s_.samples},     {"seed", s_.seed},
            {"metrics", s_.groups},      {"translation_mm", s_.translation / kMm},
            {"rotation_deg", s_.rotation / kDeg}, {"push_N", s_.push},
            {"vary", vary}};
  }

 private:
  // What the controller sends, from the nominal hexapod (it knows no other): per move (x..γ) the
  // rigid inverse kinematics with the passive-spiral correction, and per load (alone, loaded) and
  // move the screw angles its compliant model compensates.
  struct Commands {
    std::array<kinematics::Vector6d, 6> rigid;
    std::array<std::array<std::optional<kinematics::Vector6d>, 6>, 2> angles;
  };

  kinematics::Pose target(const CompliantModel& model, int axis) const {
    kinematics::Pose desired = model.geometry().homePose();
    desired[axis] += axis < 3 ? s_.translation : s_.rotation;
    return desired;
  }

  Commands nominalCommands() const {
    Commands c;
    {
      const CompliantModel model(s_.nominal);
      for (int axis = 0; axis < 6; ++axis) c.rigid[std::size_t(axis)] = model.motorAngles(target(model, axis), true);
    }
    if (!chosen("table3_compensated")) return c;
    for (const bool loaded : {false, true}) {
      ModelOptions options;
      options.payload = loaded;
      const CompliantModel model(s_.nominal, options);
      ModelWorkspace workspace(model, s_.solver);
      for (int axis = 0; axis < 6; ++axis) {
        const CompensatedCommand command = compensate(workspace, target(model, axis));
        if (command.converged) c.angles[loaded ? 1 : 0][std::size_t(axis)] = command.motor_angles;
      }
    }
    return c;
  }

  bool chosen(const char* group) const { return s_.chosen(group); }

  // The Table 3 metrics of `group` at one load from the six moves' figures (NaN unless all converged).
  void setFigures(std::map<std::string, double>& v, const Table3Worst& worst, bool all, bool loaded,
                  const std::string& group) const {
    for (const Metric& m : s_.metrics)
      if (m.group == group && m.figure && m.loaded == loaded) v[m.name] = all ? worst.of(*m.figure, m.axis) : kNaN;
  }

  // The metrics of one hexapod, in the order of s_.metrics.
  Evaluation evaluate(const HexapodConfig& config, const Commands& commands) const {
    Evaluation e;
    std::map<std::string, double> v;
    const auto fail = [&](const std::string& why) {
      if (e.status == "ok") e.status = why;
    };
    kinematics::Vector6d home_error[2];
    bool home_ok[2] = {false, false};
    double safety = std::numeric_limits<double>::infinity();
    bool safety_ok = true;
    for (const bool loaded : {false, true}) {
      const std::string load = loaded ? "loaded_" : "alone_";
      ModelOptions options;
      options.payload = loaded;
      const CompliantModel model(config, options);
      ModelWorkspace workspace(model, s_.solver);
      if (chosen("payload_sag")) {
        const MoveResult home = solveMove(workspace, -1, 0.0, true);
        home_ok[loaded] = home.converged;
        home_error[loaded] = home.error;
        if (!home.converged) fail("home (" + load.substr(0, load.size() - 1) + "): " + home.status);
      }
      if (chosen("table3") || chosen("safety")) {
        Table3Worst worst;
        bool all = true;
        for (int axis = 0; axis < 6; ++axis) {
          const kinematics::Pose desired = target(model, axis);
          const MoveResult r = summarize(workspace.solve(commands.rigid[std::size_t(axis)], desired), desired, axis);
          if (!r.converged) {
            all = false;
            fail("move " + std::string(kinematics::kPoseAxisNames[std::size_t(axis)]) + " (" + load.substr(0, load.size() - 1) + "): " + r.status);
            continue;
          }
          if (r.stop_engaged) fail("move " + std::string(kinematics::kPoseAxisNames[std::size_t(axis)]) + ": a hinge is on its mechanical stop");
          worst.add(axis, r);
        }
        safety = std::min(safety, worst.min_safety_factor);
        safety_ok = safety_ok && all;
        setFigures(v, worst, all, loaded, "table3");
      }
      if (chosen("table3_compensated")) {
        Table3Worst worst;
        bool all = true;
        for (int axis = 0; axis < 6; ++axis) {
          const std::optional<kinematics::Vector6d>& angles = commands.angles[loaded ? 1 : 0][std::size_t(axis)];
          if (!angles) {
            all = false;
            fail("move " + std::string(kinematics::kPoseAxisNames[std::size_t(axis)]) + ": no compensated command on the nominal model");
            continue;
          }
          const kinematics::Pose desired = target(model, axis);
          const MoveResult r = summarize(workspace.solve(*angles, desired), desired, axis);
          if (!r.converged) {
            all = false;
            fail("compensated move " + std::string(kinematics::kPoseAxisNames[std::size_t(axis)]) + ": " + r.status);
            continue;
          }
          worst.add(axis, r);
        }
        setFigures(v, worst, all, loaded, "table3_compensated");
      }
      if (loaded && chosen("lateral_stiffness")) {
        for (int axis = 0; axis < 2; ++axis) {
          const double k = pushStiffness(workspace, axis, s_.push);
          if (!std::isfinite(k)) fail(std::string("the lateral push along ") + "xy"[axis] + " did not converge");
          v[std::string("lateral_stiffness_") + "xy"[axis] + "_N_per_um"] = k;
        }
      }
      if (loaded && chosen("first_mode")) {
        const FirstModes modes = firstModesAtHome(workspace);
        if (!std::isfinite(modes.frequency)) fail("the home equilibrium for the modes did not converge");
        v["first_mode_Hz"] = modes.frequency;
        v["first_platform_mode_Hz"] = modes.platform_frequency;
      }
      e.solves += workspace.counters().solves;
      e.failed_solves += workspace.counters().failed_solves;
    }
    if (chosen("safety")) {
      v["min_safety_factor_at_moves"] = safety_ok ? safety : kNaN;
      v["safety_factor_at_stop"] = safetyFactorAtStop(config);
    }
    if (chosen("payload_sag") && home_ok[0] && home_ok[1]) {
      const kinematics::Vector6d d = home_error[1] - home_error[0];
      v["payload_sag_um"] = std::abs(d[2]) / units::kUm;
      v["payload_decenter_um"] = std::hypot(d[0], d[1]) / units::kUm;
      v["payload_tilt_arcsec"] = d.tail<3>().norm() / units::kArcsec;
    }
    for (const Metric& m : s_.metrics) {
      const auto it = v.find(m.name);
      e.values.push_back(it == v.end() ? kNaN : it->second);
    }
    return e;
  }

  // The hexapod of `values` (one per input): the nominal description with them written in, read
  // by the strict reader. Throws ConfigError with the reader's problems.
  HexapodConfig hexapodOf(const std::vector<double>& values, std::size_t sample) const {
    std::vector<std::pair<std::string, double>> written;
    for (std::size_t k = 0; k < values.size(); ++k) written.emplace_back(s_.inputs[k].path, values[k]);
    return readWithValues(s_.tree, written, "sample " + std::to_string(sample), s_.nominal.source);
  }

  Json sampleRow(std::size_t index, const Commands& commands) const {
    RandomStream rng(s_.seed, index);
    std::vector<double> drawn;
    for (const Input& in : s_.inputs) drawn.push_back(in.draw(rng));
    Evaluation e;
    try {
      e = evaluate(hexapodOf(drawn, index), commands);
    } catch (const ConfigError& error) {
      e.status = "the drawn hexapod is not valid: " + error.problems().front().key + ": " + error.problems().front().message;
    } catch (const kinematics::InvalidGeometry& error) {
      e.status = std::string("the drawn hexapod is not valid: ") + error.what();
    } catch (const std::runtime_error& error) {
      // An analysis that cannot be done on this sample (an unstable equilibrium for the modes).
      e.status = std::string("not evaluated: ") + error.what();
    }
    e.values.resize(s_.metrics.size(), kNaN);
    Json values = Json::array();
    for (const double d : drawn) values.push_back(d);
    for (const double m : e.values) values.push_back(std::isfinite(m) ? Json(m) : Json());
    return {{"index", index}, {"values", values}, {"status", e.status}, {"solves", e.solves}, {"failed_solves", e.failed_solves}};
  }

  ResultTable samplesTable(const Json& rows) const;
  ResultTable summaryTable(const std::vector<std::vector<double>>& ok_metrics, const Evaluation& nominal, std::size_t ok,
                           std::size_t total) const;

  Study s_;
  mutable std::once_flag commands_once_;
  mutable Commands commands_;
};

ResultTable MonteCarloJob::samplesTable(const Json& rows) const {
  ResultTable t;
  t.name = "samples";
  t.title = "Every sample: its drawn values and metrics";
  t.in_report = false;
  t.columns.push_back({"sample", 0});
  // Drawn values are the same bits on every machine (RandomStream): measured residual 0. The
  // relative 1e-12 is below one printed digit (12 significant), so they are compared as printed.
  for (const Input& in : s_.inputs) t.columns.push_back({in.path, 6, 0.0, 1e-12});
  for (const Metric& m : s_.metrics) t.columns.push_back({m.name, m.digits, m.abs_tolerance, m.rel_tolerance});
  for (const Json& row : rows) {
    std::vector<Cell> cells{Cell::of(row["index"].get<double>())};
    for (const Json& value : row["values"]) cells.push_back(Cell::of(value.is_null() ? kNaN : value.get<double>()));
    t.addRow(std::move(cells), row["status"].get<std::string>());
  }
  t.notes = "Sample i draws from RandomStream(seed " + std::to_string(s_.seed) +
            ", stream i) alone: the inputs in the order of the columns, each from its distribution (table inputs). A "
            "sample whose hexapod is not valid or one of whose solves failed keeps its row, with the metrics that were "
            "computed and its status; it is left out of the statistics and counted there.";
  return t;
}

ResultTable MonteCarloJob::summaryTable(const std::vector<std::vector<double>>& ok_metrics, const Evaluation& nominal,
                                        std::size_t ok, std::size_t total) const {
  ResultTable t;
  t.name = "summary";
  t.title = "Each metric over the samples, with the nominal hexapod's value beside";
  // Each row is one metric in its own unit: a statistic of its samples (or the nominal hexapod's
  // value) moves no more than the metric does, so each row's statistics take the metric's own
  // tolerance (a line `column[metric]` each in the tolerance file).
  t.columns = {{"metric", 0}, {"nominal", 5}, {"mean", 5}, {"std", 5}, {"p5", 5}, {"p50", 5}, {"p95", 5}, {"p99", 5},
               {"worst", 5}, {"requirement", 4}, {"within_requirement_percent", 2, 1e-9},
               {"within_requirement_percent_of_all", 2, 1e-9}, {"samples_used", 0}, {"samples_not_ok", 0},
               {"requirement_declared", 0}};
  for (Column& c : t.columns)
    if (c.name == "nominal" || c.name == "mean" || c.name == "std" || c.name == "p5" || c.name == "p50" ||
        c.name == "p95" || c.name == "p99" || c.name == "worst")
      for (const Metric& metric : s_.metrics) c.row_tolerances.push_back({metric.name, metric.abs_tolerance, metric.rel_tolerance});
  for (std::size_t m = 0; m < s_.metrics.size(); ++m) {
    const Metric& metric = s_.metrics[m];
    const std::vector<double>& v = ok_metrics[m];
    double worst = kNaN;
    std::size_t within = 0;
    for (const double x : v) {
      if (!std::isfinite(worst) || (metric.upper ? x > worst : x < worst)) worst = x;
      if (std::isfinite(metric.bound) && (metric.upper ? x <= metric.bound : x >= metric.bound)) ++within;
    }
    const double within_percent = std::isfinite(metric.bound) && !v.empty() ? 100.0 * double(within) / double(v.size()) : kNaN;
    // A sample that is not ok has not shown it meets the bound: counted outside.
    const double of_all = std::isfinite(metric.bound) && total > 0 ? 100.0 * double(within) / double(total) : kNaN;
    std::string status = v.empty() ? "no sample ok" : "ok";
    if (nominal.status != "ok") status = (v.empty() ? status + "; " : std::string()) + "nominal hexapod: " + nominal.status;
    t.addRow({Cell::of(metric.name), Cell::of(nominal.values[m]), Cell::of(mean(v)), Cell::of(standardDeviation(v)),
              Cell::of(quantile(v, 0.05)), Cell::of(quantile(v, 0.5)), Cell::of(quantile(v, 0.95)), Cell::of(quantile(v, 0.99)),
              Cell::of(worst), Cell::of(metric.bound), Cell::of(within_percent), Cell::of(of_all), Cell::of(double(v.size())),
              Cell::of(double(total - ok)), Cell::of(metric.requirement.empty() ? std::string(kNoRequirement) : metric.requirement)},
             status);
  }
  t.notes = "Over the " + std::to_string(ok) + " of " + std::to_string(total) +
            " samples whose status is ok (the others are listed in samples.csv with their status; "
            "within_requirement_percent_of_all counts them outside the requirement, as they have not shown they meet it), "
            "and of those over the ones where the metric "
            "exists (samples_used: the first platform mode, for one, is empty when no mode has half its energy in the "
            "platform). Each metric's unit is in its name. Quantiles interpolate linearly between order statistics (Hyndman and Fan's definition 7); std "
            "divides by n - 1; worst is the largest error or the smallest stiffness, safety factor or frequency. The "
            "requirements are the hexapod's own (requirement_declared says which applies, with its source); a Table 3 "
            "figure whose requirement is given per axis is one metric per axis (alone_z_translation_error_um), else the "
            "worst of its three (alone_max_...). A metric without a requirement has no yield.";
  // How a varied hinge stiffness reaches the stress: only through the bends, unless a notch gives both.
  const bool stiffness_varied = std::any_of(s_.inputs.begin(), s_.inputs.end(), [](const Input& in) {
    return in.path.find("hinge") != std::string::npos && in.path.find("stiffness") != std::string::npos;
  });
  if (chosen("safety") && stiffness_varied)
    t.notes += " The varied hinge stiffnesses change the stiffness only: the stress model keeps its stress per degree of "
               "bend (stress_at_limit_MPa at the stop), so safety_factor_at_stop does not follow them and the safety at the "
               "moves follows the bends alone; a hinge given by its notch would change both together.";
  if (chosen("table3") || chosen("table3_compensated") || chosen("safety"))
    t.notes += " Table 3 moves: " + formatNumber(s_.translation / kMm) + " mm and " + formatNumber(s_.rotation / kDeg) +
               " deg from home at zenith, commanded as a controller that knows only the nominal hexapod would: its rigid "
               "inverse kinematics with the passive-spiral correction, each sample's legs zeroed at that sample's own home "
               "(as homing at assembly does), so the errors include what the deviations do to the motion" +
               (chosen("table3_compensated") ? "; compensated: the commands that the nominal hexapod's compliant model "
                                               "compensates, sent to each sample's hexapod" : "") + ".";
  if (chosen("lateral_stiffness"))
    t.notes += " Lateral stiffness: a " + formatNumber(s_.push) + " N push at " + s_.nominal.posePointName() + " with the payload.";
  if (chosen("payload_sag"))
    t.notes += " Payload sag: the home equilibrium with the payload minus without it (z, the horizontal decentre and the tilt).";
  return t;
}

ResultSet MonteCarloJob::assemble(const Json& rows) const {
  ResultSet result;
  const std::size_t n_in = s_.inputs.size(), n_m = s_.metrics.size();
  // The nominal hexapod, through the same path as the samples (its description rewritten).
  std::vector<double> nominal_values;
  for (const Input& in : s_.inputs) nominal_values.push_back(in.nominal);
  std::call_once(commands_once_, [&] { commands_ = nominalCommands(); });
  const Evaluation nominal = evaluate(hexapodOf(nominal_values, 0), commands_);
  result.solves += int(nominal.solves);
  result.failed_solves += int(nominal.failed_solves);
  // Per metric, its finite values over the samples whose status is ok, and the inputs of the same
  // samples (a metric may be empty in an ok sample: no mode is a platform mode).
  const auto number = [](const Json& v) { return v.is_number() ? v.get<double>() : kNaN; };
  std::vector<std::vector<double>> ok_metrics(n_m);
  std::vector<std::vector<std::vector<double>>> ok_inputs(n_m, std::vector<std::vector<double>>(n_in));
  std::size_t ok = 0;
  std::map<std::string, int> reasons;
  for (const Json& row : rows) {
    result.solves += row["solves"].get<int>();
    result.failed_solves += row["failed_solves"].get<int>();
    const std::string status = row["status"].get<std::string>();
    if (status != "ok") {
      // Counted by kind: not converged, not a valid hexapod, or what the status says first.
      ++reasons[status.find("not converged") != std::string::npos ? std::string("not converged") : status.substr(0, status.find(':'))];
      continue;
    }
    ++ok;
    for (std::size_t m = 0; m < n_m; ++m) {
      const double v = number(row["values"][n_in + m]);
      if (!std::isfinite(v)) continue;
      ok_metrics[m].push_back(v);
      for (std::size_t k = 0; k < n_in; ++k) ok_inputs[m][k].push_back(number(row["values"][k]));
    }
  }
  result.tables.push_back(summaryTable(ok_metrics, nominal, ok, rows.size()));
  // Inputs: what was asked and what was drawn.
  ResultTable inputs;
  inputs.name = "inputs";
  inputs.title = "The varied values: distribution asked for and values drawn (in each key's unit)";
  inputs.columns = {{"input", 0},       {"unit", 0},          {"distribution", 0},     {"nominal", 6, 1e-9, 1e-12},
                    {"mean", 6, 1e-9, 1e-12}, {"sigma_or_half_width", 6, 1e-9, 1e-12}, {"lower", 6, 1e-9, 1e-12},
                    {"upper", 6, 1e-9, 1e-12}, {"drawn_mean", 6, 1e-9, 1e-9}, {"drawn_std", 6, 1e-9, 1e-9}};
  std::vector<std::vector<double>> all_inputs(n_in);
  for (const Json& row : rows)
    for (std::size_t k = 0; k < n_in; ++k) all_inputs[k].push_back(number(row["values"][k]));
  for (std::size_t k = 0; k < n_in; ++k) {
    const Input& in = s_.inputs[k];
    inputs.addRow({Cell::of(in.path), Cell::of(unitSymbol(in.key).empty() ? std::string("-") : unitSymbol(in.key)),
                   Cell::of(std::string(nameOf(in.distribution))), Cell::of(in.nominal), Cell::of(in.mean), Cell::of(in.spread),
                   Cell::of(std::isfinite(in.lower) ? in.mean + in.lower : kNaN),
                   Cell::of(std::isfinite(in.upper) ? in.mean + in.upper : kNaN), Cell::of(mean(all_inputs[k])),
                   Cell::of(standardDeviation(all_inputs[k]))});
  }
  inputs.notes = "Over every sample (the failed ones too, whose draws are as valid). lower and upper are a truncated "
                 "normal's limits as values. For a uniform distribution on [mean - w, mean + w] the standard deviation is "
                 "w/sqrt(3).";
  result.tables.push_back(std::move(inputs));
  // Sensitivity: Spearman's rank correlation of each input with each metric.
  std::vector<std::vector<double>> rho(n_in, std::vector<double>(n_m, kNaN));
  for (std::size_t k = 0; k < n_in; ++k)
    for (std::size_t m = 0; m < n_m; ++m) rho[k][m] = spearman(ok_inputs[m][k], ok_metrics[m]);
  ResultTable sensitivity;
  sensitivity.name = "sensitivity";
  sensitivity.worst_by = "spearman_rho";  // the report shows the strongest correlations
  sensitivity.title = "Rank correlation (Spearman) of each input with each metric";
  sensitivity.in_report = false;
  // Rank correlations change only when two samples' metrics swap order, which values within their
  // residuals can do for two neighbours: ρ then moves by about 12/n² (3e-4 at n = 200); measured
  // 0 on the default study.
  const double rho_tolerance = ok > 0 ? std::max(1e-9, 24.0 / (double(ok) * double(ok))) : 0.0;
  sensitivity.columns = {{"metric", 0}, {"input", 0}, {"spearman_rho", 4, rho_tolerance}, {"rank", 0}};
  ResultTable top;
  top.name = "sensitivity_top";
  top.title = "The three inputs each metric depends on most";
  top.columns = {{"metric", 0}, {"rank", 0}, {"input", 0}, {"spearman_rho", 4, rho_tolerance}};
  const double noise = ok > 0 ? 2.0 / std::sqrt(double(ok)) : kNaN;
  // The summary line speaks of the loaded translation error when it is computed, else of the
  // first metric with a bound, else of the first.
  std::size_t headline_metric = 0;
  for (std::size_t m = n_m; m-- > 0;)
    if (std::isfinite(s_.metrics[m].bound) || s_.metrics[m].name == "loaded_max_translation_error_um") headline_metric = m;
  for (std::size_t m = 0; m < n_m; ++m)
    if (s_.metrics[m].name == "loaded_max_translation_error_um") headline_metric = m;
  std::string headline;
  for (std::size_t m = 0; m < n_m; ++m) {
    std::vector<std::size_t> order(n_in);
    for (std::size_t k = 0; k < n_in; ++k) order[k] = k;
    const auto magnitude = [&](std::size_t k) { return std::isfinite(rho[k][m]) ? std::abs(rho[k][m]) : -1.0; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return magnitude(a) > magnitude(b); });
    for (std::size_t r = 0; r < n_in; ++r) {
      const std::size_t k = order[r];
      const std::string status = std::isfinite(rho[k][m]) ? "ok" : "no correlation: too few samples, or a constant input or metric";
      sensitivity.addRow({Cell::of(s_.metrics[m].name), Cell::of(s_.inputs[k].path), Cell::of(rho[k][m]), Cell::of(double(r + 1))}, status);
      if (r < 3) top.addRow({Cell::of(s_.metrics[m].name), Cell::of(double(r + 1)), Cell::of(s_.inputs[k].path), Cell::of(rho[k][m])}, status);
    }
    if (m == headline_metric && n_in > 0 && std::isfinite(rho[order[0]][m]))
      headline = "; " + s_.metrics[m].name + " depends most on " + s_.inputs[order[0]].path + " (rho " +
                 formatNumber(rho[order[0]][m], 2) + ")";
  }
  const std::string noise_note = ok == 0 ? std::string("With no sample ok there is no correlation to tell from none.")
                                         : "With " + std::to_string(ok) + " samples a correlation within +-" + formatNumber(noise, 2) +
                                               " (2/sqrt(n)) cannot be told from none.";
  sensitivity.notes = "Over the samples whose status is ok; rank 1 is the largest magnitude. " + noise_note;
  top.notes = noise_note;
  result.tables.push_back(std::move(top));
  result.tables.push_back(std::move(sensitivity));
  result.tables.push_back(samplesTable(rows));
  result.plots.push_back(histogramPlot(s_, ok_metrics, nominal.values));
  if (n_in > 0 && ok >= 3) result.plots.push_back(tornadoPlot(s_, rho, ok));  // fewer samples rank nothing
  // The summary line: samples, and the first bounded metric's P95 and yield.
  std::string line = std::to_string(rows.size()) + " samples, " + std::to_string(rows.size() - ok) + " not ok";
  for (const auto& [why, count] : reasons) line += (line.back() == 'k' ? " (" : ", ") + std::to_string(count) + " " + why;
  if (!reasons.empty()) line += ")";
  const ResultTable& summary = result.table("summary");
  if (n_m > 0 && summary.status[headline_metric] == "ok") {
    const std::size_t m = headline_metric;
    line += "; " + s_.metrics[m].name + " P95 " + formatNumber(summary.cell(m, "p95").number, 4);
    if (std::isfinite(s_.metrics[m].bound))
      line += " (requirement " + formatNumber(s_.metrics[m].bound, 4) + ", " +
              formatNumber(summary.cell(m, "within_requirement_percent").number, 3) + " % within)";
  }
  result.summary = line + headline;
  // The key figures: each bounded metric at the 95th percentile of its bad side (P95 of an error,
  // P5 of a stiffness, safety factor or frequency), with the share of the samples within.
  for (std::size_t m = 0; m < n_m; ++m) {
    const Metric& metric = s_.metrics[m];
    if (!std::isfinite(metric.bound)) continue;
    KeyFigure f;
    f.what = metric.name + (metric.upper ? " at P95" : " at P5");
    const double value = summary.cell(m, metric.upper ? "p95" : "p5").number;
    f.required = metric.requirement;
    if (summary.status[m] != "ok" || !std::isfinite(value)) {
      f.value = "not computed: " + summary.status[m];
      f.verdict = KeyFigure::Verdict::kFails;
    } else {
      f.value = formatNumber(value, 4);
      f.verdict = (metric.upper ? value <= metric.bound : value >= metric.bound) ? KeyFigure::Verdict::kMeets
                                                                                  : KeyFigure::Verdict::kFails;
      f.detail = formatNumber(summary.cell(m, "within_requirement_percent").number, 3) + " % of the samples within";
    }
    result.figures.push_back(std::move(f));
  }
  return result;
}

std::unique_ptr<ScenarioJob> readMonteCarlo(KindInput& in) {
  std::unique_ptr<Study> study = readStudy(in);
  if (!study) return nullptr;
  return std::make_unique<MonteCarloJob>(std::move(*study));
}

}  // namespace

ScenarioKind monteCarloKind() {
  return {"monte_carlo",
          "tolerance study: distributions on any number of the hexapod (joints, per-leg and per-hinge values) by key path; "
          "per sample Table 3 errors (rigid and compensated), lateral stiffness, sag, safety and first modes; summary, "
          "sensitivities, histograms; shards merge into one run's results",
          readMonteCarlo};
}

}  // namespace hexbench::sim
