// monte_carlo: a tolerance study. Distributions on numbers of the hexapod description (joint
// coordinates, per-leg and per-hinge values, masses, ...) addressed by key path
// (sim/config/hexapod_variation.h); N samples, each a new hexapod read by the strict reader and
// a new compliant model; per sample the metrics chosen from what the other kinds compute. Sample
// i's draws come from RandomStream(seed, i) alone, and every table and plot is computed from the
// sample rows, so shards merge into exactly one run's results (SampledJob).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <set>
#include <thread>

#include "common/config_error.h"
#include "common/paper.h"
#include "common/random.h"
#include "common/statistics.h"
#include "common/text.h"
#include "common/units.h"
#include "kinematics/geometry.h"
#include "sim/config/hexapod_reader.h"
#include "sim/config/hexapod_variation.h"
#include "sim/kinds/kinds.h"
#include "sim/kinds/moves.h"
#include "sim/model/compensation.h"
#include "sim/report/plot.h"
#include "sim/report/progress.h"

namespace hexbench::sim {
namespace {

using units::kDeg;
using units::kMm;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- inputs ----

enum class Distribution { kNormal, kTruncatedNormal, kUniform };
const char* nameOf(Distribution d) {
  switch (d) {
    case Distribution::kNormal: return "normal";
    case Distribution::kTruncatedNormal: return "truncated_normal";
    case Distribution::kUniform: return "uniform";
  }
  return "";
}

// One drawn number: where it is and how it is drawn, all in the key's unit.
struct Input {
  std::string path, key;
  double nominal = 0.0;
  Distribution distribution = Distribution::kNormal;
  double mean = 0.0;
  double spread = 0.0;  // σ (normal, truncated) or half width (uniform)
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();  // deviations from the mean (truncated)
  std::string where;  // FILE:LINE of its vary entry

