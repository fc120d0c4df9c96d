// Every numeric key of the default hexapod file changes something: each one is perturbed alone
// and a set of small probe scenarios (and, for the hinge stop, the compliant model beyond the
// stop, which no kind commands) must give a different output; or its assumption text says it is
// not used by any kind yet.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "common/files.h"
#include "sim/config/hexapod_reader.h"
#include "sim/kinds/scenario.h"
#include "sim/model/compliant_model.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(HEXBENCH_SOURCE_DIR) / "scenarios";
constexpr const char* kNotUsedYet = "not used by any kind yet";

// One numeric value of the file: its dotted path, the node that holds it (inside a
// {value, assumption} wrapper when there is one) and the wrapper's reason.
struct NumericKey {
  std::string path;
  std::vector<std::string> keys;  // the map keys down to the value
  int index = -1;                 // element of a list, or −1
  double value = 0.0;
  bool whole = false;
  std::string reason;
};

bool asNumber(const YAML::Node& node, double& value) {
  if (!node.IsScalar()) return false;
  const std::string text = node.Scalar();
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return !text.empty() && end == text.c_str() + text.size();
}

void collect(const YAML::Node& map, std::vector<std::string> keys, std::vector<NumericKey>& out) {
  for (const auto& entry : map) {
    std::vector<std::string> here = keys;
    here.push_back(entry.first.Scalar());
    YAML::Node value = entry.second;
    std::string reason;
    if (value.IsMap() && value["value"]) {
      reason = value["assumption"] ? value["assumption"].Scalar() : "";
      value.reset(value["value"]);  // (an assignment would replace the wrapper in the tree)
    }
    std::string path;
    for (const std::string& k : here) path += (path.empty() ? "" : ".") + k;
    double number = 0.0;
    if (value.IsMap()) {
      collect(value, here, out);
    } else if (value.IsSequence()) {
      for (std::size_t i = 0; i < value.size(); ++i)
        if (asNumber(value[i], number))
          out.push_back({path + "[" + std::to_string(i) + "]", here, int(i), number, false, reason});
    } else if (asNumber(value, number) && here.back() != "schema_version") {
      // Counts are whole numbers; every other key takes any value.
      out.push_back({path, here, -1, number, here.back().find("counts") != std::string::npos, reason});
    }
  }
}

// A changed value, up by a tenth (or a small step from zero), or down when `down`.
double perturbed(const NumericKey& key, bool down) {
  const double factor = down ? 0.9 : 1.1;
  if (key.value != 0.0) return key.whole ? std::round(key.value * factor + (down ? -1.0 : 1.0)) : key.value * factor;
  const std::string& name = key.keys.back();
  if (name.find("_deg") != std::string::npos) return 5.0;
  if (name.find("_mm") != std::string::npos) return 10.0;
  if (name.find("_m_per_rad") != std::string::npos) return 0.01;
  return 0.1;
}

std::string emit(const YAML::Node& root) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << root;
  return std::string(out.c_str()) + "\n";
}

