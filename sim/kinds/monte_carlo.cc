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
#include <functional>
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
// A mean, limit or spread is in the unit of the key it varies; whatever it is, it stays within the
// largest magnitude any key of a hexapod file may have (a stiffness of 1e13 N/m). Whether the
// values it gives are valid is the strict reader's to say, before any sampling.
const Range kAmountRange = Range::physical(-1e13, 1e13, "within the largest magnitude a hexapod key may have");
const Range kSpreadRange = Range::physical(0.0, 1e13, "within the largest magnitude a hexapod key may have");

struct Input {
  std::string path, key;
  double nominal = 0.0;
  Distribution distribution = Distribution::kNormal;
  double mean = 0.0;
  double spread = 0.0;  // σ (normal, truncated) or half width (uniform)
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();  // deviations from the mean (truncated)
  std::string where;  // FILE:LINE of its vary entry
  std::size_t entry = 0;  // index of its vary entry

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

// The reader's name of a key in `tree` ("legs[2].hinge_base.X": the third entry of the legs
// list) in the key paths' terms ("legs[<its leg number>].hinge_base.X").
std::string keyPathOf(const YAML::Node& tree, const std::string& reader_key) {
  if (reader_key.rfind("legs[", 0) != 0) return reader_key;
  const std::size_t close = reader_key.find(']');
  if (close == std::string::npos) return reader_key;
  const std::string index = reader_key.substr(5, close - 5);
  if (index.empty() || index.find_first_not_of("0123456789") != std::string::npos || !tree["legs"].IsSequence()) return reader_key;
  const std::size_t i = std::size_t(std::stoul(index));
  if (i >= tree["legs"].size() || !tree["legs"][i]["leg"]) return reader_key;
  return "legs[" + tree["legs"][i]["leg"].Scalar() + "]" + reader_key.substr(close + 1);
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
    std::atomic<std::size_t> next{begin}, done{0};
    const std::size_t total = end - begin;
    std::mutex failure_mutex;
    std::string failure;
    const auto work = [&](bool reports) {
      try {
        for (std::size_t i = next++; i < end; i = next++) {
          if (stopRequested()) throw std::runtime_error("the run was stopped");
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
    if (!document.problems().empty()) {
      // Said in the key paths' terms (legs by number), from this sample's own tree.
      ConfigProblem p = document.problems().front();
      p.key = keyPathOf(tree, p.key);
      throw ConfigError({p});
    }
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
               {"bound", 4},            {"within_bound_percent", 2, 1e-9}, {"within_bound_percent_of_all", 2, 1e-9},
               {"samples_used", 0},     {"samples_not_ok", 0}};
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
              Cell::of(double(total - ok))},
             status);
  }
  t.notes = "Over the " + std::to_string(ok) + " of " + std::to_string(total) +
            " samples whose status is ok (the others are listed in samples.csv with their status; within_bound_percent_of_all "
            "counts them outside the bound, as they have not shown they meet it), and of those over the ones where the metric "
            "exists (samples_used: the first platform mode, for one, is empty when no mode has half its energy in the "
            "platform). Each metric's unit is in its name. Quantiles interpolate linearly between order statistics (Hyndman and Fan's definition 7); std "
            "divides by n - 1; worst is the largest error or the smallest stiffness, safety factor or frequency. Bounds: the "
            "paper's Table 3 bounds per load (errors), " + std::string(paper::kRequiredLateralStiffness.printed) +
            " N/um (lateral stiffness) and " + paper::kRequiredSafetyFactor.printed +
            " (hinge safety factor).";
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
    if (v.empty()) {
      // Nothing to count: an empty panel that says so (its data block keeps the indices in step).
      data += "0 0\n\n\n";
      script += "set title " + gnuplotString(s_.metrics[m].name) + " font ',10'\nunset arrow\nset xrange [0:1]\n"
                "set label 1 'no sample ok' at graph 0.5, graph 0.5 center\nplot 'DATA' index " + std::to_string(m) +
                " using 1:2 with points ps 0 notitle\nunset label 1\n";
      continue;
    }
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
              gnuplotDataLabel(s_.inputs[k].path) + "\n";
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
  result.plots.push_back(histogramPlot(ok_metrics, nominal));
  if (n_in > 0 && ok >= 3) result.plots.push_back(tornadoPlot(rho, ok));  // fewer samples rank nothing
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

// A spread or limit as written: in the varied key's unit, or a percentage of each value's mean.
struct Amount {
  double value = 0.0;
  bool percent = false;
  std::string key;  // as written, e.g. sigma_um
  double of(double mean) const { return percent ? value / 100.0 * std::abs(mean) : value; }
};

// The one key of `entry` that starts with `prefix` (sigma_, half_width_, lower_, upper_, mean_),
// in the unit of the varied key `key` or (where `percent_allowed`) in percent. Nothing when no
// key starts with it, or when it is bad (said).
std::optional<Amount> amountKey(KindInput& in, YamlMap& entry, const std::string& prefix, const std::string& key,
                                const Range& range, bool percent_allowed) {
  std::vector<std::string> found;
  for (const std::string& k : entry.keys())
    if (k.rfind(prefix, 0) == 0) found.push_back(k);
  if (found.empty()) return std::nullopt;
  for (const std::string& k : found) entry.claim(k);
  if (found.size() > 1) {
    in.problem(entry, found[1], entry.isScalar(found[1]) ? entry.text(found[1]) : "",
               "give " + prefix + "<unit> once (also " + found[0] + ")");
    return std::nullopt;
  }
  const std::string& name = found[0];
  const std::string suffix = name.substr(prefix.size());
  Amount a;
  a.key = name;
  if (suffix == "percent" && percent_allowed) {
    const std::optional<double> percent = entry.optionalQuantity(name, range);
    if (!percent || !std::isfinite(*percent)) return std::nullopt;
    a.value = *percent;
    a.percent = true;
    return a;
  }
  const std::string own = unitSymbol(name), keys = unitSymbol(key);
  if (suffix == "percent" || (own.empty() && !keys.empty()) || dimensionOf(own) != dimensionOf(keys) ||
      (own.empty() && suffix != "value")) {
    const std::string value = entry.isScalar(name) ? entry.text(name) : "";
    const std::string allowed = keys.empty() ? prefix + "value (" + key + " has no unit)" : prefix + "<unit> in " + keys + " or a unit of the same kind";
    in.problem(entry, name, value,
               "is not in a unit of " + key + (keys.empty() ? "" : " (" + keys + ")") + ": give " + allowed +
                   (percent_allowed ? ", or " + prefix + "percent" : ""));
    return std::nullopt;
  }
  const std::optional<double> si = entry.optionalQuantity(name, range);
  if (!si || !std::isfinite(*si)) return std::nullopt;
  a.value = *si / unitFactor(key);
  return a;
}

// A copy of `node` with every alias made a value of its own: a number written once and used twice
// through a YAML alias is then two numbers, each varied on its own.
YAML::Node withoutAliases(const YAML::Node& node) {
  if (node.IsMap()) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& entry : node) out[entry.first.Scalar()] = withoutAliases(entry.second);
    return out;
  }
  if (node.IsSequence()) {
    YAML::Node out(YAML::NodeType::Sequence);
    for (const auto& item : node) out.push_back(withoutAliases(item));
    if (node.Style() == YAML::EmitterStyle::Flow) out.SetStyle(YAML::EmitterStyle::Flow);
    return out;
  }
  if (node.IsScalar()) return YAML::Node(node.Scalar());
  return YAML::Node(node.Type());
}