  double draw(RandomStream& rng) const {
    switch (distribution) {
      case Distribution::kNormal: return mean + spread * rng.normal();
      case Distribution::kTruncatedNormal:
        return spread == 0.0 ? mean : mean + spread * rng.truncatedNormal(lower / spread, upper / spread);
      case Distribution::kUniform: return rng.uniform(mean - spread, mean + spread);
    }
    return kNaN;
  }
};

// The unit symbol of a key's suffix ("" for none) and whether two are of one dimension.
std::string unitSymbol(const std::string& key) {
  const std::optional<units::UnitSuffix> u = units::unitOfKey(key);
  return u ? std::string(u->symbol) : "";
}
double unitFactor(const std::string& key) {
  const std::optional<units::UnitSuffix> u = units::unitOfKey(key);
  return u ? u->to_si : 1.0;
}
std::string dimensionOf(const std::string& symbol) {
  for (const char* length : {"mm", "µm", "nm", "m"})
    if (symbol == length) return "length";
  for (const char* angle : {"deg", "rad", "arcsec"})
    if (symbol == angle) return "angle";
  return symbol;
}

// ---- metrics ----

// The metric groups a scenario may choose, and the columns each gives.
const std::vector<std::string> kMetricGroups = {"table3", "table3_compensated", "lateral_stiffness", "payload_sag", "safety",
                                                "first_mode"};

struct Metric {
  std::string name;  // column, with its unit
  std::string group;
  double bound = kNaN;  // the requirement, or NaN
  bool upper = true;    // larger is worse (errors); false: smaller is worse (stiffness, safety, frequency)
  int digits = 4;
  double abs_tolerance = 0.0, rel_tolerance = 0.0;
};

// Per load, the four Table 3 maxima: their names and bounds.
struct Table3Column {
  const char* name;
  bool translation_move;
  bool um;  // the bound's µm (else arcsec) entry
};
constexpr Table3Column kTable3Columns[] = {{"max_translation_error_um", true, true},
                                           {"max_parasitic_rotation_arcsec", true, false},
                                           {"max_rotation_error_arcsec", false, false},
                                           {"max_parasitic_translation_um", false, true}};

std::vector<Metric> metricsOf(const std::vector<std::string>& groups) {
  std::vector<Metric> out;
  const auto chosen = [&](const std::string& g) { return std::find(groups.begin(), groups.end(), g) != groups.end(); };
  // Tolerances from a tighter re-solve (--update-golden) of the default study: errors 3.3e-10 um
  // and arcsec, stiffness 5e-9 N/um, modes 5.4e-7 Hz; the tolerances are ten times those or more.
  // Compensated errors: 2.4e-5 um, as the compensation itself converges only to 1e-3 um
  // (CompensationOptions), so 3e-4.
  for (const char* group : {"table3", "table3_compensated"}) {
    if (!chosen(group)) continue;
    const bool compensated = std::string(group) == "table3_compensated";
    for (const bool loaded : {false, true})
      for (const Table3Column& c : kTable3Columns) {
        const PaperBound b = paperBound(loaded, c.translation_move);
        out.push_back({std::string(compensated ? "compensated_" : "") + (loaded ? "loaded_" : "alone_") + c.name, group,
                       c.um ? b.um : b.arcsec, true, 4, compensated ? 3e-4 : 1e-6, 0.0});
      }
  }
  if (chosen("lateral_stiffness")) {
    for (const char* axis : {"x", "y"})
      out.push_back({std::string("lateral_stiffness_") + axis + "_N_per_um", "lateral_stiffness",
                     paper::kRequiredLateralStiffness.value, false, 3, 0.0, 1e-7});
  }
  if (chosen("payload_sag")) {
    out.push_back({"payload_sag_um", "payload_sag", kNaN, true, 4, 1e-6, 0.0});
    out.push_back({"payload_decenter_um", "payload_sag", kNaN, true, 4, 1e-6, 0.0});
    out.push_back({"payload_tilt_arcsec", "payload_sag", kNaN, true, 4, 1e-6, 0.0});
  }
  if (chosen("safety")) out.push_back({"min_safety_factor", "safety", paper::kRequiredSafetyFactor.value, false, 4, 1e-6, 1e-6});
  if (chosen("first_mode")) {
    out.push_back({"first_mode_Hz", "first_mode", kNaN, false, 3, 1e-6, 2e-6});
    out.push_back({"first_platform_mode_Hz", "first_mode", kNaN, false, 3, 1e-6, 2e-6});
  }
  return out;
}

// ---- the study ----

struct Study {
  HexapodConfig nominal;
  YAML::Node tree;  // the nominal hexapod's description (in the joints form when joints are varied)
  StaticOptions solver;
  std::uint64_t seed = 1;
  std::size_t samples = 0;
  std::vector<Input> inputs;
  std::vector<std::string> groups;
  std::vector<Metric> metrics;
  double translation = 6e-3, rotation = 0.6 * kDeg, push = 1000.0;
};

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

  Json sampleRows(std::size_t begin, std::size_t end, int threads) const override {
    // The nominal hexapod's commands are the same for every call: computed once per job.
    std::call_once(commands_once_, [&] { commands_ = nominalCommands(); });
    const Commands& commands = commands_;
    std::vector<Json> rows(end - begin);
    std::atomic<std::size_t> next{begin}, done{0};
    const std::size_t total = end - begin;
    std::mutex failure_mutex;
    std::string failure;
    const auto work = [&](bool reports) {
      try {
        for (std::size_t i = next++; i < end; i = next++) {
          rows[i - begin] = sampleRow(i, commands);
          ++done;
          if (reports) reportProgress(done.load(), total);
        }
      } catch (const std::exception& e) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        failure = e.what();
        next = end;
      }
    };
    std::vector<std::thread> pool;
    const int extra = std::max(0, std::min<int>(threads, int(total)) - 1);
    for (int t = 0; t < extra; ++t) pool.emplace_back(work, false);
    work(true);
    for (std::thread& t : pool) t.join();
    if (!failure.empty()) throw std::runtime_error(failure);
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

