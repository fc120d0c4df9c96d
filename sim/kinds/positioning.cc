// The paper's resolution and repeatability experiments (sections 6.3, 6.4) on the virtual rig.
//
// Tests: tests/sim/rig/positioning_test.cc (the rig), tests/sim/kinds/scenario_test.cc and
//  failed_solves_test.cc.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>

#include "common/text.h"
#include "common/units.h"
#include "sim/report/plot.h"
#include "sim/report/progress.h"
#include "sim/kinds/key_figures.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/table3_moves.h"
#include "sim/kinds/pose_input.h"
#include "sim/rig/positioning_rig.h"
#include "sim/rig/reading_statistics.h"

namespace hexbench::sim {
namespace {

using kinematics::Pose;
using units::kArcsec;
using units::kUm;

const char* axisName(int axis) { return kinematics::kPoseAxisNames[std::size_t(axis)]; }

int axisIndex(const std::string& name) {
  for (int k = 0; k < 6; ++k)
    if (name == axisName(k)) return k;
  return -1;
}

// Every configuration of the error-source table: all on, then each source off in turn.
std::vector<std::pair<std::string, ErrorSources>> configurations() {
  std::vector<std::pair<std::string, ErrorSources>> out{{"all sources", ErrorSources{}}};
  for (const std::string& name : ErrorSources::names()) {
    ErrorSources s;
    s.set(name, false);
    out.push_back({"without " + name, s});
  }
  out.push_back({"no source", ErrorSources::none()});
  return out;
}

// The gnuplot script of a plot with one data block per tested axis (translation first, then
// rotation): two panels, one per axis and unit; `plot` gives the plot command of a panel from its
// block index, unit and axis name.
std::string twoAxisPlotScript(const std::string& xlabel, const std::string& quantity, int translation_axis, int rotation_axis,
                              const std::function<std::string(int, const std::string&, const std::string&)>& plot) {
  std::string s = "set multiplot layout 2,1 title TITLE\nset grid\nset key below font ',9' maxrows 3\nset xlabel " +
                  gnuplotString(xlabel) + "\n";
  for (int block = 0; block < 2; ++block) {
    const std::string axis = axisName(block == 0 ? translation_axis : rotation_axis), unit = block == 0 ? "um" : "arcsec";
    s += "set title '" + axis + " axis'\nset ylabel '" + quantity + " (" + unit + ")'\n" + plot(block, unit, axis) + "\n";
  }
  return s + "unset multiplot\n";
}

// The measurement chain and the lab, from the scenario's `sensors` map (units in the keys).
SensorParameters readSensors(YamlMap& parameters) {
  YamlMap m = parameters.map("sensors");
  SensorParameters s;
  s.resolution = m.quantity("resolution_um", Range::nonNegative(1e3));
  s.linear_error = m.quantity("linear_error_ratio", Range::nonNegative(0.1));
  s.range = m.quantity("range_mm", Range::physical(1e-3, 1e3, "a sensor's range between 1 um and 1 m"));
  s.noise = m.quantity("noise_um", Range::nonNegative(1e3));
  s.sample_rate = m.quantity("sample_rate_Hz", Range::physical(0.1, 1e6, "a sensor reads between 0.1 Hz and 1 MHz"));
  s.gross_error_probability = m.quantity("gross_error_probability", Range::closed(0, 1));
  s.gross_error_magnitude = m.quantity("gross_error_um", Range::nonNegative(1e3));
  s.lever = m.quantity("rotation_lever_mm", Range::physical(1.0, 1e4, "a lever between 1 mm and 10 m"));
  s.vibration = m.quantity("vibration_um", Range::nonNegative(1e3));
  s.thermal_drift_rate = m.quantity("thermal_drift_K_per_s", Range::closed(-1, 1));
  s.thermal_gradient = m.quantity("thermal_gradient_ratio", Range::closed(0, 10));
  m.finish();
  return s;
}

// Empty when every reading of the rig was inside the sensor's linear range, else what is wrong.
std::string rangeStatus(const PositioningRig& rig, const SensorParameters& sensors) {
  if (rig.outOfRangeReadings() == 0) return "";
  return std::to_string(rig.outOfRangeReadings()) + " readings outside the sensor's linear range (+-" +
         formatNumber(0.5 * sensors.range / units::kMm) + " mm about home, range_mm " +
         formatNumber(sensors.range / units::kMm) + "): no result";
}

// What both experiments share: the two axes they test, the dwell times and the sensors.
struct ExperimentSetup {
  int translation_axis = 0, rotation_axis = 5;
  double sample_time = 0.0, settle_time = 0.0;  // s
  SensorParameters sensors;
};

ExperimentSetup readSetup(KindInput& in) {
  YamlMap& parameters = in.parameters;
  ExperimentSetup s;
  s.translation_axis = axisIndex(parameters.choice("translation_axis", {"x", "y", "z"}));
  s.rotation_axis = axisIndex(parameters.choice("rotation_axis", {"alpha", "beta", "gamma"}));
  s.sample_time = parameters.quantity("sample_time_s", Range::physical(1e-3, 600, "a reading of 1 ms to 10 min"));
  s.settle_time = parameters.quantity("settle_time_s", Range::nonNegative(600));
  s.sensors = readSensors(parameters);
  // The statistics of a segment (eqs. 17-27) need two readings of it at least.
  const double readings = std::max(1.0, double(std::lround(s.sample_time * s.sensors.sample_rate)));  // as the rig reads
  if (in.clean() && !(readings >= 2.0))
    in.problem(parameters, "sample_time_s", formatNumber(s.sample_time),
               "gives " + formatNumber(readings) + " reading(s) per segment at the sensors' sample_rate_Hz " +
                   formatNumber(s.sensors.sample_rate) + "; a segment needs two at least: sample_time_s >= " +
                   formatNumber(1.5 / s.sensors.sample_rate, 4) + " s");
  return s;
}

// One run of an experiment: one error-source configuration, one tested axis, a fresh rig.
struct ExperimentRun {
  const std::string& label;
  int axis;
  double step;  // m or rad
  PositioningRig& rig;
  bool plotted() const { return label == "all sources"; }  // the plots show the first configuration
};

// What both experiments are: the hexapod, the setup, a step per axis and the seed; each runs
// every error-source configuration on both axes and writes one row per run.
class ExperimentJob : public ScenarioJob {
 public:
  ExperimentJob(HexapodConfig config, StaticOptions solver, ExperimentSetup setup, double translation_step,
                double rotation_step, std::uint64_t seed)
      : config_(std::move(config)), solver_(solver), setup_(setup), translation_step_(translation_step),
        rotation_step_(rotation_step), seed_(seed) {}

