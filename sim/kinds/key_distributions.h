// Distributions on numbers of a hexapod description addressed by key path
// (sim/config/hexapod_variation.h): how a tolerance study draws them (monte_carlo) and what a
// calibration takes as their priors (calibration), one description for both.
//
// A list of entries, each {key, distribution, mean_<unit>, sigma_<unit> | half_width_<unit> |
// sigma_percent, lower_<unit>, upper_<unit>}: a key path addressing one or more numbers, each of
// which becomes an Input of its own (a percentage is of its own mean).
//
// Tests: tests/sim/kinds/monte_carlo_test.cc and range_ends_test.cc (the reader's refusals),
// tests/sim/calibration (the priors).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "common/random.h"
#include "sim/config/yaml_reader.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {

enum class Distribution { kNormal, kTruncatedNormal, kUniform };
const char* nameOf(Distribution d);

/// One drawn number: where it is and how it is drawn, all in the key's unit.
struct Input {
  std::string path, key;
  double nominal = 0.0;
  Distribution distribution = Distribution::kNormal;
  double mean = 0.0;
  double spread = 0.0;  // σ (normal, truncated) or half width (uniform)
  // Deviations from the mean (truncated).
  double lower = -std::numeric_limits<double>::infinity(), upper = std::numeric_limits<double>::infinity();
  std::string where;      // FILE:LINE of its vary entry
  std::size_t entry = 0;  // index of its vary entry

  double draw(RandomStream& rng) const;
};

/// The unit symbol of a key's suffix ("" for none), its factor to SI (1 for none), and the
/// dimension of a symbol ("length", "angle", else the symbol itself).
std::string unitSymbol(const std::string& key);
double unitFactor(const std::string& key);
std::string dimensionOf(const std::string& symbol);

/// The standard deviation of an input's distribution, in the key's unit (a uniform's half
/// width/√3; a truncated normal's σ before truncation).
double standardDeviationOf(const Input& input);

/// What a list of entries gives: the inputs, in entry order, and the description they address (the
/// nominal tree with their nominal values written, in the joints form when any entry addresses
/// the joints).
struct KeyDistributions {
  YAML::Node tree;
  std::vector<Input> inputs;
  std::vector<YamlMap> entries;  // the list's entries, Input::entry indexes them
  bool joints = false;
};

/// Reads the entries of `list_key` in the scenario's parameters: each key path addressed in the
/// scenario's hexapod, its distribution, and checks that the hexapod reads with every value at
/// its nominal, its mean, and its mean plus about half its spread. Nothing when a problem was
/// said. `before_each` is called with each entry before it is read, to claim keys of the
/// caller's own (a calibration's `group`).
std::optional<KeyDistributions> readKeyDistributions(KindInput& in, const std::string& list_key,
                                                     const std::function<void(YamlMap&, std::size_t)>& before_each = {});

}  // namespace hexbench::sim
