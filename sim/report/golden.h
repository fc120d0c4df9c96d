// Golden reference tables: comparison of results with them, and their explicit update.
//
// results/golden/<scenario>/<table>.csv is a reference table; beside it
// <table>.tolerances.csv declares, per column, the absolute and relative tolerance
// (`column,abs,rel,residual,source,declared_abs,declared_rel`): a number passes when
// |result - golden| <= abs + rel*|golden|.
// Columns without a tolerance line, and text columns, must match exactly. `residual` is the
// largest change of the column that --update-golden measured by solving the scenario a second
// time with 100x tighter solver tolerances and another Jacobian step (empty when not measured);
// `source` says who set the line: `kind` (the kind's calibrated default), `scenario FILE:LINE`
// (the scenario's `tolerances:` section), anything else a person (kept by --update-golden).
// `declared_abs` and `declared_rel` are what hexbench declared when it wrote the line: abs and rel
// edited away from them mark a line a person set, whatever its source. Older forms
// (`column,abs,rel`, and without the declared columns) are still read.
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
/// How one column compared: its largest differences and the tolerance they were held to.
struct ColumnComparison {
  std::string column;
  int cells = 0;         // cells compared
  int beyond = 0;        // of which differ beyond tolerance (text: differ at all)
  double max_abs = 0.0;  // largest |result - reference| of the numbers
  double max_rel = 0.0;  // largest |result - reference| / |reference|, over references != 0
  double max_fraction = 0.0;  // largest |result - reference| / its tolerance (numbers with one)
  bool has_tolerance = false;  // false: compared exactly
  double abs_tolerance = 0.0, rel_tolerance = 0.0;
};

struct TableComparison {
  std::string table;    // path relative to the golden folder
  std::string problem;  // set when the cells could not be compared (columns or rows differ, missing)
  std::vector<ColumnComparison> columns;
};

std::vector<std::string> compareTable(const std::string& result_csv, const std::string& golden_csv,
                                      const std::optional<std::string>& tolerances_csv, const std::string& label,
                                      const std::string& tolerances_label = "", TableComparison* summary = nullptr);

/// Compares every reference table under `golden_dir` with the same table under `results_dir`.
/// A missing result table is a difference, and so is a result table with no reference (the
/// references themselves are skipped when `golden_dir` lies inside `results_dir`, and so are
/// staging folders). Tables compared exactly for want of a tolerance file are listed in `notes`.
/// Throws ConfigError when a folder does not exist, or a table or tolerance file is malformed.
/// With `present_only`, only the scenarios that have a folder in `results_dir` are compared
/// (a run of one scenario against the whole suite's references), and the skipped ones are
/// counted in `notes`. `summary`, when given, receives one entry per reference table.
std::vector<std::string> compareWithGolden(const std::string& results_dir, const std::string& golden_dir,
                                           std::vector<std::string>* notes = nullptr,
                                           std::vector<TableComparison>* summary = nullptr, bool present_only = false);

/// The summary as text: per table, the columns that differ with their largest absolute and
/// relative differences against their tolerance, and a count of the identical ones.
std::string comparisonSummary(const std::vector<TableComparison>& summary);

/// The summary in one line per table that differs beyond tolerance (or could not be compared):
/// how many of its columns are beyond tolerance and which, and its largest difference against its
/// tolerance; then one line counting the tables within tolerance.
std::string comparisonLines(const std::vector<TableComparison>& summary);

/// The tolerance file of a table, from its columns' declared tolerances, with each column's
/// measured residual when `residuals` has one.
std::string tolerancesCsv(const ResultTable& table, const std::vector<ColumnComparison>& residuals = {});

/// The file that marks <golden>/<scenario> as references hexbench wrote; it lists their files.
inline constexpr const char* kGoldenMarker = ".hexbench-golden";

/// Writes the scenario's tables as its new references and returns what changed (one line per
/// table: new, unchanged, or the differences; then what changed in its tolerance file).
/// Tolerance lines a person set (a source other than `kind` or `scenario ...`, or numbers that
/// differ from the kind's default under source `kind`) are kept and said to be kept. With
/// `resolved` (the same tables from a second solve with tighter solver settings) each column's
/// residual is measured and written, and a tolerance less than ten times its residual, or a
/// column compared exactly that the second solve changes, is reported.
/// The folder gets the ownership rule of result folders: a file is replaced only when the
/// folder's marker (kGoldenMarker) lists it, or, in a folder from before the marker, when it is a
/// table with a tolerance file of hexbench's beside it (or that file); a symbolic link, a folder
/// of another scenario's or any other file is refused (ConfigError) before anything is written.
/// With `record` (the run's record.json without its tables), the folder keeps it as record.json:
/// the inputs and build its tables were made from, which `compare` sets against the results'.
std::vector<std::string> updateGolden(const std::string& golden_dir, const std::string& scenario,
                                      const std::vector<ResultTable>& tables,
                                      const std::vector<ResultTable>* resolved = nullptr, const std::string* record = nullptr);

/// The name of the record a golden folder keeps.
inline constexpr const char* kGoldenRecord = "record.json";

}  // namespace hexbench::sim