 protected:
  // Calls `f` for every run; a run whose equilibrium solve fails goes to `failed` with the
  // reason instead. The rigs' solves are counted in `result`.
  template <class F, class G>
  void forEachRun(ResultSet& result, F&& f, G&& failed) const {
    const auto runs = configurations();
    std::size_t done = 0;
    for (const auto& [label, sources] : runs)
      for (const int axis : {setup_.translation_axis, setup_.rotation_axis}) {
        reportProgress(done++, 2 * runs.size());
        PositioningRig rig(config_, sources, setup_.sensors, seed_, solver_);
        const ExperimentRun run{label, axis, axis < 3 ? translation_step_ : rotation_step_, rig};
        try {
          f(run);
        } catch (const SolveFailed& e) {
          failed(run, std::string("a solve did not converge: ") + e.what());
        }
        tally(result, rig.solverCounters());
      }
  }

  // One row: sources, axis, unit, step, then the measured values (empty when a reading left the
  // sensor's range or a solve failed: `failure` says why), a finding in words when the
  // experiment has one (resolution's "resolved"), the references, and the verdict ("-" without a
  // result, for the finding too).
  void addRow(ResultTable& t, const ExperimentRun& run, const std::vector<double>& measured,
              const std::vector<double>& references, const std::string& verdict, const std::string& failure = "",
              const std::optional<std::string>& finding = std::nullopt) const {
    const std::string problem = failure.empty() ? rangeStatus(run.rig, setup_.sensors) : failure;
    const double unit = units::poseAxisUnit(run.axis).to_si;
    std::vector<Cell> cells{Cell::of(run.label), Cell::of(std::string(axisName(run.axis))),
                            Cell::of(std::string(units::poseAxisUnit(run.axis).name())), Cell::of(run.step / unit)};
    for (const double v : measured) cells.push_back(Cell::of(problem.empty() ? v : std::numeric_limits<double>::quiet_NaN()));
    if (finding) cells.push_back(Cell::of(problem.empty() ? *finding : std::string("-")));
    for (const double v : references) cells.push_back(Cell::of(v));
    cells.push_back(Cell::of(problem.empty() ? verdict : std::string("-")));
    t.addRow(std::move(cells), problem.empty() ? "ok" : problem);
  }

