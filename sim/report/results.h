// Result tables of a scenario and the files they are written to.
//
// One ResultSet per scenario run: tables (each written as CSV, all of them in one Markdown
// report and one JSON record) and plots (PNG through gnuplot). Column names carry their unit
// (`length_mm`, `err_x_um`); every table ends with a `status` column, and a row whose status
// is not "ok" (a limit crossed, a solve that did not converge) is marked so in every format.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace hexbench::sim {

/// A tolerance of one row of a column whose rows are of different quantities (a summary with a
/// metric per row, its unit in the metric's name): for the row whose first cell is `row`, in place
/// of the column's. Its line in the tolerance file is named `column[row]`.
struct RowTolerance {
  std::string row;
  double abs = 0.0, rel = 0.0;
};

struct Column {
  std::string name;        // with its unit, e.g. "length_mm"
  int digits = 6;          // decimals in the Markdown table
  double abs_tolerance = 0.0;  // for golden comparison, in the column's unit
  double rel_tolerance = 0.0;
  // Who set the tolerance: empty for the kind's default, "scenario FILE:LINE" for a tolerance
  // declared by the scenario file (its `tolerances:` section).
  std::string tolerance_source = "";
  std::vector<RowTolerance> row_tolerances = {};
};

struct Cell {
  double number = 0.0;
  std::string text;
  bool is_text = false;
  static Cell of(double value) { return {value, "", false}; }
  static Cell of(int value) { return {static_cast<double>(value), "", false}; }
  static Cell of(std::string value) { return {0.0, std::move(value), true}; }
};

struct ResultTable {
  std::string name;   // file stem: <scenario>/<name>.csv
  std::string title;  // heading in the Markdown report
  std::vector<Column> columns;  // without the status column, which every table has last
  std::vector<std::vector<Cell>> rows;
  std::vector<std::string> status;  // per row: "ok" or what is wrong
  std::string notes;  // Markdown paragraph under the table (paper figures, assumptions)
  bool in_report = true;  // false for tables too long for people: a summary in the report, rows in CSV and JSON only
  /// The column whose largest magnitudes are the worst rows, which the report shows of a table
  /// too long to show whole (empty: the rows whose status is not "ok", then the first).
  std::string worst_by = "";

  /// For a table too long to hold as cells (a grid of a million points): its rows already as CSV
  /// lines, without the header, each as toCsv would write it; `rows` and `status` then stay empty.
  /// About a sixth of the memory of cells, and the same file. The lines are kept in pieces of
  /// about kCsvPiece bytes: one string grown by doubling would hold up to twice its length, and
  /// three times while it is copied to grow.
  std::vector<std::string> csv_rows = {};
  static constexpr std::size_t kCsvPiece = 64 * 1024;
  std::size_t csv_row_count = 0, csv_not_ok = 0;
  /// Of a table turned into CSV lines by keepAsCsv: the rows its report shows (reportRows' choice,
  /// made while they were cells) and their status, in table order.
  std::vector<std::vector<Cell>> excerpt_rows = {};
  std::vector<std::string> excerpt_status = {};

  void addRow(std::vector<Cell> cells, std::string row_status = "ok");
  /// A row kept as its CSV line (csv_rows).
  void addCsvRow(const std::vector<Cell>& cells, const std::string& row_status = "ok");
  /// Turns the rows into CSV lines (csv_rows), keeping those a report shows as the excerpt: the
  /// same files and report from a fraction of the memory (a pose table's long move names are no
  /// longer held in a cell per row). For a long table whose cells have been read; the rows are
  /// gone afterwards. A no-op on a table already kept as CSV lines.
  void keepAsCsv();
  /// Its rows, as cells or as CSV lines.
  std::size_t rowCount() const { return rows.size() + csv_row_count; }
  /// The index of the column named `column_name`. A name the table does not have is a bug in
  /// the code that asks, never a user's error: std::logic_error, which fails that scenario as an
  /// internal error and leaves the others of the run alone.
  std::size_t columnIndex(const std::string& column_name) const;
  /// Row `row`'s cell in the column named `column_name`.
  Cell& cell(std::size_t row, const std::string& column_name) { return rows.at(row).at(columnIndex(column_name)); }
  const Cell& cell(std::size_t row, const std::string& column_name) const {
    return rows.at(row).at(columnIndex(column_name));
  }
};

