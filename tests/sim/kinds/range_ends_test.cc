// Every numeric key at both ends of its allowed range, through the kinds that use it: whatever the
// reader accepts must end as a run does with exit 0 (ran), 2 (refused as bad input) or 4 (some
// solves did not converge), never with an internal error, and no table, note or summary may hold
// inf or nan. The keys and their ranges are the ones the reader itself checked (RangeRead), so a
// key added later is tested without a change here. Each kind runs at cheap settings, and a key
// that scales the work (a count, a step, a time) is tried at a cheap value at its costly end.
//
// A hostile pass found inputs that check accepted and run ended in an internal error (a massless
// nut in modes, a tiny hinge stiffness, a resolution sample too long for two readings, inf factors
// in hinge_sweep and notch_design) and a lateral stiffness printed as inf.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "common/config_error.h"
#include "sim/config/yaml_reader.h"
#include "sim/kinds/scenario.h"
#include "sim/report/results.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(HEXBENCH_SOURCE_DIR) / "scenarios";

// A kind at cheap settings: its default scenario with these parameters replaced.
struct Probe {
  const char* kind;
  const char* scenario;    // the default suite's file
  const char* parameters;  // YAML map merged over its parameters
  bool hexapod_keys;       // whether the hexapod's keys run through it too
};

const Probe kProbes[] = {
    {"ik_table", "ik_table3_poses.yaml", "{poses: [{name: home}, {name: x, x_mm: 1}]}", true},
    {"stiffness", "stiffness.yaml", "{}", true},
    {"workspace", "workspace_xy.yaml", "{grid: {x_mm: {from: -1, to: 1, steps: 2}, y_mm: {from: -1, to: 1, steps: 2}}}", true},
    {"table3", "table3.yaml", "{}", true},
    {"moves", "moves.yaml", "{elevation_deg: 90, payload: off, commands: [rigid]}", false},
    {"lateral_stiffness", "lateral_stiffness.yaml", "{steps: 2}", true},
    {"helix", "helix.yaml", "{steps: 100}", false},
    {"elevation_sweep", "elevation_sweep.yaml", "{step_deg: 45}", false},
    {"hinge_sweep", "hinge_sweep.yaml",
     "{sweep: [{stiffness: bending, from_factor: 0.5, to_factor: 2}], points: 2, spacing: linear, payload: off}", false},
    {"modes", "modes.yaml", "{modes: 3, response: {force_point_mm: [0, 0, 300], min_frequency_Hz: 5, max_frequency_Hz: 100, points: 3}}",
     true},
    {"notch_design", "notch_design.yaml", "{radii: 2}", false},
    {"resolution", "resolution.yaml", "{segments: 2, sample_time_s: 0.1, settle_time_s: 0.1}", true},
    {"repeatability", "repeatability.yaml", "{cycles: 2, sample_time_s: 0.1, settle_time_s: 0.1}", false},
    {"calibration", "examples/calibration/paper_lateral_hinges.yaml",
     "{measurements: " HEXBENCH_SOURCE_DIR "/scenarios/examples/calibration/paper_lateral_stiffness.csv, threshold: 1, "
     "max_iterations: 50, robust_loss: {type: huber, scale_sigma: 3}}", false},
    {"measurement_simulation", "examples/calibration/as_built.yaml",
     "{commands: {random: {count: 2, translation_mm: 1, rotation_deg: 0.01}, elevations_deg: [90]}}", false},
    {"measurement_plan", "examples/calibration/plan.yaml",
     "{commands: {random: {count: 2, translation_mm: 1, rotation_deg: 0.01}, elevations_deg: [90]}, count: 2, identify: "
     "[{key: hinge.axial_stiffness_N_per_m, group: one, distribution: normal, sigma_percent: 10}]}", false},
    {"compensation_table", "compensation_table.yaml", "{elevation: {from_deg: 0, to_deg: 90, step_deg: 45}, max_order: 2, order: 1}",
     false},
    {"monte_carlo", "monte_carlo.yaml", "{samples: 2}", false},
};