  bool chosen(const char* group) const {
    return std::find(s_.groups.begin(), s_.groups.end(), group) != s_.groups.end();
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
        double worst[4] = {0, 0, 0, 0};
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
          if (axis < 3) worst[0] = std::max(worst[0], r.error_um), worst[1] = std::max(worst[1], r.parasitic_arcsec);
          else worst[2] = std::max(worst[2], r.error_arcsec), worst[3] = std::max(worst[3], r.parasitic_um);
          safety = std::min(safety, r.min_safety_factor);
        }
        safety_ok = safety_ok && all;
        for (int k = 0; k < 4; ++k) v[load + kTable3Columns[k].name] = all ? worst[k] : kNaN;
      }
      if (chosen("table3_compensated")) {
        double worst[4] = {0, 0, 0, 0};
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
          if (axis < 3) worst[0] = std::max(worst[0], r.error_um), worst[1] = std::max(worst[1], r.parasitic_arcsec);
          else worst[2] = std::max(worst[2], r.error_arcsec), worst[3] = std::max(worst[3], r.parasitic_um);
        }
        for (int k = 0; k < 4; ++k) v["compensated_" + load + kTable3Columns[k].name] = all ? worst[k] : kNaN;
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
    if (chosen("safety")) v["min_safety_factor"] = safety_ok ? safety : kNaN;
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
    YAML::Node tree = YAML::Clone(s_.tree);
    for (std::size_t k = 0; k < values.size(); ++k) writeValue(tree, s_.inputs[k].path, values[k]);
    YamlDocument document = YamlDocument::fromTree(tree, "sample " + std::to_string(sample));
    YamlMap root = document.root();
    HexapodConfig c = readHexapodConfig(document, root);
    document.throwIfProblems();
    c.source = s_.nominal.source;
    return c;
  }

  Json sampleRow(std::size_t index, const Commands& commands) const {
    RandomStream rng(s_.seed, index);
    std::vector<double> drawn;
    for (const Input& in : s_.inputs) drawn.push_back(in.draw(rng));
    Evaluation e;
    try {
      e = evaluate(hexapodOf(drawn, index), commands);
    } catch (const ConfigError& error) {
      e.status = "the drawn hexapod is not valid: " + error.problems().front().message + " (" + error.problems().front().key + ")";
    } catch (const kinematics::InvalidGeometry& error) {
      e.status = std::string("the drawn hexapod is not valid: ") + error.what();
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
  Plot histogramPlot(const std::vector<std::vector<double>>& ok_metrics, const Evaluation& nominal) const;
  Plot tornadoPlot(const std::vector<std::vector<double>>& rho, std::size_t ok) const;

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
  // Drawn values are the same bits on every machine (RandomStream); the tolerance only allows
  // the last digit of a printed value.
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
  // Statistics of the samples' metrics, which carry the samples' residuals: at most 2.4e-5 in a
  // compensated error's unit (the other metrics 1e-6 or less), so 3e-4 as for those.
  const double abs = 3e-4, rel = 1e-6;
  t.columns = {{"metric", 0},            {"nominal", 5, abs, rel}, {"mean", 5, abs, rel},
               {"std", 5, abs, rel},     {"p5", 5, abs, rel},      {"p50", 5, abs, rel},
               {"p95", 5, abs, rel},     {"p99", 5, abs, rel},     {"worst", 5, abs, rel},
               {"bound", 4},            {"within_bound_percent", 2, 1e-9}, {"samples_used", 0},
               {"samples_not_ok", 0}};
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
    t.addRow({Cell::of(metric.name), Cell::of(nominal.values[m]), Cell::of(mean(v)), Cell::of(standardDeviation(v)),
              Cell::of(quantile(v, 0.05)), Cell::of(quantile(v, 0.5)), Cell::of(quantile(v, 0.95)), Cell::of(quantile(v, 0.99)),
              Cell::of(worst), Cell::of(metric.bound), Cell::of(within_percent), Cell::of(double(v.size())),
              Cell::of(double(total - ok))},
             v.empty() ? "no sample converged" : "ok");
  }
  t.notes = "Over the " + std::to_string(ok) + " of " + std::to_string(total) +
            " samples whose status is ok (the others are listed in samples.csv with their status). Each metric's unit is "
            "in its name. Quantiles interpolate linearly between order statistics (Hyndman and Fan's definition 7); std "
            "divides by n - 1; worst is the largest error or the smallest stiffness, safety factor or frequency. Bounds: the "
            "paper's Table 3 bounds per load (errors), " + std::string(paper::kRequiredLateralStiffness.printed) +
            " N/um (lateral stiffness) and " + paper::kRequiredSafetyFactor.printed +
            " (hinge safety factor). Table 3 moves: " + formatNumber(s_.translation / kMm) + " mm and " +
            formatNumber(s_.rotation / kDeg) + " deg from home at zenith, commanded as a controller that knows only the nominal hexapod would: its rigid "
            "inverse kinematics with the passive-spiral correction, each sample's legs zeroed at that sample's own home "
            "(as homing at assembly does), so the errors include what the deviations do to the motion" +
            (chosen("table3_compensated") ? "; compensated: the commands that the nominal hexapod's compliant model "
                                            "compensates, sent to each sample's hexapod" : "") +
            ". Lateral stiffness: a " + formatNumber(s_.push) + " N push at " + s_.nominal.posePointName() +
            " with the payload. Payload sag: the home equilibrium with the payload minus without it (z, the horizontal "
            "decentre and the tilt).";
  return t;
}