// The nominal tree with every input at `value_of(input)` must read: said at the entry that varies
// the key the reader refuses (else at the vary list). With `keep`, the tree with the values
// written (and the legs entries they need) replaces it.
bool readsWith(KindInput& in, YamlMap& parameters, std::vector<YamlMap>& entries, YAML::Node& tree,
               const std::vector<Input>& inputs, const std::function<double(const Input&)>& value_of,
               const std::string& what, bool keep = false) {
  YAML::Node copy = YAML::Clone(tree);
  for (const Input& input : inputs) writeValue(copy, input.path, value_of(input));
  YamlDocument document = YamlDocument::fromTree(copy, "the hexapod with " + what);
  YamlMap root = document.root();
  try {
    (void)readHexapodConfig(document, root);
  } catch (const kinematics::InvalidGeometry& e) {
    in.problem(parameters, "vary", "", "with " + what + " the hexapod is not valid: " + e.what());
    return false;
  }
  if (document.problems().empty()) {
    // A fresh tree the reader never touched (its lookups add hidden entries to what it reads),
    // which the sample threads then only clone. reset() rebinds the handle (assigning would
    // write through it).
    if (keep) tree.reset(withoutAliases(copy));
    return true;
  }
  const ConfigProblem& p = document.problems().front();
  const std::string key = keyPathOf(copy, p.key);
  for (const Input& input : inputs)
    if (key == input.path || key.rfind(input.path + "[", 0) == 0) {
      in.problem(entries[input.entry], "key", input.path,
                 "with " + what + " (" + formatNumber(value_of(input)) + ") the hexapod does not read: " + p.message);
      return false;
    }
  in.problem(parameters, "vary", p.value, "with " + what + " the hexapod does not read: " + key + ": " + p.message);
  return false;
}

