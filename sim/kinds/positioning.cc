// The paper's resolution and repeatability experiments (sections 6.3, 6.4) on the virtual rig.
#include <algorithm>
#include <cmath>
#include <limits>

#include "common/paper.h"
#include "common/text.h"
#include "common/units.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/pose_input.h"
#include "sim/rig/positioning_rig.h"
#include "sim/rig/statistics.h"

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
// rotation), both drawn with `style`.
std::string twoAxisPlotScript(const std::string& xlabel, const std::string& ylabel, const std::string& style,
                              int translation_axis, int rotation_axis) {
  return "set xlabel '" + xlabel + "'\nset ylabel '" + ylabel + "'\nset grid\nplot 'DATA' index 0 using 1:2 with " +
         style + " title '" + axisName(translation_axis) + " (um)', 'DATA' index 1 using 1:2 with " + style + " title '" +
         axisName(rotation_axis) + " (arcsec)'\n";
}

// The measurement chain and the lab, from the scenario's `sensors` map (units in the keys).
SensorParameters readSensors(YamlMap& parameters) {
  YamlMap m = parameters.map("sensors");
  SensorParameters s;
  s.resolution = m.quantity("resolution_um", Range::nonNegative(1e3));
  s.linear_error = m.quantity("linear_error_ratio", Range::nonNegative(0.1));
  s.range = m.quantity("range_mm", Range::positive(1e3));
  s.noise = m.quantity("noise_um", Range::nonNegative(1e3));
  s.sample_rate = m.quantity("sample_rate_Hz", Range::positive(1e6));
  s.gross_error_probability = m.quantity("gross_error_probability", Range::closed(0, 1));
  s.gross_error_magnitude = m.quantity("gross_error_um", Range::nonNegative(1e3));
  s.lever = m.quantity("rotation_lever_mm", Range::positive(1e4));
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

ExperimentSetup readSetup(YamlMap& parameters) {
  ExperimentSetup s;
  s.translation_axis = axisIndex(parameters.choice("translation_axis", {"x", "y", "z"}));
  s.rotation_axis = axisIndex(parameters.choice("rotation_axis", {"alpha", "beta", "gamma"}));
  s.sample_time = parameters.quantity("sample_time_s", Range::positive(600));
  s.settle_time = parameters.quantity("settle_time_s", Range::nonNegative(600));
  s.sensors = readSensors(parameters);
  return s;
}

Json setupJson(const ExperimentSetup& s) {
  return {{"translation_axis", axisName(s.translation_axis)},
          {"rotation_axis", axisName(s.rotation_axis)},
          {"sample_time_s", s.sample_time},
          {"settle_time_s", s.settle_time}};
}

// --- resolution --------------------------------------------------------------------------------

struct ResolutionParameters {
  ExperimentSetup setup;
  double translation_step = 0.3e-6, rotation_step = 0.5 * kArcsec;
  int segments = 7;
};

class ResolutionJob : public ScenarioJob {
 public:
  ResolutionJob(HexapodConfig config, ResolutionParameters p, std::uint64_t seed)
      : config_(std::move(config)), p_(p), seed_(seed) {}

  ResultSet run() const override {
    ResultTable t;
    t.name = "resolution";
    t.title = "Table 4 analogue: steps estimated by the paper's statistics (eqs. 17-27)";
    const double tol = 1e-9;
    t.columns = {{"sources", 0}, {"axis", 0}, {"unit", 0}, {"step", 4, tol}, {"estimated_step", 4, tol},
                 {"minus_3_sigma", 4, tol}, {"plus_3_sigma", 4, tol}, {"rejected_readings", 0}, {"resolved", 0}};
    Plot steps, errors;
    steps.name = "resolution_steps";
    steps.title = "Readings through the steps (all sources), like Fig. 15";
    errors.name = "resolution_errors";
    errors.title = "Reading minus theoretical value per segment (all sources), like Fig. 16";
    for (const auto& [label, sources] : configurations()) {
      for (const int axis : {p_.setup.translation_axis, p_.setup.rotation_axis}) {
        const double step = axis < 3 ? p_.translation_step : p_.rotation_step;
        PositioningRig rig(config_, sources, p_.setup.sensors, seed_);
        const Pose home = rig.geometry().homePose();
        // Take up the lost motion in the direction of the steps, then read the start.
        Pose start = home;
        start[axis] -= 20.0 * step;
        rig.command(start, p_.setup.settle_time);
        rig.command(home, p_.setup.settle_time);
        const double baseline = mean(rig.read(rig.command(home, p_.setup.settle_time), axis, 1.0));
        std::vector<std::vector<double>> segments;
        std::vector<double> theoretical;
        double time = 0.0;
        for (int j = 1; j <= p_.segments; ++j) {
          Pose target = home;
          target[axis] += j * step;
          const Pose reached = rig.command(target, p_.setup.settle_time);
          std::vector<double> readings = rig.read(reached, axis, p_.setup.sample_time);
          for (double& r : readings) r -= baseline;
          if (label == "all sources") {
            for (const double r : readings) {
              char line[64];
              std::snprintf(line, sizeof line, "%.6g %.9g\n", time, r / reportUnit(axis));
              steps.data += line;
              time += 1.0 / p_.setup.sensors.sample_rate;
            }
            for (std::size_t i = 0; i < readings.size(); ++i) {
              char line[64];
              std::snprintf(line, sizeof line, "%.6g %.9g\n", j + double(i) / double(readings.size()),
                            (readings[i] - j * step) / reportUnit(axis));
              errors.data += line;
            }
          }
          segments.push_back(std::move(readings));
          theoretical.push_back(j * step);
        }
        if (label == "all sources") {
          steps.data += "\n\n";
          errors.data += "\n\n";
        }
        const StepEstimate e = estimateStep(segments, theoretical, step);
        const bool resolved = e.lower() > 0.0 && std::abs(e.step - step) < 0.5 * step;
        const std::string range = rangeStatus(rig, p_.setup.sensors);
        const double valid = range.empty() ? 1.0 : std::numeric_limits<double>::quiet_NaN();
        t.addRow({Cell::of(label), Cell::of(std::string(axisName(axis))), Cell::of(std::string(reportUnitName(axis))),
                  Cell::of(step / reportUnit(axis)), Cell::of(valid * e.step / reportUnit(axis)),
                  Cell::of(valid * e.lower() / reportUnit(axis)), Cell::of(valid * e.upper() / reportUnit(axis)),
                  Cell::of(valid * e.rejected), Cell::of(std::string(range.empty() ? (resolved ? "yes" : "no") : "-"))},
                 range.empty() ? "ok" : range);
      }
    }
    const SensorParameters& sensor = p_.setup.sensors;
    t.notes = "Segments of one step each, read by a laser sensor (" + formatNumber(sensor.resolution / kUm) +
              " um resolution, linear error up to " + formatNumber(100.0 * sensor.linear_error) + " % of the reading, range " +
              formatNumber(sensor.range / units::kMm) + " mm, noise, ambient vibration and occasional shocks; rotations "
              "from arctan(H/R), eq. 16), cleaned by the 3-sigma rule (eq. 20), step estimated by eq. 27 with the pooled "
              "sigma of eq. 26. A step counts as resolved when its -3 sigma bound is above zero and the estimate is "
              "within half a step of the command. Paper (section " + paper::kTranslationResolution.section + ", Table 4): " +
              paper::kTranslationResolution.printed + " um and " + paper::kRotationResolution.printed +
              " arcsec resolved. The rows with one source off show which source limits the resolution.";
    steps.script = twoAxisPlotScript("time (s)", "reading", "lines", p_.setup.translation_axis, p_.setup.rotation_axis);
    errors.script =
        twoAxisPlotScript("segment", "error", "points pt 7 ps 0.3", p_.setup.translation_axis, p_.setup.rotation_axis);
    ResultSet result;
    result.tables.push_back(std::move(t));
    result.plots.push_back(std::move(steps));
    result.plots.push_back(std::move(errors));
    result.summary = "resolution with " + std::to_string(configurations().size()) + " error-source configurations";
    return result;
  }
  Json inputs() const override {
    Json json = setupJson(p_.setup);
    json["translation_step_um"] = p_.translation_step / kUm;
    json["rotation_step_arcsec"] = p_.rotation_step / kArcsec;
    json["segments"] = p_.segments;
    return json;
  }

 private:
  HexapodConfig config_;
  ResolutionParameters p_;
  std::uint64_t seed_;
};


// --- repeatability -----------------------------------------------------------------------------

struct RepeatabilityParameters {
  ExperimentSetup setup;
  double translation_step = 0.5e-3, rotation_step = 1250 * kArcsec;
  int cycles = 5;
};

class RepeatabilityJob : public ScenarioJob {
 public:
  RepeatabilityJob(HexapodConfig config, RepeatabilityParameters p, std::uint64_t seed)
      : config_(std::move(config)), p_(p), seed_(seed) {}

  ResultSet run() const override {
    ResultTable t;
    t.name = "repeatability";
    t.title = "Bidirectional repeatability (0 -> -S -> 0 -> +S -> 0, repeated)";
    const double tol = 1e-9;
    t.columns = {{"sources", 0}, {"axis", 0}, {"unit", 0}, {"step", 4, tol}, {"repeatability_plus_minus", 4, tol},
                 {"paper_plus_minus", 2}, {"within_paper", 0}};
    Plot plot;
    plot.name = "repeatability";
    plot.title = "Readings at the four positions of each cycle (all sources)";
    for (const auto& [label, sources] : configurations()) {
      for (const int axis : {p_.setup.translation_axis, p_.setup.rotation_axis}) {
        const double S = axis < 3 ? p_.translation_step : p_.rotation_step;
        PositioningRig rig(config_, sources, p_.setup.sensors, seed_);
        const Pose home = rig.geometry().homePose();
        // Positions of a cycle: −S, 0 (from below), +S, 0 (from above).
        const double offsets[4] = {-S, 0.0, S, 0.0};
        std::vector<double> at[4];
        rig.command(home, p_.setup.settle_time);
        for (int c = 0; c < p_.cycles; ++c) {
          for (int k = 0; k < 4; ++k) {
            Pose target = home;
            target[axis] += offsets[k];
            const double reading = mean(rig.read(rig.command(target, p_.setup.settle_time), axis, p_.setup.sample_time));
            at[k].push_back(reading);
            if (label == "all sources") {
              char line[64];
              std::snprintf(line, sizeof line, "%d %.9g\n", 4 * c + k, (reading - offsets[k]) / reportUnit(axis));
              plot.data += line;
            }
          }
        }
        if (label == "all sources") plot.data += "\n\n";
        // Zero is reached from both sides in every cycle, so its spread is the bidirectional one
        // (lost motion shows there); ±S are reached from one side each.
        std::vector<double> zero = at[1];
        zero.insert(zero.end(), at[3].begin(), at[3].end());
        double worst = 0.0;
        for (const std::vector<double>* readings : {&at[0], &zero, &at[2]}) {
          const auto [lo, hi] = std::minmax_element(readings->begin(), readings->end());
          worst = std::max(worst, 0.5 * (*hi - *lo));
        }
        // ± in the row's unit (section 6.4).
        const double bound = (axis < 3 ? paper::kTranslationRepeatability : paper::kRotationRepeatability).value;
        const std::string range = rangeStatus(rig, p_.setup.sensors);
        const double valid = range.empty() ? 1.0 : std::numeric_limits<double>::quiet_NaN();
        t.addRow({Cell::of(label), Cell::of(std::string(axisName(axis))), Cell::of(std::string(reportUnitName(axis))),
                  Cell::of(S / reportUnit(axis)), Cell::of(valid * worst / reportUnit(axis)), Cell::of(bound),
                  Cell::of(std::string(range.empty() ? (worst / reportUnit(axis) <= bound ? "yes" : "no") : "-"))},
                 range.empty() ? "ok" : range);
      }
    }
    t.notes = "Each cycle visits -S, 0, +S and 0; the repeatability is half the largest spread, over the cycles, of "
              "the mean reading at -S, at +S, or at 0 reached from either side. Paper (section " +
              std::string(paper::kTranslationRepeatability.section) + ", Fig. 17): +-" +
              paper::kTranslationRepeatability.printed + " um and +-" + paper::kRotationRepeatability.printed +
              " arcsec with steps of " + paper::kRepeatabilityTranslationStep.printed + " mm and " +
              paper::kRepeatabilityRotationStep.printed + " arcsec.";
    plot.script = twoAxisPlotScript("visit", "reading minus target", "linespoints", p_.setup.translation_axis,
                                    p_.setup.rotation_axis);
    ResultSet result;
    result.tables.push_back(std::move(t));
    result.plots.push_back(std::move(plot));
    result.summary = "repeatability with " + std::to_string(configurations().size()) + " error-source configurations";
    return result;
  }
  Json inputs() const override {
    Json json = setupJson(p_.setup);
    json["translation_step_mm"] = p_.translation_step / units::kMm;
    json["rotation_step_arcsec"] = p_.rotation_step / kArcsec;
    json["cycles"] = p_.cycles;
    return json;
  }

 private:
  HexapodConfig config_;
  RepeatabilityParameters p_;
  std::uint64_t seed_;
};


}  // namespace

