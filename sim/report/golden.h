// Golden reference tables: comparison of results with them, and their explicit update.
//
// results/golden/<scenario>/<table>.csv is a reference table; beside it
// <table>.tolerances.csv declares, per column, the absolute and relative tolerance
// (`column,abs,rel`): a number passes when |result − golden| ≤ abs + rel·|golden|. Columns
// without a tolerance line, and text columns, must match exactly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sim/report/results.h"

namespace hexbench::sim {

/// The differences beyond tolerance between one result table and its reference, each a line
/// naming the table, row, column and both values. `label` prefixes every line; without a
/// tolerance file every cell must match exactly. A table that is not well-formed CSV (a row of
/// another width, CRLF, empty, an open quote, a cell like "nan" or "inf" that hexbench never
/// writes) or a tolerance file that is not (another header, a tolerance that is negative, not
/// finite or not a number, two lines for one column, a column the reference does not have) is a
/// ConfigError naming the file (`tolerances_label` for the tolerance file) and line.
std::vector<std::string> compareTable(const std::string& result_csv, const std::string& golden_csv,
                                      const std::optional<std::string>& tolerances_csv, const std::string& label,
                                      const std::string& tolerances_label = "");

/// Compares every reference table under `golden_dir` with the same table under `results_dir`.
/// A missing result table is a difference, and so is a result table with no reference (the
/// references themselves are skipped when `golden_dir` lies inside `results_dir`, and so are
/// staging folders). Tables compared exactly for want of a tolerance file are listed in `notes`.
/// Throws ConfigError when a folder does not exist, or a table or tolerance file is malformed.
std::vector<std::string> compareWithGolden(const std::string& results_dir, const std::string& golden_dir,
                                           std::vector<std::string>* notes = nullptr);

/// The tolerance file of a table, from its columns' declared tolerances.
std::string tolerancesCsv(const ResultTable& table);

/// Writes the scenario's tables as its new references and returns what changed (one line per
/// table: new, unchanged, or the differences).
std::vector<std::string> updateGolden(const std::string& golden_dir, const std::string& scenario,
                                      const std::vector<ResultTable>& tables);

}  // namespace hexbench::sim