std::unique_ptr<ScenarioJob> readMonteCarlo(KindInput& in) {
  YamlMap& parameters = in.parameters;
  Study s;
  s.nominal = in.context.hexapod;
  s.solver = in.context.solver;
  s.seed = in.context.seed;
  s.samples = std::size_t(std::max(0, parameters.integer("samples", Range::closed(1, 1e6))));
  s.groups = !parameters.has("metrics") ? kMetricGroups
             : parameters.isScalar("metrics") ? std::vector<std::string>{parameters.choice("metrics", kMetricGroups)}
                                              : parameters.choiceList("metrics", kMetricGroups);
  const auto chosen = [&](const char* g) { return std::find(s.groups.begin(), s.groups.end(), g) != s.groups.end(); };
  // The moves and the push are read only for the metrics that use them.
  const bool moves = chosen("table3") || chosen("table3_compensated") || chosen("safety");
  for (const char* key : {"translation_mm", "rotation_deg", "push_N"}) {
    const bool used = std::string(key) == "push_N" ? chosen("lateral_stiffness") : moves;
    if (parameters.has(key) && !used) {
      parameters.claim(key);
      in.problem(parameters, key, parameters.isScalar(key) ? parameters.text(key) : "",
                 std::string("is used by ") + (std::string(key) == "push_N" ? "the lateral_stiffness metrics" : "the table3, "
                 "table3_compensated and safety metrics") + " only, and none of them is chosen");
    }
  }
  if (moves) {
    s.translation = parameters.optionalQuantity("translation_mm", kMoveRange_mm).value_or(6e-3);
    s.rotation = parameters.optionalQuantity("rotation_deg", kTiltRange_deg).value_or(0.6 * kDeg);
  }
  if (chosen("lateral_stiffness")) s.push = parameters.optionalQuantity("push_N", Range::physical(1e-3, 1e7, "a push between 1 mN and 10 MN")).value_or(1000.0);
  s.metrics = metricsOf(s.groups);
  std::vector<YamlMap> entries = parameters.mapList("vary");
  // Joints varied on a symmetric hexapod: the same layout in the joints form first.
  bool joints = false;
  for (YamlMap& entry : entries)
    if (entry.isScalar("key") && addressesJoints(entry.text("key"))) joints = true;
  try {
    const YAML::Node plain = withoutAliases(in.context.hexapod_tree);
    s.tree = joints ? toJointsForm(plain, s.nominal) : plain;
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
    Addressed addressed = addressValues(s.tree, pattern);
    if (pattern.empty() && entry.has("key")) addressed.problem = "the key path is empty: give the number to vary, e.g. hinge.bending_stiffness_Nm_per_rad";
    // A symmetric key when another entry varies the joints: the layout is varied as joints.
    if (joints && !addressed.problem.empty() && pattern.rfind("geometry.", 0) == 0 && !addressesJoints(pattern) &&
        !in.context.hexapod.joints)
      addressed.problem += "; another entry varies geometry.joints, so the layout is varied as joints: vary its joints or "
                           "its symmetric keys, not both";
    if (addressed.problem.empty())
      for (const AddressedValue& v : addressed.values)
        if (v.path.find(".value") != std::string::npos || v.path.find(".assumption") != std::string::npos) {
          addressed.problem = "'" + v.path + "': address the number itself, not the value inside its {value, assumption}";
          addressed.values.clear();
        }
    if (!addressed.problem.empty()) in.problem(entry, "key", pattern, addressed.problem);
    const std::string unit_key = addressed.values.empty() ? "" : addressed.values.front().key;
    const bool uniform = distribution == Distribution::kUniform;
    const bool truncated = distribution == Distribution::kTruncatedNormal;
    if (addressed.values.empty()) {
      for (const std::string& k : entry.keys()) entry.claim(k);  // only the key's problem is said
      continue;
    }
    // The keys that do not belong to this distribution.
    for (const std::string& k : entry.keys()) {
      const auto starts = [&](const char* prefix) { return k.rfind(prefix, 0) == 0; };
      std::string why;
      if (uniform && starts("sigma_")) why = "a uniform distribution takes half_width_<unit>, not a sigma";
      if (!uniform && starts("half_width_")) why = "a " + distribution_name + " distribution takes sigma_<unit>, not a half width";
      if (!truncated && (starts("lower_") || starts("upper_")))
        why = "only a truncated_normal distribution has limits (lower_<unit>, upper_<unit>)";
      if (!why.empty()) {
        entry.claim(k);
        in.problem(entry, k, entry.isScalar(k) ? entry.text(k) : "", why);
      }
    }
    const std::optional<Amount> mean = amountKey(in, entry, "mean_", unit_key, kAmountRange, false);
    if (mean && addressed.values.size() > 1)
      in.problem(entry, mean->key, formatNumber(mean->value),
                 "one mean for the " + std::to_string(addressed.values.size()) +
                     " values the key addresses would put them all at one value: give each its own entry, or leave the "
                     "mean at each value's nominal");
    const std::string spread_prefix = uniform ? "half_width_" : "sigma_";
    const std::optional<Amount> spread = amountKey(in, entry, spread_prefix, unit_key, kSpreadRange, true);
    if (!spread && !entry.has(spread_prefix + "percent")) {
      bool given = false;
      for (const std::string& k : entry.keys()) given = given || k.rfind(spread_prefix, 0) == 0;
      if (!given)
        in.problem(entry, "", "", "a " + distribution_name + " distribution needs " + spread_prefix + "<unit> (in a unit of " +
                                     unit_key + ") or " + spread_prefix + "percent");
    }
    std::optional<Amount> lower, upper;
    if (truncated) {
      lower = amountKey(in, entry, "lower_", unit_key, kAmountRange, true);
      upper = amountKey(in, entry, "upper_", unit_key, kAmountRange, true);
      for (const char* prefix : {"lower_", "upper_"}) {
        bool given = false;
        for (const std::string& k : entry.keys()) given = given || k.rfind(prefix, 0) == 0;
        if (!given) in.problem(entry, "", "", std::string("a truncated_normal distribution needs ") + prefix + "<unit> (a deviation from the mean)");
      }
      if (lower && upper && !(lower->value < 0.0 && upper->value > 0.0))
        in.problem(entry, lower->value >= 0.0 ? lower->key : upper->key, formatNumber(lower->value >= 0.0 ? lower->value : upper->value),
                   "the truncation [" + formatNumber(lower->value) + ", " + formatNumber(upper->value) + "] (deviations from the "
                   "mean) excludes the mean: lower_ must be below 0 and upper_ above it");
    }
    entry.claim("key");
    entry.finish();
    for (const AddressedValue& value : addressed.values) {
      Input input;
      input.path = value.path;
      input.key = value.key;
      input.nominal = value.nominal;
      input.distribution = distribution;
      input.mean = mean ? mean->value : value.nominal;
      input.where = where;
      input.entry = std::size_t(&entry - entries.data());
      if (seen.count(value.path))
        in.problem(entry, "key", pattern, "'" + value.path + "' is varied already (" + seen[value.path] + "): vary each value once");
      seen[value.path] = where;
      // Each value's own spread and limits: a percentage is of its own mean.
      const auto zero_percent = [&](const std::optional<Amount>& a) {
        if (a && a->percent && input.mean == 0.0 && a->value != 0.0)
          in.problem(entry, a->key, formatNumber(a->value),
                     "is a percentage of " + value.path + "'s mean, which is 0: give " + a->key.substr(0, a->key.size() - 7) +
                         "<unit> in a unit of " + unit_key);
      };
      zero_percent(spread);
      zero_percent(lower);
      zero_percent(upper);
      if (spread) input.spread = spread->of(input.mean);
      if (truncated && lower && upper && lower->value < 0.0 && upper->value > 0.0) {
        input.lower = lower->of(input.mean);
        input.upper = upper->of(input.mean);
        if (!(input.lower < 0.0 && input.upper > 0.0) && input.mean != 0.0)  // a percentage too small to be a number
          in.problem(entry, lower->key, formatNumber(lower->value),
                     "for " + value.path + " the truncation [" + formatNumber(input.lower) + ", " + formatNumber(input.upper) +
                         "] leaves no room about the mean");
        const double mass = input.spread > 0.0 ? 0.5 * (std::erfc(-input.upper / input.spread / std::sqrt(2.0)) -
                                                         std::erfc(-input.lower / input.spread / std::sqrt(2.0)))
                                               : 1.0;
        if (input.lower < 0.0 && input.upper > 0.0 && mass < 1e-6)
          in.problem(entry, lower->key, formatNumber(lower->value),
                     "for " + value.path + " the truncation [" + formatNumber(input.lower) + ", " + formatNumber(input.upper) +
                         "] holds less than 1e-6 of the distribution (sigma " + formatNumber(input.spread) + ")");
      }
      s.inputs.push_back(input);
    }
  }
  if (!in.clean()) return nullptr;
  // The hexapod must read with every varied key at its mean, and at its mean plus about half its
  // spread (a whole-number key, a value beyond the reader's range): said now, not per sample. Tails
  // beyond the reader's range (a stiffness drawn negative) are the samples' own failures.
  if (!readsWith(in, parameters, entries, s.tree, s.inputs, [](const Input& i) { return i.nominal; }, "the varied keys written", true) ||
      !readsWith(in, parameters, entries, s.tree, s.inputs, [](const Input& i) { return i.mean; }, "every varied value at its mean") ||
      // 0.5137: about half the spread, and not a whole number of it, so that a key that takes
      // whole numbers only (encoder counts) is found.
      !readsWith(in, parameters, entries, s.tree, s.inputs, [](const Input& i) { return i.mean + 0.5137 * i.spread; },
                 "every varied value at its mean plus about half its spread"))
    return nullptr;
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