ScenarioKind resolutionKind() {
  return {"resolution",
          "the paper's resolution test: seven one-step segments read by laser sensors, eqs. 17-27, per error source",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            ResolutionParameters p;
            p.setup = readSetup(in.parameters);
            p.translation_step = in.parameters.quantity("translation_step_um", Range::positive(1e3));
            p.rotation_step = in.parameters.quantity("rotation_step_arcsec", Range::positive(3600));
            p.segments = in.parameters.integer("segments", Range::closed(2, 100));
            return std::make_unique<ResolutionJob>(in.context.hexapod, p, in.context.seed);
          }};
}

ScenarioKind repeatabilityKind() {
  return {"repeatability",
          "the paper's bidirectional repeatability test (0, -S, 0, +S, 0 repeated) on the virtual rig, per error source",
          [](KindInput& in) -> std::unique_ptr<ScenarioJob> {
            RepeatabilityParameters p;
            p.setup = readSetup(in.parameters);
            p.translation_step = in.parameters.quantity("translation_step_mm", Range::positive(10));
            p.rotation_step = in.parameters.quantity("rotation_step_arcsec", Range::positive(7200));
            p.cycles = in.parameters.integer("cycles", Range::closed(2, 100));
            return std::make_unique<RepeatabilityJob>(in.context.hexapod, p, in.context.seed);
          }};
}

}  // namespace hexbench::sim