class KeyCoverage : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("hexbench_key_coverage_" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Probe scenarios, small versions of the suite's kinds, on the hexapod at `hexapod`.
  std::vector<std::string> probes(const fs::path& hexapod) const {
    const std::string head = "schema_version: 1\nhexapod: " + hexapod.string() + "\n";
    std::vector<std::string> texts = {
        head + "kind: stiffness\nparameters: {point_mm: [0, 0, 100], pose: {x_mm: 2, beta_deg: 0.2}}\n",
        head + "kind: ik_table\nparameters: {poses: [{name: p, x_mm: 3, z_mm: 1, gamma_deg: 0.3}]}\n",
        head + "kind: workspace\nparameters: {grid: {z_mm: {from: -14, to: 14, steps: 29}, gamma_deg: {from: -4, to: 4, steps: 17}}}\n",
        head + "kind: table3\nparameters: {translation_mm: 6, rotation_deg: 0.6, elevation_deg: 60}\n",
        // Inertia and damping: every mode, and both dampings of the responses.
        head + "kind: modes\nparameters: {elevation_deg: 60, payload: on, modes: 48, damping: modal, response: "
               "{force_point_mm: [0, 0, 300], min_frequency_Hz: 10, max_frequency_Hz: 500, points: 20}}\n",
        head + "kind: modes\nparameters: {elevation_deg: 60, payload: on, modes: 1, damping: stiffness_proportional, "
               "response: {force_point_mm: [0, 0, 300], min_frequency_Hz: 10, max_frequency_Hz: 500, points: 20}}\n",
    };
    for (const char* kind : {"resolution", "repeatability"}) {
      YAML::Node s = YAML::LoadFile((kScenarios / (std::string(kind) + ".yaml")).string());
      s["hexapod"] = hexapod.string();
      s["parameters"]["sample_time_s"] = 0.2;
      s["parameters"][std::string(kind) == "resolution" ? "segments" : "cycles"] = 2;
      texts.push_back(emit(s));
    }
    // Steps of 25 nm along z (about 21 nm of leg, where the 20 nm stick-slip threshold decides),
    // with long dwells (thermal drift).
    YAML::Node fine = YAML::LoadFile((kScenarios / "resolution.yaml").string());
    fine["hexapod"] = hexapod.string();
    fine["parameters"]["translation_axis"] = "z";
    fine["parameters"]["translation_step_um"] = 0.025;
    fine["parameters"]["segments"] = 2;
    fine["parameters"]["sample_time_s"] = 0.2;
    fine["parameters"]["settle_time_s"] = 60;
    texts.push_back(emit(fine));
    return texts;
  }

  // The probes' outputs one after another, stopping at the first that differs from `reference`
  // (all of them when `reference` is empty). Returns the outputs computed.
  std::vector<std::string> outputs(const fs::path& hexapod, const std::vector<std::string>& reference) const {
    std::vector<std::string> out;
    const std::vector<std::string> texts = probes(hexapod);
    for (std::size_t k = 0; k < texts.size(); ++k) {
      const Scenario scenario = parseScenario(texts[k], (dir_ / ("probe" + std::to_string(k) + ".yaml")).string());
      std::string text;
      for (const ResultTable& t : scenario.job->run().tables) text += toCsv(t);
      out.push_back(text);
      if (!reference.empty() && out.back() != reference[k]) return out;
    }
    // The compliant model 30 mm sideways, where hinges rest on their stops (no kind commands it).
    const CompliantModel model(loadHexapodConfig(hexapod.string()));
    ModelWorkspace workspace(model);
    kinematics::Pose pose = model.geometry().homePose();
    pose[0] += 30e-3;
    const StaticSolution s = workspace.solve(model.motorAngles(pose, true), pose);
    char line[256];
    std::snprintf(line, sizeof line, "%s %.17g %.17g %.17g %.17g", s.converged() ? "ok" : "not converged", s.pose[0],
                  s.pose[1], s.pose[2], s.pose[4]);
    out.push_back(line);
    return out;
  }

  fs::path dir_;
};

TEST_F(KeyCoverage, EveryNumericKeyOfTheDefaultHexapodChangesAnOutputOrSaysItIsNotUsedYet) {
  const fs::path source = kScenarios / "hexapod.yaml";
  const YAML::Node root = YAML::LoadFile(source.string());
  std::vector<NumericKey> keys;
  collect(root, {}, keys);
  ASSERT_GT(keys.size(), 40u);
  const fs::path nominal = dir_ / "nominal.yaml";
  writeFileAtomically(nominal.string(), emit(root));
  const std::vector<std::string> reference = outputs(nominal, {});

  std::vector<std::string> unused, documented;
  const fs::path file = dir_ / "perturbed.yaml";
  for (const NumericKey& key : keys) {
    // Up a tenth; where that is not a valid hexapod (a thin plate's I_zz = I_xx + I_yy), down.
    for (const bool down : {false, true}) {
      YAML::Node copy = YAML::Clone(root);
      YAML::Node node = copy;
      for (const std::string& k : key.keys) node.reset(node[k]);
      if (node.IsMap() && node["value"]) node.reset(node["value"]);
      const double changed = perturbed(key, down);
      if (key.index >= 0) node[std::size_t(key.index)] = changed;
      else node = key.whole ? YAML::Node(static_cast<long long>(changed)) : YAML::Node(changed);
      writeFileAtomically(file.string(), emit(copy));
      try {
        (void)loadHexapodConfig(file.string());
        break;
      } catch (const ConfigError& e) {
        ASSERT_FALSE(down) << key.path << " cannot be changed either way: " << e.what();
      }
    }
    const std::vector<std::string> got = outputs(file, reference);
    // A change is a change of results, not a solve that fails: no probe may stop converging.
    for (const std::string& text : got) EXPECT_EQ(text.find("not converged"), std::string::npos) << key.path;
    const bool differs = got.size() < reference.size() || got != reference;
    const bool says_unused = key.reason.find(kNotUsedYet) != std::string::npos;
    if (says_unused) documented.push_back(key.path);
    // A key documented as unused must really change nothing, and every other key something.
    if (differs == says_unused) unused.push_back(key.path + (says_unused ? " (documented as unused, yet it changed an output)" : ""));
  }
  EXPECT_THAT(unused, ::testing::IsEmpty());
  // The keys the file documents as not used by any kind yet, as of this test: none since the
  // modes kind uses the inertias and the damping.
  EXPECT_THAT(documented, ::testing::IsEmpty());
}

}  // namespace
}  // namespace hexbench::sim