// The default scenario of `probe`, its hexapod inline (so that every hexapod key has a path in
// the scenario), its parameters at the probe's settings.
YAML::Node probeTree(const Probe& probe) {
  YAML::Node tree = YAML::LoadFile((kScenarios / probe.scenario).string());
  const YamlDocument hexapod = YamlDocument::load((kScenarios / "hexapod.yaml").string());
  tree["hexapod"] = YAML::Clone(hexapod.resolved());
  const YAML::Node overrides = YAML::Load(probe.parameters);
  for (const auto& entry : overrides) tree["parameters"][entry.first.Scalar()] = entry.second;
  return tree;
}

// Writes `value` at a key path as messages name it ("hexapod.geometry.pivot_mm[2]"), into the
// {value, assumption} wrapper when there is one. False when the path is not in the tree.
bool writeAt(YAML::Node tree, const std::string& path, const std::string& value) {
  std::vector<std::string> parts;
  for (std::size_t at = 0; at <= path.size();) {
    const std::size_t dot = path.find('.', at);
    parts.push_back(path.substr(at, dot == std::string::npos ? std::string::npos : dot - at));
    if (dot == std::string::npos) break;
    at = dot + 1;
  }
  YAML::Node node = tree;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    std::string part = parts[p];
    std::vector<std::size_t> indices;
    for (std::size_t open = part.find('['); open != std::string::npos; open = part.find('[')) {
      const std::size_t close = part.find(']', open);
      indices.push_back(std::stoul(part.substr(open + 1, close - open - 1)));
      part.erase(open, close - open + 1);
    }
    if (!node.IsMap() || !node[part]) return false;
    node.reset(node[part]);
    if (node.IsMap() && node["value"] && (p + 1 == parts.size() || !indices.empty())) node.reset(node["value"]);
    for (const std::size_t k : indices) {
      if (!node.IsSequence() || k >= node.size()) return false;
      node.reset(node[k]);
    }
  }
  if (node.IsMap() && node["value"]) node.reset(node["value"]);
  if (!node.IsScalar()) return false;
  node = value;
  return true;
}

std::string number(double value, bool whole) {
  char text[40];
  if (whole) std::snprintf(text, sizeof text, "%.0f", value);
  else std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

// Where "inf", "infinity" or "nan" stands as a word (any case) in `text`, or npos. (Not
// std::regex: GCC 12 warns inside <regex> in the sanitizer build, which builds with -Werror.)
std::size_t nonFiniteWord(const std::string& text) {
  const auto letter = [&](std::size_t i) { return i < text.size() && (std::isalpha(static_cast<unsigned char>(text[i])) || text[i] == '_'); };
  std::string lower = text;
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"infinity", "inf", "nan"}) {
    const std::size_t n = std::strlen(word);
    for (std::size_t at = lower.find(word); at != std::string::npos; at = lower.find(word, at + 1))
      if ((at == 0 || !letter(at - 1)) && !letter(at + n)) return at;
  }
  return std::string::npos;
}

// What a run of `text` ends with: 0, 2 or 4 as the runner would say, or 1 with the reason.
int runOf(const std::string& text, const std::string& name, std::string& why) {
  try {
    const Scenario scenario = parseScenario(text, name);
    const ResultSet results = scenario.job->run();
    std::string all = results.fullSummary() + "\n";
    for (const ResultTable& t : results.tables) {
      all += toCsv(t);
      all += t.notes + "\n";
    }
    if (const std::size_t at = nonFiniteWord(all); at != std::string::npos) {
      why = "an output holds inf or nan: ..." + all.substr(at < 150 ? 0 : at - 150, 300) + "...";
      return 1;
    }
    return results.failed_solves > 0 ? 4 : 0;
  } catch (const ConfigError& e) {
    why = e.what();
    return 2;
  } catch (const std::exception& e) {
    why = std::string("internal error: ") + e.what();
    return 1;
  }
}