  // The requirement of an experiment's quantity (translation or rotation by the axis) on `axis`.
  const Requirement* requirementOn(Quantity translation, Quantity rotation, int axis) const {
    return config_.requirements.find(axis < 3 ? translation : rotation, LoadCase::kWithPayload, axis);
  }
  // The requirement in the axis's row unit, and the reference, NaN where the file declares none.
  double inRowUnit(const Requirement* r) const { return r != nullptr ? r->reported() : std::numeric_limits<double>::quiet_NaN(); }
  double referenceOf(ReferenceId translation, ReferenceId rotation, int axis) const {
    const Reference* r = config_.requirements.reference(axis < 3 ? translation : rotation);
    return r != nullptr ? r->reported() : std::numeric_limits<double>::quiet_NaN();
  }
  bool declares(ReferenceId translation, ReferenceId rotation) const {
    return config_.requirements.reference(translation) != nullptr || config_.requirements.reference(rotation) != nullptr;
  }

  // The plot script: one data block per tested axis (translation first), drawn with `style`.
  std::string plotScript(const std::string& xlabel, const std::string& quantity,
                         const std::function<std::string(int, const std::string&, const std::string&)>& plot) const {
    return twoAxisPlotScript(xlabel, quantity, setup_.translation_axis, setup_.rotation_axis, plot);
  }

  // The table, plots and summary of an experiment, with its key figures: each tested axis with
  // every error source on, in `measured` (the column of the figure), against the requirement on
  // `translation` or `rotation`.
  ResultSet result(ResultSet r, ResultTable table, std::vector<Plot> plots, const std::string& experiment, Quantity translation,
                   Quantity rotation, const std::string& measured) const {
    for (std::size_t row = 0; row < table.rows.size(); ++row) {
      if (table.cell(row, "sources").text != "all sources") continue;
      const std::string axis = table.cell(row, "axis").text, unit = table.cell(row, "unit").text;
      const int index = axisIndex(axis);
      const Requirement* req = requirementOn(translation, rotation, index);
      KeyFigure f;
      f.what = experiment + " along " + axis + ", every error source on";
      const Cell& value = table.cell(row, measured);
      const std::string step = formatNumber(table.cell(row, "step").number, 3) + " " + unit;
      const bool resolution = measured == "estimated_step";
      if (table.status[row] != "ok") f.value = "not measured: " + table.status[row];
      else if (resolution)
        f.value = "a " + step + " step " + (table.cell(row, "resolved").text == "yes" ? "resolved" : "not resolved") +
                  " (estimated " + formatNumber(value.number, 3) + " " + unit + ")";
      else f.value = "+-" + formatNumber(value.number, 3) + " " + unit + " (moves of " + step + ")";
      f.required = req != nullptr ? req->bound() : kNoRequirement;
      const std::string verdict = table.cell(row, "meets_requirement").text;
      if (req == nullptr) f.verdict = KeyFigure::Verdict::kUndeclared;
      else if (verdict == "yes") f.verdict = KeyFigure::Verdict::kMeets;
      else if (verdict == "no") f.verdict = KeyFigure::Verdict::kFails;
      else f.verdict = KeyFigure::Verdict::kNotShown, f.detail = verdict;  // not measured, or neither met nor missed
      r.figures.push_back(std::move(f));
    }
    r.tables.push_back(std::move(table));
    r.plots = std::move(plots);
    r.summary = experiment + " with " + std::to_string(configurations().size()) + " error-source configurations";
    return r;
  }

