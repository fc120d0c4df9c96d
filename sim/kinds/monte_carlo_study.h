// The monte_carlo kind's study, shared by its reader (monte_carlo_reader.cc), its job
// (monte_carlo.cc) and its plots (monte_carlo_plots.cc); nothing outside the kind includes it.
//
// A study: distributions on numbers of the hexapod description addressed by key path
// (sim/config/hexapod_variation.h), a number of samples, and the metrics chosen per sample.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/random.h"
#include "common/units.h"
#include "sim/config/hexapod_config.h"
#include "sim/kinds/key_distributions.h"
#include "sim/kinds/scenario.h"
#include "sim/kinds/table3_moves.h"
#include "sim/model/compliant_model.h"
#include "sim/report/results.h"

namespace hexbench::sim::monte_carlo {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- inputs ----

using sim::Distribution;
using sim::Input;
using sim::nameOf;
using sim::unitSymbol;
using sim::unitFactor;
using sim::dimensionOf;

// ---- metrics ----

/// The metric groups a scenario may choose.
extern const std::vector<std::string> kMetricGroups;

struct Metric {
  std::string name;  // column, with its unit
  std::string group;
  double bound = kNaN;  // the requirement in the metric's unit, or NaN when none applies
  bool upper = true;    // larger is worse (errors); false: smaller is worse (stiffness, safety, frequency)
  int digits = 4;
  double abs_tolerance = 0.0, rel_tolerance = 0.0;
  std::string requirement;  // what the requirement is and where it comes from ("" when none)
  // For a Table 3 metric: its figure, the commanded axis (−1: the worst over the figure's three)
  // and its load.
  std::optional<Quantity> figure;
  int axis = -1;
  bool loaded = false;
};

/// Per load, the four Table 3 figures: their column names, their quantity, and the tolerance of
/// their compensated metric.
struct Table3Column {
  const char* name;  // "translation_error_um": the metric is "<load>_max_<name>" or "<load>_<axis>_<name>"
  Quantity quantity;
  double compensated_tolerance;  // in its unit: what the compensation leaves differs per quantity
};
extern const Table3Column kTable3Columns[4];

/// The columns the chosen groups give, in a fixed order, each with the requirement that applies:
/// a Table 3 figure whose requirement is given per axis becomes one metric per axis.
std::vector<Metric> metricsOf(const std::vector<std::string>& groups, const Requirements& requirements);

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
  double translation = 6e-3, rotation = 0.6 * units::kDeg, push = 1000.0;

  bool chosen(const std::string& group) const;
};

/// The study a scenario's parameters describe; nothing when a problem was said (in.problem).
std::unique_ptr<Study> readStudy(KindInput& in);

// ---- plots (monte_carlo_plots.cc) ----

/// One histogram panel per metric over the samples that are ok (`ok_metrics[m]`), the nominal
/// hexapod's value dashed and the requirement in vermillion.
Plot histogramPlot(const Study& study, const std::vector<std::vector<double>>& ok_metrics,
                   const std::vector<double>& nominal_values);
/// Per metric, the inputs with the largest rank correlation `rho[input][metric]` over `ok` samples.
Plot tornadoPlot(const Study& study, const std::vector<std::vector<double>>& rho, std::size_t ok);

}  // namespace hexbench::sim::monte_carlo
