// What differs between the inputs of two runs of a scenario, from their records (record.json):
// for `compare`, which says first whether the references were made from other inputs or by
// another build, so that a regression after a code change reads differently from one after an
// input change.
#pragma once

#include <string>
#include <vector>

#include "sim/report/record.h"

namespace hexbench::sim {

/// One difference: a key path of the scenario document as hexbench read it (its `input.document`,
/// with the hexapod and every included file resolved), or of the build (`versions`).
struct InputDifference {
  std::string key;          // "hexapod.hinge.bending_stiffness_Nm_per_rad", "hexbench build"
  std::string reference;    // the value the references were made with ("" when absent)
  std::string result;       // the value of the results compared
  enum class Kind {
    kValue,  // a value of the inputs
    kText,   // a text that describes one (an assumption's reason, a source, a description)
    kFile,   // a data file the inputs name (a pose table), by its SHA-256
    kBuild,  // the build (versions)
  };
  Kind kind = Kind::kValue;

  /// "hexapod.hinge.bending_stiffness_Nm_per_rad 1170 → 1181.7".
  std::string text() const;
};

/// The differences between the record of the results and that of the references: every scalar
/// of their input documents by key path (a `{value, assumption}` or `{value, source}` entry as its
/// value, its reason a text of its own; a list's items by index; numbers equal as numbers, 1.17e3
/// and 1170, are the same), the data files they name by their SHA-256, then their builds (the git
/// revision as "hexbench build", with "-dirty" when the tree had changes, the compiler and
/// libraries by name; gnuplot only draws and is left out).
std::vector<InputDifference> inputDifferences(const Json& result_record, const Json& reference_record);

/// The scalars of a YAML document by key path, in document order. Throws ConfigError (naming
/// `label`) when the text is not YAML.
std::vector<std::pair<std::string, std::string>> flattenedYaml(const std::string& text, const std::string& label);

}  // namespace hexbench::sim