struct Plot {
  std::string name;    // file stem: <scenario>/<name>.png and <name>.svg
  std::string title;   // the plot's title (the script draws it: `set title` or a multiplot title)
  std::string data;    // whitespace-separated columns, one point per line, blank lines split blocks
  std::string script;  // gnuplot commands after terminal/output are set; the data file is 'DATA'
  int width = 1000, height = 700;  // pixels of the PNG (the SVG has the same size in points)
};

/// A text file a kind writes beside its tables (a table for another program to load).
struct TextFile {
  std::string name;  // file name in the scenario's folder, fixed by the kind
  std::string text;
};

/// One figure of a run against the requirement it is held to: the report's first table and the
/// run index's key figures.
struct KeyFigure {
  enum class Verdict {
    kMeets,          // the requirement holds
    kFails,          // it does not
    kUndeclared,     // a requirement could bound it, and the hexapod declares none
    kInformative,    // no requirement bounds such a figure (a sag, a count)
    kNotShown,       // a requirement bounds it, and the run could not show either way (no solve converged, a test inconclusive)
  };
  std::string what;      // "translation error of the x moves, with the payload (rigid commands)"
  std::string value;     // with its unit and where it is worst: "20.14 um (z 6 mm)"
  std::string required;  // "at most 17.2 um (paper section 5)"; kNoRequirement's text; "" when informative
  Verdict verdict = Verdict::kInformative;
  std::string detail;    // "3 of 6 moves fail"; may be empty
};
/// "meets", "fails", "no requirement declared", "-", "not shown".
const char* verdictText(KeyFigure::Verdict verdict);

struct ResultSet {
  std::vector<ResultTable> tables;
  std::vector<Plot> plots;
  std::vector<TextFile> files;
  std::string summary;  // one line for the end-of-run summary
  std::vector<KeyFigure> figures;  // the key figures against the requirements, worst first within a kind's order
  int solves = 0;         // static equilibria the scenario asked for
  int failed_solves = 0;  // of which did not converge (their outputs are empty, never numbers)
  /// The summary line, with "k of n solves did not converge" when some did not.
  std::string fullSummary() const;
  /// The verdict that opens the report: whether the key figures meet their requirements (how
  /// many fail, and the first that does), then fullSummary(). One or two sentences.
  std::string verdict() const;
  /// The table named `name`; std::logic_error (a bug of the asking code) when there is none.
  const ResultTable& table(const std::string& name) const;
};

std::string toCsv(const ResultTable& table);
/// The same CSV given to `sink` row by row (common/files.h), never as one string.
void writeCsv(const ResultTable& table, const std::function<void(std::string_view)>& sink);
/// A CSV cell: quoted when it holds a comma, a quote or a newline.
std::string csvText(const std::string& text);
/// A cell as reports show it: a text as it is, a number with `digits` decimals, "-" for one that
/// is not finite (an empty cell: a solve that did not converge).
std::string formattedCell(const Cell& cell, int digits);
/// Plain text with aligned columns, for a terminal.
std::string toText(const ResultTable& table);

/// Tables longer than this are summarised in reports (counts and their worst rows), whole in CSV.
inline constexpr std::size_t kReportRowLimit = 200;
/// The rows of `table` a report shows: all of them up to kReportRowLimit; of a longer table (or one
/// not in_report) at most kReportWorstRows: those whose status is not "ok", then the largest by
/// worst_by (or the first), in table order.
inline constexpr std::size_t kReportWorstRows = 20;
std::vector<std::size_t> reportRows(const ResultTable& table);
/// Whether the report shows `table` whole.
bool shownWhole(const ResultTable& table);

}  // namespace hexbench::sim
