// Scenarios: what one YAML file in scenarios/ asks hexbench to do, and the registry of the
// kinds of scenario it knows.
//
// A scenario file:
//   schema_version: 1
//   kind: ik_table                 # a name from the registry (hexbench list)
//   description: "..."             # optional, one line for the report
//   hexapod: hexapod.yaml          # a hexapod file, relative to this one, or a map that
//                                  # includes one and overrides keys, e.g.
//                                  # {include: hexapod.yaml, hinge: {bending_stiffness_Nm_per_rad: 2.34e3}}
//   seed: 1                        # optional, for kinds that draw random numbers
//   parameters: {...}              # the kind's own keys
// Every scenario passes through loadScenario (strict: every problem in the file together) and
// its kind's prepare(), which validates the parameters and returns a job to run.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/config/hexapod_config.h"
#include "sim/config/yaml_reader.h"
#include "sim/report/json_writer.h"
#include "sim/report/results.h"

namespace hexbench::sim {

inline constexpr int kScenarioSchemaVersion = 1;

struct ScenarioContext {
  std::string name;         // file stem; names the results folder
  std::string source;       // file it came from
  std::string description;
  std::uint64_t seed = 1;
  HexapodConfig hexapod;
};

/// A validated scenario ready to run. run() is deterministic for a given seed, and each job
/// owns whatever it needs (a job may run on any thread, one job per thread).
class ScenarioJob {
 public:
  virtual ~ScenarioJob() = default;
  virtual ResultSet run() const = 0;
  /// The kind's inputs after defaults, for the JSON record (an object's fields).
  virtual void describeInputs(JsonWriter& json) const = 0;
};

class ScenarioKind {
 public:
  virtual ~ScenarioKind() = default;
  virtual std::string name() const = 0;
  virtual std::string summary() const = 0;  // one line for `hexbench list`
  /// Reads and checks `parameters` (problems go to `document`); returns nothing when the
  /// document has problems.
  virtual std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                               YamlMap& parameters) const = 0;
};

/// Every scenario kind, in the order `hexbench list` shows them.
const std::vector<const ScenarioKind*>& scenarioKinds();
/// The kind called `name`, or nullptr.
const ScenarioKind* findScenarioKind(const std::string& name);

struct Scenario {
  ScenarioContext context;
  const ScenarioKind* kind = nullptr;
  std::unique_ptr<ScenarioJob> job;
  std::vector<Assumption> assumptions;
};

/// Reads and validates a scenario file. Throws ConfigError with every problem found.
Scenario loadScenario(const std::string& path);
/// The same for text that stands for the file `name` (relative includes resolve beside it).
Scenario parseScenario(const std::string& text, const std::string& name);

/// True when `path` looks like a scenario (has a top-level `kind`), so that a folder run skips
/// hexapod descriptions that sit beside the scenarios.
bool isScenarioFile(const std::string& path);

}  // namespace hexbench::sim
