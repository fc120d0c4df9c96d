// Scenarios: what one YAML file in scenarios/ asks hexbench to do, and the kinds of scenario.
//
// A scenario file:
//   schema_version: 1
//   kind: ik_table                 # a name from the registry (hexbench list)
//   description: "..."             # optional, one line for the report
//   hexapod: hexapod.yaml          # a hexapod file, relative to this one, or a map that
//                                  # includes one and overrides keys, e.g.
//                                  # {include: hexapod.yaml, hinge: {bending_stiffness_Nm_per_rad: 2.34e3}}
//   seed: 1                        # optional, for kinds that draw random numbers
//   solver: {max_iterations: 40}   # optional: the compliant model's Newton iteration limit and
//                                  # its step_tolerance_m and residual_tolerance_N
//   tolerances:                    # optional: golden tolerances, per table and column, in the
//     table3: {dx_um: {abs: 1e-4}} # column's unit (abs) and relative (rel)
//   parameters: {...}              # the kind's own keys
// Every scenario passes through loadScenario (strict: every problem in the file together) and
// its kind's reader, which validates the parameters and returns a job to run.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sim/config/hexapod_config.h"
#include "sim/config/yaml_reader.h"
#include "sim/model/compliant_model.h"
#include "sim/report/record.h"
#include "sim/report/results.h"

namespace hexbench::sim {

inline constexpr int kScenarioSchemaVersion = 1;

struct ScenarioContext {
  std::string name;         // file stem; names the results folder
  std::string source;       // file it came from
  std::string description;
  std::uint64_t seed = 1;
  HexapodConfig hexapod;
  /// run --hexapod: the hexapod came from the run, not the scenario, whose `hexapod:` named
  /// `hexapod_replaced` (a file name, or "an inline hexapod").
  bool hexapod_replaced_by_run = false;
  std::string hexapod_replaced;
  StaticOptions solver;  // the static solver's settings (`solver:` in the file, optional)
  /// A golden tolerance the file declares (`tolerances:`), in the column's unit.
  struct Tolerance {
    std::string table, column;
    double abs = 0.0, rel = 0.0;
    std::string where;  // FILE:LINE
  };
  std::vector<Tolerance> tolerances;
  /// The scenario as read, includes resolved and its hexapod inline (the run's --hexapod when
  /// given), as YAML text: what a record rebuilds the run from.
  std::string resolved_document;
  /// The data files its values name (a pose table), with the SHA-256 of what was read.
  std::vector<YamlDocument::DataFile> data_files;
  /// The hexapod description as read (includes resolved), for kinds that vary its keys.
  YAML::Node hexapod_tree;
  // Every number the scenario's reading checked, with its range (a hexapod file's under hexapod.).
  std::vector<RangeRead> ranges_read;
};

/// A validated scenario ready to run. run() is deterministic for a given seed, and each job
/// owns whatever it needs (a job may run on any thread, one job per thread).
class ScenarioJob {
 public:
  virtual ~ScenarioJob() = default;
  virtual ResultSet run() const = 0;
  /// The kind's inputs after defaults, for the JSON record (an object).
  virtual Json inputs() const = 0;
};

/// A job of independent samples (monte_carlo) that can run in shards: every table and plot is
/// computed from the rows of the samples alone, so rows computed in any order, on any number of
/// threads or machines, merge into exactly the results of one run.
class SampledJob : public ScenarioJob {
 public:
  virtual std::size_t sampleCount() const = 0;
  /// How many values each row holds (a merge checks the rows it reads).
  virtual std::size_t valuesPerRow() const = 0;
  /// The rows of samples [begin, end) in index order, computed on `threads` threads:
  /// [{"index": i, "values": [...], "status": "...", "solves": n, "failed_solves": n}], the values
  /// as JSON numbers (exact) or null.
  virtual Json sampleRows(std::size_t begin, std::size_t end, int threads) const = 0;
  /// The results of the rows of every sample, in index order.
  virtual ResultSet assemble(const Json& rows) const = 0;
  /// What is wrong with a row read back (a shard's), beyond its shape, or empty: for a study,
  /// draws that are not the ones sample `index` makes, or metrics on a row nothing evaluated.
  virtual std::string rowProblem(const Json& row) const = 0;
  ResultSet run() const override { return assemble(sampleRows(0, sampleCount(), 1)); }
};

/// What a kind's reader gets: the scenario, its `parameters` map, and the document that collects
/// problems. A reader asks for every key it knows; the kind calls parameters.finish() after it.
struct KindInput {
  const ScenarioContext& context;
  YamlDocument& document;
  YamlMap& parameters;
  std::size_t problems_before;
  /// No problem was found since the reader started.
  bool clean() const { return document.problems().size() == problems_before; }
  /// A problem at `map`'s key `key` (or at the map itself when the key is empty).
  void problem(const YamlMap& map, const std::string& key, const std::string& value, const std::string& message);
};

/// One kind of scenario: a name, a line for `hexbench list`, and the reader that turns the
/// parameters into a job.
class ScenarioKind {
 public:
  using Reader = std::function<std::unique_ptr<ScenarioJob>(KindInput&)>;
  ScenarioKind(std::string name, std::string summary, Reader reader)
      : name_(std::move(name)), summary_(std::move(summary)), reader_(std::move(reader)) {}