Plot MonteCarloJob::histogramPlot(const std::vector<std::vector<double>>& ok_metrics, const Evaluation& nominal) const {
  Plot p;
  p.name = "histograms";
  p.title = "Monte Carlo: each metric over the samples (nominal dashed, bound in vermillion)";
  const std::size_t n = s_.metrics.size();
  const int columns = n <= 4 ? 2 : 4;
  const int rows_of_panels = int((n + std::size_t(columns) - 1) / std::size_t(columns));
  p.width = 420 * columns;
  p.height = 110 + 300 * rows_of_panels;
  std::string data, script = "set multiplot layout " + std::to_string(rows_of_panels) + "," + std::to_string(columns) +
                                 " title TITLE font ',13'\nset grid ytics\nset style fill solid 0.7 border -1\nunset key\n"
                                 "set yrange [0:*]\n"
                                 "set ylabel 'samples'\nset xtics font ',8' rotate by 30 right\n";
  for (std::size_t m = 0; m < n; ++m) {
    const std::vector<double>& v = ok_metrics[m];
    // Bins: about √n, between 10 and 40, over the samples' range (and the nominal's).
    double lo = std::isfinite(nominal.values[m]) ? nominal.values[m] : std::numeric_limits<double>::infinity();
    double hi = std::isfinite(nominal.values[m]) ? nominal.values[m] : -std::numeric_limits<double>::infinity();
    for (const double x : v) lo = std::min(lo, x), hi = std::max(hi, x);
    const int bins = std::clamp(int(std::sqrt(double(v.size()))), 10, 40);
    if (!(hi > lo)) hi = lo + (std::isfinite(lo) ? std::max(1e-9, 1e-6 * std::abs(lo)) : 1.0);
    const double width = (hi - lo) / bins;
    std::vector<int> counts(std::size_t(bins), 0);
    for (const double x : v) counts[std::size_t(std::min(bins - 1, int((x - lo) / width)))]++;
    for (int b = 0; b < bins; ++b) data += formatNumber(lo + (b + 0.5) * width, 12) + " " + std::to_string(counts[std::size_t(b)]) + "\n";
    data += "\n\n";
    const Metric& metric = s_.metrics[m];
    std::string panel = "set title " + gnuplotString(metric.name) + " font ',10'\nset boxwidth " + formatNumber(width * 0.9, 12) + "\n";
    panel += "unset arrow\n";
    if (std::isfinite(nominal.values[m]))
      panel += "set arrow from " + formatNumber(nominal.values[m], 12) + ", graph 0 to " + formatNumber(nominal.values[m], 12) +
               ", graph 1 nohead dt 2 lw 2 lc rgb '#000000'\n";
    if (std::isfinite(metric.bound) && metric.bound >= lo - 0.5 * (hi - lo) && metric.bound <= hi + 0.5 * (hi - lo))
      panel += "set arrow from " + formatNumber(metric.bound, 12) + ", graph 0 to " + formatNumber(metric.bound, 12) +
               ", graph 1 nohead lw 2 lc rgb '" + kPlotColours[3] + "'\n";
    panel += "set xrange [" + formatNumber(std::min(lo, std::isfinite(metric.bound) && metric.bound >= lo - 0.5 * (hi - lo) ? metric.bound : lo) - 0.5 * width, 12) +
             ":" + formatNumber(std::max(hi, std::isfinite(metric.bound) && metric.bound <= hi + 0.5 * (hi - lo) ? metric.bound : hi) + 0.5 * width, 12) + "]\n";
    panel += "plot 'DATA' index " + std::to_string(m) + " using 1:2 with boxes lc rgb '" + kPlotColours[0] + "'\n";
    script += panel;
  }
  p.data = data;
  p.script = script + "unset multiplot\n";
  return p;
}