  Json setupInputs() const {
    return {{"translation_axis", axisName(setup_.translation_axis)},
            {"rotation_axis", axisName(setup_.rotation_axis)},
            {"sample_time_s", setup_.sample_time},
            {"settle_time_s", setup_.settle_time},
            {"sensors", {{"resolution_um", setup_.sensors.resolution / units::kUm},
                         {"linear_error_ratio", setup_.sensors.linear_error},
                         {"range_mm", setup_.sensors.range / units::kMm},
                         {"noise_um", setup_.sensors.noise / units::kUm},
                         {"sample_rate_Hz", setup_.sensors.sample_rate},
                         {"gross_error_probability", setup_.sensors.gross_error_probability},
                         {"gross_error_um", setup_.sensors.gross_error_magnitude / units::kUm},
                         {"rotation_lever_mm", setup_.sensors.lever / units::kMm},
                         {"vibration_um", setup_.sensors.vibration / units::kUm},
                         {"thermal_drift_K_per_s", setup_.sensors.thermal_drift_rate},
                         {"thermal_gradient_ratio", setup_.sensors.thermal_gradient}}}};
  }

  HexapodConfig config_;
  StaticOptions solver_;
  ExperimentSetup setup_;
  double translation_step_, rotation_step_;
  std::uint64_t seed_;
};

// --- resolution --------------------------------------------------------------------------------

class ResolutionJob : public ExperimentJob {
 public:
  ResolutionJob(HexapodConfig config, StaticOptions solver, ExperimentSetup setup, double translation_step,
                double rotation_step, int segments, std::uint64_t seed)
      : ExperimentJob(std::move(config), solver, setup, translation_step, rotation_step, seed), segments_(segments) {}

