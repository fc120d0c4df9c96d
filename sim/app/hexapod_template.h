// What `hexbench init` writes: a minimal commented hexapod file in which every value is marked as
// an assumption with what it was calibrated for, and one scenario per kind that uses it.
//
// Tests: tests/sim/app/init_test.cc.
#pragma once

#include <string>
#include <vector>

namespace hexbench::sim {

struct TemplateFile {
  std::string name;  // relative to the new folder
  std::string text;
};

/// The hexapod file of the template, its geometry in the symmetric form or (`joints`) as the
/// twelve hinge centres. `name` goes into its header.
std::string hexapodTemplate(const std::string& name, bool joints);

/// Every file of a new hexapod folder: hexapod.yaml, one scenario per kind (taken from the default
/// suite in `scenarios_dir`, each naming hexapod.yaml), and a pose file for the moves kind.
/// Throws std::runtime_error when a default scenario cannot be read.
std::vector<TemplateFile> templateFiles(const std::string& name, bool joints, const std::string& scenarios_dir);

}  // namespace hexbench::sim