Plot MonteCarloJob::tornadoPlot(const std::vector<std::vector<double>>& rho, std::size_t ok) const {
  Plot p;
  p.name = "tornado";
  p.title = "Monte Carlo: the inputs each metric depends on most (Spearman rank correlation; blue rises with the input, "
            "vermillion falls; grey: within 2/sqrt(n), not told from none)";
  const std::size_t n = s_.metrics.size();
  const int columns = n <= 4 ? 2 : 3;
  const int rows_of_panels = int((n + std::size_t(columns) - 1) / std::size_t(columns));
  const std::size_t top = std::min<std::size_t>(8, s_.inputs.size());
  p.width = 760 * columns;
  p.height = 110 + 300 * rows_of_panels;
  const double noise = ok > 0 ? 2.0 / std::sqrt(double(ok)) : 1.0;
  std::string data, script = "set multiplot layout " + std::to_string(rows_of_panels) + "," + std::to_string(columns) +
                                 " title TITLE font ',13'\nset grid xtics\nunset key\nset xrange [-1:1]\n"
                                 "set style fill solid 0.8 border -1\nset ytics font ',8'\nset xtics font ',8'\n"
                                 "set lmargin 44\n"
                                 "set xlabel 'rank correlation' font ',9'\n";
  for (std::size_t m = 0; m < n; ++m) {
    std::vector<std::size_t> order(s_.inputs.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    const auto magnitude = [&](std::size_t k) { return std::isfinite(rho[k][m]) ? std::abs(rho[k][m]) : -1.0; };
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return magnitude(a) > magnitude(b); });
    // Largest at the top: y = top - rank.
    for (std::size_t r = 0; r < top; ++r) {
      const std::size_t k = order[r];
      const double value = std::isfinite(rho[k][m]) ? rho[k][m] : 0.0;
      data += std::to_string(top - r) + " " + formatNumber(value, 9) + " " + (value >= 0 ? "0" : "1") + " " +
              gnuplotString(s_.inputs[k].path) + "\n";
    }
    data += "\n\n";
    script += "set title " + gnuplotString(s_.metrics[m].name) + " font ',10'\nset yrange [0.4:" + std::to_string(top) + ".6]\n"
              "set object 1 rect from " + formatNumber(-noise, 6) + ", graph 0 to " + formatNumber(noise, 6) +
              ", graph 1 fc rgb '#DDDDDD' fs solid 0.5 noborder behind\n"
              "plot 'DATA' index " + std::to_string(m) + " using (0):1:(0):2:($1-0.35):($1+0.35):($3 == 0 ? 0x0072B2 : 0xD55E00):ytic(4) "
              "with boxxyerror lc rgb variable\nunset object 1\n";
  }
  p.data = data;
  p.script = script + "unset multiplot\n";
  return p;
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
  std::vector<std::vector<double>> ok_inputs(n_in), ok_metrics(n_m);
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
    for (std::size_t k = 0; k < n_in; ++k) ok_inputs[k].push_back(row["values"][k].get<double>());
    for (std::size_t m = 0; m < n_m; ++m) ok_metrics[m].push_back(row["values"][n_in + m].get<double>());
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
    for (std::size_t k = 0; k < n_in; ++k) all_inputs[k].push_back(row["values"][k].get<double>());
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
    for (std::size_t m = 0; m < n_m; ++m) rho[k][m] = spearman(ok_inputs[k], ok_metrics[m]);
  ResultTable sensitivity;
  sensitivity.name = "sensitivity";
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
  const std::string noise_note = "With " + std::to_string(ok) + " samples a correlation within +-" + formatNumber(noise, 2) +
                                 " (2/sqrt(n)) cannot be told from none.";
  sensitivity.notes = "Over the samples whose status is ok; rank 1 is the largest magnitude. " + noise_note;
  top.notes = noise_note;
  result.tables.push_back(std::move(top));
  result.tables.push_back(std::move(sensitivity));
  result.tables.push_back(samplesTable(rows));
  result.plots.push_back(histogramPlot(ok_metrics, nominal));
  if (n_in > 0) result.plots.push_back(tornadoPlot(rho, ok));
  // The summary line: samples, and the first bounded metric's P95 and yield.
  std::string line = std::to_string(rows.size()) + " samples, " + std::to_string(rows.size() - ok) + " not ok";
  for (const auto& [why, count] : reasons) line += (line.back() == 'k' ? " (" : ", ") + std::to_string(count) + " " + why;
  if (!reasons.empty()) line += ")";
  const ResultTable& summary = result.tables[0];
  if (n_m > 0 && summary.status[headline_metric] == "ok") {
    const std::size_t m = headline_metric;
    line += "; " + s_.metrics[m].name + " P95 " + formatNumber(summary.rows[m][6].number, 4);
    if (std::isfinite(s_.metrics[m].bound))
      line += " (bound " + formatNumber(s_.metrics[m].bound, 4) + ", " + formatNumber(summary.rows[m][10].number, 3) + " % within)";
  }
  result.summary = line + headline;
  return result;
}