  ResultSet run() const override {
    ResultTable t;
    t.name = "resolution";
    t.title = "Table 4 analogue: steps estimated by the paper's statistics (eqs. 17-27)";
    const double tol = 1e-9;
    t.columns = {{"sources", 0}, {"axis", 0}, {"unit", 0}, {"step", 4, tol}, {"estimated_step", 4, tol},
                 {"minus_3_sigma", 4, tol}, {"plus_3_sigma", 4, tol}, {"rejected_readings", 0}, {"resolved", 0}};
    const bool referenced = declares(ReferenceId::kResolutionTranslation, ReferenceId::kResolutionRotation);
    if (referenced) t.columns.push_back({"reference", 2});
    t.columns.push_back({"required_max", 2});
    t.columns.push_back({"meets_requirement", 0});
    // The resolved cell, then the reference (when declared) and the requirement; the verdict: a
    // resolved step no larger than the requirement shows it is met, a step the rig does not
    // resolve that is no larger than it shows it is not, a larger step shows neither.
    const auto extra = [&](int axis) {
      std::vector<double> v;
      if (referenced) v.push_back(referenceOf(ReferenceId::kResolutionTranslation, ReferenceId::kResolutionRotation, axis));
      v.push_back(inRowUnit(requirementOn(Quantity::kResolutionTranslation, Quantity::kResolutionRotation, axis)));
      return v;
    };
    const auto verdictOf = [&](int axis, double step, bool resolved_step) -> std::string {
      const Requirement* r = requirementOn(Quantity::kResolutionTranslation, Quantity::kResolutionRotation, axis);
      if (r == nullptr) return kNoRequirement;
      // A resolved step no larger than the requirement shows it met; a step at the requirement
      // that is not resolved shows it missed; any other outcome shows neither.
      if (resolved_step) return r->met(step) ? "yes" : "not shown: the step is above the requirement";
      return std::abs(step - r->value) <= 1e-9 * r->value ? "no" : "not shown: a step other than the requirement was not resolved";
    };
    Plot steps, errors;
    steps.name = "resolution_steps";
    steps.title = "Readings through the steps (all sources), like Fig. 15";
    errors.name = "resolution_errors";
    errors.title = "Reading minus theoretical value per segment (all sources), like Fig. 16";
    ResultSet out;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    // Where the plotted run's data began: a run that fails takes its readings out again and
    // leaves an empty block, so that the other axis's block keeps its index.
    std::size_t steps_mark = 0, errors_mark = 0;
    forEachRun(out, [&](const ExperimentRun& run) {
      steps_mark = steps.data.size();
      errors_mark = errors.data.size();
      const int axis = run.axis;
      const double step = run.step, unit = units::poseAxisUnit(axis).to_si;
      PositioningRig& rig = run.rig;
      const Pose home = rig.geometry().homePose();
      // Take up the lost motion in the direction of the steps, then read the start.
      Pose start = home;
      start[axis] -= 20.0 * step;
      rig.command(start, setup_.settle_time);
      rig.command(home, setup_.settle_time);
      const double baseline = mean(rig.read(rig.command(home, setup_.settle_time), axis, 1.0));
      std::vector<std::vector<double>> segments;
      std::vector<double> theoretical;
      double time = 0.0;
      for (int j = 1; j <= segments_; ++j) {
        Pose target = home;
        target[axis] += j * step;
        const Pose reached = rig.command(target, setup_.settle_time);
        std::vector<double> readings = rig.read(reached, axis, setup_.sample_time);
        for (double& r : readings) r -= baseline;
        if (run.plotted()) {
          for (const double r : readings) {
            char line[96];
            std::snprintf(line, sizeof line, "%.6g %.9g %.9g\n", time, r / unit, j * step / unit);
            steps.data += line;
            time += 1.0 / setup_.sensors.sample_rate;
          }
          for (std::size_t i = 0; i < readings.size(); ++i) {
            char line[64];
            std::snprintf(line, sizeof line, "%.6g %.9g\n", j + double(i) / double(readings.size()),
                          (readings[i] - j * step) / unit);
            errors.data += line;
          }
        }
        segments.push_back(std::move(readings));
        theoretical.push_back(j * step);
      }
      if (run.plotted()) {
        steps.data += "\n\n";
        errors.data += "\n\n";
      }
      const StepEstimate e = estimateStep(segments, theoretical, step);
      const bool resolved = e.lower() > 0.0 && std::abs(e.step - step) < 0.5 * step;
      addRow(t, run, {e.step / unit, e.lower() / unit, e.upper() / unit, double(e.rejected)}, extra(axis),
             verdictOf(axis, step, resolved), "", std::string(resolved ? "yes" : "no"));
    }, [&](const ExperimentRun& run, const std::string& why) {
      addRow(t, run, {nan, nan, nan, nan}, extra(run.axis), "-", why, std::string("no"));
      if (run.plotted()) {
        steps.data.resize(steps_mark);
        errors.data.resize(errors_mark);
        steps.data += "nan nan nan\n\n\n";
        errors.data += "nan nan\n\n\n";
      }
    });
    const SensorParameters& sensor = setup_.sensors;
    t.notes = "Segments of one step each, read by a laser sensor (" + formatNumber(sensor.resolution / kUm) +
              " um resolution, linear error up to " + formatNumber(100.0 * sensor.linear_error) + " % of the reading, range " +
              formatNumber(sensor.range / units::kMm) + " mm, noise, ambient vibration and occasional shocks; rotations "
              "from arctan(H/R), eq. 16), cleaned by the 3-sigma rule (eq. 20), step estimated by eq. 27 with the pooled "
              "sigma of eq. 26. A step counts as resolved when its -3 sigma bound is above zero and the estimate is "
              "within half a step of the command. The rows with one source off show which source limits the "
              "resolution. " + requirementsSentence(config_.requirements, {Quantity::kResolutionTranslation,
                                                                          Quantity::kResolutionRotation}) +
              (referenced ? " " + referencesSentence(config_.requirements, {ReferenceId::kResolutionTranslation,
                                                                           ReferenceId::kResolutionRotation})
                          : std::string());
    steps.script = plotScript("time (s)", "reading from the start", [](int block, const std::string& unit, const std::string&) {
      const std::string b = "'DATA' index " + std::to_string(block);
      return "plot " + b + " using 1:2 with points pt 7 ps 0.25 lt 1 title 'sensor readings', " + b +
             " using 1:3 with steps lt 4 lw 2 title 'commanded (" + unit + ")'";
    });
    errors.script = plotScript("segment (one commanded step each)", "reading minus commanded",
                               [](int block, const std::string&, const std::string&) {
                                 return "plot 'DATA' index " + std::to_string(block) +
                                        " using 1:2 with points pt 7 ps 0.25 lt 1 title 'readings', 0 with lines lt 7 dt 2 "
                                        "title 'commanded'";
                               });
    steps.height = errors.height = 900;
    return result(std::move(out), std::move(t), {std::move(steps), std::move(errors)}, "resolution", Quantity::kResolutionTranslation,
                  Quantity::kResolutionRotation, "estimated_step");
  }
  Json inputs() const override {
    Json json = setupInputs();
    json["translation_step_um"] = translation_step_ / kUm;
    json["rotation_step_arcsec"] = rotation_step_ / kArcsec;
    json["segments"] = segments_;
    return json;
  }

