// Writing one scenario's result folder: every file goes into a staging folder beside the
// output folder, which then replaces <out>/<scenario> whole, so a reader never sees a folder
// half written and a failed scenario leaves the old results in place.
#pragma once

#include <string>
#include <vector>

#include "sim/report/results.h"

namespace hexbench::sim {

struct ResultFiles {
  std::string scenario;     // names the folder
  std::string description;  // for report.md
  std::string record_json;  // record.json, complete
  const ResultSet* results = nullptr;
};

/// Writes <out_dir>/<scenario>/ (CSV per table, report.md, record.json, PNG per plot) and
/// returns the plots that could not be drawn (the tables are written regardless: a plot is a
/// view of them). Throws std::runtime_error when a file cannot be written; the old folder stays.
std::vector<std::string> writeResultFolder(const ResultFiles& files, const std::string& out_dir);

}  // namespace hexbench::sim