  const std::string& name() const { return name_; }
  const std::string& summary() const { return summary_; }
  /// Runs the reader, then reports unknown keys of `parameters`; nothing when the document got
  /// a problem on the way.
  std::unique_ptr<ScenarioJob> prepare(const ScenarioContext& context, YamlDocument& document,
                                       YamlMap& parameters) const;

 private:
  std::string name_, summary_;
  Reader reader_;
};

/// Every scenario kind, in the order `hexbench list` shows them.
const std::vector<ScenarioKind>& scenarioKinds();
/// The kind called `name`, or nullptr.
const ScenarioKind* findScenarioKind(const std::string& name);

struct Scenario {
  ScenarioContext context;
  const ScenarioKind* kind = nullptr;
  std::unique_ptr<ScenarioJob> job;
  std::vector<Assumption> assumptions;
  /// The record of what was run: scenario, kind, source, seed, inputs (hexapod and parameters
  /// after defaults) and assumptions. The runner adds versions, tables and the summary.
  Json record() const;
};

/// How a scenario is read beyond its file.
struct LoadOptions {
  std::string hexapod_override;  // a hexapod file that replaces the scenario's own (run --hexapod)
  /// The solver's step and residual tolerances 100 times tighter and its Jacobian step twice as
  /// large: a second solve whose difference from the first is the results' numerical residual
  /// (measured by --update-golden).
  bool tighter_solver = false;
};

/// Reads and validates a scenario file. Throws ConfigError with every problem found.
/// With `hexapod_override` (a hexapod file), that hexapod replaces the scenario's own. A .json
/// file is a record.json: the scenario it records is rebuilt from its `input.document` alone.
Scenario loadScenario(const std::string& path, const std::string& hexapod_override = "");
Scenario loadScenario(const std::string& path, const LoadOptions& options);

/// The name of the results folder of a scenario file: its stem, or for a record (a .json
/// file) the scenario it records. Throws ConfigError for a .json file that is not a record.
std::string scenarioNameOf(const std::string& path);

/// For a record (a .json file) written by a shard run, its shard K and count N; nothing for a
/// scenario file or a record of a whole run.
std::optional<std::pair<int, int>> recordedShard(const std::string& path);

/// Gives the tables of `results` the tolerances the scenario declares. Throws ConfigError
/// (file, line, key) for a table or column the results do not have, or a column of text.
void applyDeclaredTolerances(const ScenarioContext& context, ResultSet& results);
/// The same for text that stands for the file `name` (relative includes resolve beside it).
Scenario parseScenario(const std::string& text, const std::string& name, const std::string& hexapod_override = "");
Scenario parseScenario(const std::string& text, const std::string& name, const LoadOptions& options);

/// True when `path` looks like a scenario (a top-level `kind`, or `hexapod` or `parameters`
/// without a `geometry`), so that a folder run skips hexapod descriptions and the fragments
/// scenarios include, but reports a scenario whose `kind` is misspelt.
bool isScenarioFile(const std::string& path);

}  // namespace hexbench::sim