 private:
  int segments_;
};

// --- repeatability -----------------------------------------------------------------------------

class RepeatabilityJob : public ExperimentJob {
 public:
  RepeatabilityJob(HexapodConfig config, StaticOptions solver, ExperimentSetup setup, double translation_step,
                   double rotation_step, int cycles, std::uint64_t seed)
      : ExperimentJob(std::move(config), solver, setup, translation_step, rotation_step, seed), cycles_(cycles) {}

  ResultSet run() const override {
    ResultTable t;
    t.name = "repeatability";
    t.title = "Bidirectional repeatability (0 -> -S -> 0 -> +S -> 0, repeated)";
    const double tol = 1e-9;
    t.columns = {{"sources", 0}, {"axis", 0}, {"unit", 0}, {"step", 4, tol}, {"repeatability_plus_minus", 4, tol}};
    const bool referenced = declares(ReferenceId::kRepeatabilityTranslation, ReferenceId::kRepeatabilityRotation);
    if (referenced) t.columns.push_back({"reference_plus_minus", 2});
    t.columns.push_back({"required_plus_minus", 2});
    t.columns.push_back({"meets_requirement", 0});
    const auto requirement = [&](int axis) {
      return requirementOn(Quantity::kRepeatabilityTranslation, Quantity::kRepeatabilityRotation, axis);
    };
    const auto bound = [&](int axis) { return inRowUnit(requirement(axis)); };
    const auto references = [&](int axis) {
      std::vector<double> v;
      if (referenced) v.push_back(referenceOf(ReferenceId::kRepeatabilityTranslation, ReferenceId::kRepeatabilityRotation, axis));
      v.push_back(bound(axis));
      return v;
    };
    const auto verdict = [&](int axis, double measured) -> std::string {
      const Requirement* r = requirement(axis);
      if (r == nullptr) return kNoRequirement;
      return r->met(measured * units::poseAxisUnit(axis).to_si) ? "yes" : "no";
    };
    Plot plot;
    plot.name = "repeatability";
    plot.title = "Repeatability like Fig. 17: each visit's reading about the mean at its target (all sources)";
    std::array<std::array<double, 3>, 2> mean_offsets{};  // per axis: the mean reading minus the command at -S, 0, +S
    ResultSet out;
    forEachRun(out, [&](const ExperimentRun& run) {
      const int axis = run.axis;
      const double S = run.step, unit = units::poseAxisUnit(axis).to_si;
      PositioningRig& rig = run.rig;
      const Pose home = rig.geometry().homePose();
      // Positions of a cycle: −S, 0 (from below), +S, 0 (from above).
      const double offsets[4] = {-S, 0.0, S, 0.0};
      std::vector<double> at[4];
      rig.command(home, setup_.settle_time);
      for (int c = 0; c < cycles_; ++c) {
        for (int k = 0; k < 4; ++k) {
          Pose target = home;
          target[axis] += offsets[k];
          const double reading = mean(rig.read(rig.command(target, setup_.settle_time), axis, setup_.sample_time));
          at[k].push_back(reading);
        }
      }
      // Zero is reached from both sides in every cycle, so its spread is the bidirectional one
      // (lost motion shows there); ±S are reached from one side each.
      std::vector<double> zero = at[1];
      zero.insert(zero.end(), at[3].begin(), at[3].end());
      if (run.plotted()) {
        // Each visit's deviation from the mean reading at its target (0 from both sides pooled,
        // as the repeatability is), and the target's mean offset from the command for the key.
        const double means[4] = {mean(at[0]), mean(zero), mean(at[2]), mean(zero)};
        for (int c = 0; c < cycles_; ++c)
          for (int k = 0; k < 4; ++k) {
            char line[128];
            std::snprintf(line, sizeof line, "%d %.9g %d %.9g\n", 4 * c + k, (at[k][std::size_t(c)] - means[k]) / unit, k,
                          (means[k] - offsets[k]) / unit);
            plot.data += line;
          }
        plot.data += "\n\n";
        mean_offsets[axis < 3 ? 0 : 1] = {(means[0] - offsets[0]) / unit, (means[1] - offsets[1]) / unit,
                                          (means[2] - offsets[2]) / unit};
      }
      double worst = 0.0;
      for (const std::vector<double>* readings : {&at[0], &zero, &at[2]}) {
        const auto [lo, hi] = std::minmax_element(readings->begin(), readings->end());
        worst = std::max(worst, 0.5 * (*hi - *lo));
      }
      addRow(t, run, {worst / unit}, references(axis), verdict(axis, worst / unit));
    }, [&](const ExperimentRun& run, const std::string& why) {
      addRow(t, run, {std::numeric_limits<double>::quiet_NaN()}, references(run.axis), "-", why);
      if (run.plotted()) {  // an empty block (the other axis keeps its index) and no offsets
        plot.data += "nan nan nan nan\n\n\n";
        const double nan = std::numeric_limits<double>::quiet_NaN();
        mean_offsets[run.axis < 3 ? 0 : 1] = {nan, nan, nan};
      }
    });
    t.notes = "Each cycle visits -S, 0, +S and 0; the repeatability is half the largest spread, over the cycles, of "
              "the mean reading at -S, at +S, or at 0 reached from either side. " +
              requirementsSentence(config_.requirements, {Quantity::kRepeatabilityTranslation, Quantity::kRepeatabilityRotation}) +
              (referenced ? " " + referencesSentence(config_.requirements, {ReferenceId::kRepeatabilityTranslation,
                                                                           ReferenceId::kRepeatabilityRotation})
                          : std::string());
    // Fig. 17's panels: each visit's mean reading about the mean at its target, coloured by the
    // target (-S, 0 from below, +S, 0 from above; the commanded targets and each one's mean
    // offset from the command in the key), and the repeatability requirement as a band.
    plot.script = plotScript("visit (four per cycle: -S, 0, +S, 0)", "reading minus the mean at its target",
                             [&](int block, const std::string& unit, const std::string&) {
                               const double S = block == 0 ? translation_step_ / kUm : rotation_step_ / kArcsec;
                               const double b = bound(block == 0 ? setup_.translation_axis : setup_.rotation_axis);
                               const std::string d = "'DATA' index " + std::to_string(block);
                               const char* names[4] = {"-S", "0 from below", "+S", "0 from above"};
                               const double targets[4] = {-S, 0.0, S, 0.0};
                               const std::array<double, 3>& offset = mean_offsets[std::size_t(block)];
                               std::string s = "plot ";
                               for (int k = 0; k < 4; ++k)
                                 s += d + " using 1:($3 == " + std::to_string(k) + " ? $2 : 1/0) with points pt 7 ps 1 lt " +
                                      std::to_string(k + 1) + " title 'at " + names[k] + ": command " +
                                      formatNumber(targets[k], 4) + " " + unit +
                                      (std::isfinite(offset[std::size_t(k == 3 ? 1 : k)])
                                           ? ", mean offset " + formatNumber(offset[std::size_t(k == 3 ? 1 : k)], 3) + " " + unit
                                           : std::string(", not converged")) +
                                      "', ";
                               // Without a requirement there is no band (and no ", " after the points).
                               if (!std::isfinite(b)) return s.substr(0, s.size() - 2);
                               return s + formatNumber(b) + " with lines lt 7 dt 2 title 'required +-" + formatNumber(b) + " " + unit +
                                      "', " + formatNumber(-b) + " with lines lt 7 dt 2 notitle";
                             });
    plot.height = 900;
    return result(std::move(out), std::move(t), {std::move(plot)}, "repeatability", Quantity::kRepeatabilityTranslation,
                  Quantity::kRepeatabilityRotation, "repeatability_plus_minus");
  }
  Json inputs() const override {
    Json json = setupInputs();
    json["translation_step_mm"] = translation_step_ / units::kMm;
    json["rotation_step_arcsec"] = rotation_step_ / kArcsec;
    json["cycles"] = cycles_;
    return json;
  }