// ---- reading ----

// The value of the one key of `entry` that starts with `prefix` (sigma_, half_width_, ...), in
// the unit of the varied key `key` (percent: of `mean`). Nothing when no key starts with it.
std::optional<double> spreadKey(KindInput& in, YamlMap& entry, const std::string& prefix, const std::string& key, double mean,
                                const Range& range, bool& given) {
  std::vector<std::string> found;
  for (const std::string& k : entry.keys())
    if (k.rfind(prefix, 0) == 0) found.push_back(k);
  if (found.empty()) return std::nullopt;
  given = true;
  if (found.size() > 1) {
    in.problem(entry, found[1], "", "give " + prefix + "<unit> once (also " + found[0] + ")");
    for (const std::string& k : found) entry.claim(k);
    return std::nullopt;
  }
  const std::string& name = found[0];
  const std::string suffix = name.substr(prefix.size());
  if (suffix == "percent") {
    const std::optional<double> percent = entry.optionalQuantity(name, range);
    if (!percent || !std::isfinite(*percent)) return std::nullopt;
    return *percent / 100.0 * std::abs(mean);
  }
  const std::string own = unitSymbol(name), keys = unitSymbol(key);
  if (own.empty() || dimensionOf(own) != dimensionOf(keys)) {
    const std::string value = entry.isScalar(name) ? entry.text(name) : "";
    in.problem(entry, name, value,
               "is not in a unit of " + key + (keys.empty() ? " (a number without unit): give " + prefix + "percent"
                                                            : " (" + keys + "): give " + prefix + "<unit> in " + keys +
                                                                  " or a unit of the same kind, or " + prefix + "percent"));
    return std::nullopt;
  }
  const std::optional<double> si = entry.optionalQuantity(name, range);
  if (!si || !std::isfinite(*si)) return std::nullopt;
  return *si / unitFactor(key);
}