// Keys that scale a run's work: at the end of their range a run would take hours (a million
// Monte Carlo samples, steps of 0.1 deg over 90), so that end is tried at a cheap value on its
// side of the range instead; the run's own loops are the same at any count.
const std::map<std::string, double> kCheapEnd = {
    {"parameters.samples", 4},        {"parameters.points", 3},          {"parameters.response.points", 5},
    {"parameters.steps", 110},        {"parameters.radii", 3},           {"parameters.segments", 3},
    {"parameters.cycles", 3},         {"parameters.modes", 60},          {"parameters.grid.x_mm.steps", 3},
    {"parameters.grid.y_mm.steps", 3}, {"parameters.elevation.step_deg", 30}, {"parameters.step_deg", 30},
    {"parameters.sample_time_s", 0.5}, {"parameters.settle_time_s", 0.5}, {"parameters.poses", 2},
    {"parameters.sensors.sample_rate_Hz", 1000}};

class RangeEnds : public ::testing::TestWithParam<Probe> {};

TEST_P(RangeEnds, EveryKeyAtBothEndsRunsOrIsRefusedNeverAnInternalError) {
  const Probe& probe = GetParam();
  const YAML::Node base = probeTree(probe);
  const std::string name = (fs::temp_directory_path() / (std::string("range_ends_") + probe.kind + ".yaml")).string();
  std::string why;
  ASSERT_EQ(runOf(YAML::Dump(base), name, why), 0) << probe.kind << " at its cheap settings: " << why;
  const Scenario nominal = parseScenario(YAML::Dump(base), name);
  std::map<std::string, RangeRead> keys;  // once per path
  for (const RangeRead& r : nominal.context.ranges_read) keys.emplace(r.path, r);
  std::map<int, int> codes;
  int tried = 0;
  for (const auto& [path, read] : keys) {
    if (path.rfind("hexapod.", 0) == 0 && !probe.hexapod_keys) continue;
    if (path == "schema_version" || path == "hexapod.schema_version") continue;  // one value only
    // A real hexapod's range has two ends.
    EXPECT_TRUE(std::isfinite(read.range.lower) && std::isfinite(read.range.upper))
        << path << " has an unbounded range: " << read.range.describe(read.unit);
    if (!std::isfinite(read.range.lower) || !std::isfinite(read.range.upper)) continue;
    const double span = read.range.upper - read.range.lower;
    const double ends[2] = {read.range.lower_open ? read.range.lower + 1e-9 * span : read.range.lower,
                            read.range.upper_open ? read.range.upper - 1e-9 * span : read.range.upper};
    for (int side = 0; side < 2; ++side) {
      double end = ends[side];
      // The work-scaling end (the top of a count, the bottom of a step, the top of a time or rate).
      const auto cheap = kCheapEnd.find(path);
      const bool costly = path.find("step_deg") != std::string::npos ? side == 0 : side == 1;
      if (cheap != kCheapEnd.end() && costly) end = cheap->second;
      YAML::Node tree = YAML::Clone(base);
      const std::string value = number(end, read.whole);
      ASSERT_TRUE(writeAt(tree, path, value)) << "cannot write " << path;
      const int code = runOf(YAML::Dump(tree), name, why);
      ++tried;
      ++codes[code];
      EXPECT_NE(code, 1) << probe.kind << ": " << path << " = " << value << " " << read.unit << ": " << why;
      // An end of the range is inside it: the key's own range check never refuses it (another
      // check across keys may).
      if (code == 2) {
        EXPECT_EQ(why.find(path + " = " + value + ": " + read.range.describe(read.unit)), std::string::npos)
            << probe.kind << ": " << why;
      }
    }
  }
  std::string summary;
  for (const auto& [code, count] : codes) summary += " exit " + std::to_string(code) + ": " + std::to_string(count) + ";";
  std::printf("%s: %d runs (%zu keys x 2 ends):%s\n", probe.kind, tried, keys.size(), summary.c_str());
}

INSTANTIATE_TEST_SUITE_P(EveryKind, RangeEnds, ::testing::ValuesIn(kProbes),
                         [](const ::testing::TestParamInfo<Probe>& p) { return std::string(p.param.kind); });

}  // namespace
}  // namespace hexbench::sim