 private:
  int cycles_;
};

}  // namespace

ScenarioKind resolutionKind() {
  return {"resolution",
          "the paper's resolution test: seven one-step segments read by laser sensors, eqs. 17-27, per error source",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const ExperimentSetup setup = readSetup(in);
            const double translation = in.parameters.quantity("translation_step_um", Range::physical(1e-3, 1e3, "a step between 1 nm and 1 mm"));
            const double rotation = in.parameters.quantity("rotation_step_arcsec", Range::physical(1e-3, 3600, "a step between 0.001 arcsec and 1 deg"));
            const int segments = in.parameters.integer("segments", Range::closed(2, 100));
            return std::make_unique<ResolutionJob>(in.context.hexapod, in.context.solver, setup, translation, rotation,
                                                   segments, in.context.seed);
          }};
}

ScenarioKind repeatabilityKind() {
  return {"repeatability",
          "the paper's bidirectional repeatability test (0, -S, 0, +S, 0 repeated) on the virtual rig, per error source",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            const ExperimentSetup setup = readSetup(in);
            const double translation = in.parameters.quantity("translation_step_mm", Range::physical(1e-4, 10, "a step between 0.1 um and 10 mm"));
            const double rotation = in.parameters.quantity("rotation_step_arcsec", Range::physical(1e-2, 7200, "a step between 0.01 arcsec and 2 deg"));
            const int cycles = in.parameters.integer("cycles", Range::closed(2, 100));
            return std::make_unique<RepeatabilityJob>(in.context.hexapod, in.context.solver, setup, translation, rotation,
                                                      cycles, in.context.seed);
          }};
}

}  // namespace hexbench::sim