std::unique_ptr<ScenarioJob> readMonteCarlo(KindInput& in) {
  YamlMap& parameters = in.parameters;
  Study s;
  s.nominal = in.context.hexapod;
  s.solver = in.context.solver;
  s.seed = in.context.seed;
  s.samples = std::size_t(std::max(0, parameters.integer("samples", Range::closed(1, 1e6))));
  s.groups = parameters.has("metrics") ? parameters.choiceList("metrics", kMetricGroups) : kMetricGroups;
  s.translation = parameters.optionalQuantity("translation_mm", Range::positive(1e3)).value_or(6e-3);
  s.rotation = parameters.optionalQuantity("rotation_deg", Range::positive(45)).value_or(0.6 * kDeg);
  s.push = parameters.optionalQuantity("push_N", Range::positive(1e7)).value_or(1000.0);
  s.metrics = metricsOf(s.groups);
  std::vector<YamlMap> entries = parameters.mapList("vary");
  // Joints varied on a symmetric hexapod: the same layout in the joints form first.
  bool joints = false;
  for (YamlMap& entry : entries)
    if (entry.isScalar("key") && addressesJoints(entry.text("key"))) joints = true;
  try {
    s.tree = joints ? toJointsForm(in.context.hexapod_tree, s.nominal) : YAML::Clone(in.context.hexapod_tree);
  } catch (const kinematics::InvalidGeometry& e) {
    in.problem(parameters, "vary", "", std::string("the hexapod's layout cannot be written as joints: ") + e.what());
    return nullptr;
  }
  std::map<std::string, std::string> seen;  // concrete path -> entry that varies it
  for (YamlMap& entry : entries) {
    const std::string pattern = entry.text("key");
    const std::string where = in.document.fileOf(entry.path()) + ":" + std::to_string(entry.mark().line + 1);
    const std::string distribution_name = entry.choice("distribution", {"normal", "truncated_normal", "uniform"});
    const Distribution distribution = distribution_name == "uniform" ? Distribution::kUniform
                                      : distribution_name == "truncated_normal" ? Distribution::kTruncatedNormal
                                                                                 : Distribution::kNormal;
    const Addressed addressed = pattern.empty() ? Addressed{} : addressValues(s.tree, pattern);
    if (!addressed.problem.empty()) in.problem(entry, "key", pattern, addressed.problem);
    // The spread of each addressed value: it may be a percentage of that value's own mean.
    const std::string unit_key = addressed.values.empty() ? "" : addressed.values.front().key;
    std::optional<double> mean_si;
    for (const std::string& k : entry.keys())
      if (k.rfind("mean_", 0) == 0) {
        const std::string own = unitSymbol(k);
        if (unit_key.empty()) { entry.claim(k); continue; }
        if (dimensionOf(own) != dimensionOf(unitSymbol(unit_key)) || (own.empty() && !unitSymbol(unit_key).empty())) {
          entry.claim(k);
          in.problem(entry, k, "", "is not in a unit of " + unit_key);
        } else {
          mean_si = entry.optionalQuantity(k, Range::any());
        }
      }
    for (const AddressedValue& value : addressed.values) {
      Input input;
      input.path = value.path;
      input.key = value.key;
      input.nominal = value.nominal;
      input.distribution = distribution;
      input.mean = mean_si ? *mean_si / unitFactor(value.key) : value.nominal;
      input.where = where;
      if (seen.count(value.path))
        in.problem(entry, "key", pattern, "'" + value.path + "' is varied already (" + seen[value.path] + "): vary each value once");
      seen[value.path] = where;
      s.inputs.push_back(input);
    }
    // The spread, read once for the entry (per value only where it is a percentage).
    const std::size_t first = s.inputs.size() - addressed.values.size();
    const auto spreadFor = [&](const std::string& prefix, const Range& range, bool required) {
      bool given = false;
      std::vector<std::optional<double>> per;
      if (addressed.values.empty()) {
        // Nothing addressed: claim the keys so that only the key's problem is said.
        for (const std::string& k : entry.keys())
          if (k.rfind(prefix, 0) == 0) entry.claim(k);
        return per;
      }
      // Read with the first value's mean, then scale percentages to each value's own mean.
      const double first_mean = s.inputs[first].mean;
      const std::optional<double> v = spreadKey(in, entry, prefix, unit_key, first_mean, range, given);
      bool percent = false;
      for (const std::string& k : entry.keys())
        if (k == prefix + "percent") percent = true;
      for (std::size_t i = first; i < s.inputs.size(); ++i) {
        if (!v) per.push_back(std::nullopt);
        else if (percent) per.push_back(first_mean != 0.0 ? *v / std::abs(first_mean) * std::abs(s.inputs[i].mean) : 0.0);
        else per.push_back(v);
      }
      if (required && !given)
        in.problem(entry, "", "", "a " + distribution_name + " distribution needs " + prefix + "<unit> (in a unit of " + unit_key +
                                     ") or " + prefix + "percent");
      return per;
    };
    const bool uniform = distribution == Distribution::kUniform;
    const std::vector<std::optional<double>> spread =
        spreadFor(uniform ? "half_width_" : "sigma_", Range::nonNegative(), true);
    if (uniform) {
      for (const std::string& k : entry.keys())
        if (k.rfind("sigma_", 0) == 0) in.problem(entry, k, "", "a uniform distribution takes half_width_<unit>, not a sigma");
    } else {
      for (const std::string& k : entry.keys())
        if (k.rfind("half_width_", 0) == 0)
          in.problem(entry, k, "", "a " + distribution_name + " distribution takes sigma_<unit>, not a half width");
    }
    std::vector<std::optional<double>> lower, upper;
    if (distribution == Distribution::kTruncatedNormal) {
      lower = spreadFor("lower_", Range::any(), true);
      upper = spreadFor("upper_", Range::any(), true);
    } else {
      for (const char* prefix : {"lower_", "upper_"})
        for (const std::string& k : entry.keys())
          if (k.rfind(prefix, 0) == 0)
            in.problem(entry, k, "", "only a truncated_normal distribution has limits (lower_<unit>, upper_<unit>)");
    }
    for (std::size_t i = first, j = 0; i < s.inputs.size(); ++i, ++j) {
      Input& input = s.inputs[i];
      if (j < spread.size() && spread[j]) input.spread = *spread[j];
      if (distribution != Distribution::kTruncatedNormal) continue;
      if (j < lower.size() && lower[j]) input.lower = *lower[j];
      if (j < upper.size() && upper[j]) input.upper = *upper[j];
    }
    // The truncation: limits are deviations from the mean, lower below it and upper above.
    if (distribution == Distribution::kTruncatedNormal && first < s.inputs.size()) {
      const Input& input = s.inputs[first];
      if (std::isfinite(input.lower) && std::isfinite(input.upper)) {
        const std::string interval = "[" + formatNumber(input.lower) + ", " + formatNumber(input.upper) + "] " + unitSymbol(unit_key);
        if (!(input.lower < 0.0 && input.upper > 0.0))
          in.problem(entry, "", interval,
                     "the truncation " + interval + " (deviations from the mean) excludes the mean: lower_ must be below 0 "
                     "and upper_ above it");
        else if (input.spread > 0.0 &&
                 0.5 * (std::erfc(-input.upper / input.spread / std::sqrt(2.0)) - std::erfc(-input.lower / input.spread / std::sqrt(2.0))) < 1e-6)
          in.problem(entry, "", interval, "the truncation " + interval + " holds less than 1e-6 of the distribution");
      }
    }
    entry.claim("key");
    entry.finish();
  }
  if (!in.clean()) return nullptr;
  // The nominal description with every varied key written must read: a key the reader does not
  // know there (a leg section's key that legs do not take) is said now, not per sample.
  try {
    YAML::Node tree = YAML::Clone(s.tree);
    for (const Input& input : s.inputs) writeValue(tree, input.path, input.nominal);
    YamlDocument document = YamlDocument::fromTree(tree, "the hexapod with the varied keys");
    YamlMap root = document.root();
    (void)readHexapodConfig(document, root);
    if (!document.problems().empty()) {
      const ConfigProblem& p = document.problems().front();
      in.problem(parameters, "vary", p.key, "the hexapod with the varied keys written does not read: " + p.key + ": " + p.message);
      return nullptr;
    }
    s.tree = tree;  // with the legs entries the varied keys need
  } catch (const kinematics::InvalidGeometry& e) {
    in.problem(parameters, "vary", "", std::string("the hexapod with the varied keys is not valid: ") + e.what());
    return nullptr;
  }
  return std::make_unique<MonteCarloJob>(std::move(s));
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
