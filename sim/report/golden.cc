// Tests: tests/sim/report/results_test.cc and the fuzzer tests/fuzz/compare_fuzzer.cc.
#include "sim/report/golden.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <cstring>
#include <tuple>

#include "common/config_error.h"
#include "common/files.h"
#include "common/text.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;

using Row = std::vector<std::string>;

bool parseNumber(const std::string& text, double& value);
bool isForeignNumber(const std::string& text);

// The rows of a CSV table as hexbench writes it: one header row, "\n" line ends, quotes for
// cells with commas, quotes or newlines, every row as wide as the header. Anything else is a
// problem in `file` (ConfigError), not a difference.
std::vector<Row> parseCsv(const std::string& text, const std::string& file) {
  const auto fail = [&](int line, const std::string& message) {
    throw ConfigError({{file, line, 1, "", "", message}});
  };
  if (text.empty()) fail(0, "is empty: a table has at least its header row");
  std::vector<Row> rows;
  Row row;
  std::string field;
  bool quoted = false;
  bool pending = false;  // the last line has something, if only an empty quoted cell
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    pending = c != '\n' || quoted;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\r') {
      fail(line, "has a carriage return (Windows line ends?); hexbench tables end their lines with \\n only");
    } else if (c == '\n') {
      row.push_back(field);
      rows.push_back(row);
      row.clear();
      field.clear();
      ++line;
    } else {
      field += c;
    }
  }
  if (quoted) fail(line, "ends inside a quoted cell");
  if (pending) {
    row.push_back(field);
    rows.push_back(row);
  }
  for (std::size_t r = 1; r < rows.size(); ++r) {
    if (rows[r].size() != rows[0].size())
      fail(int(r + 1), "row " + std::to_string(r) + " has " + std::to_string(rows[r].size()) +
                           " cells, the header has " + std::to_string(rows[0].size()));
    for (const std::string& cell : rows[r])
      if (isForeignNumber(cell))
        fail(int(r + 1), "cell '" + cell + "' is not a number as hexbench writes them (finite, decimal; a value that "
                         "failed is an empty cell)");
  }
  return rows;
}

// A number as hexbench writes one: an optional minus, decimal digits with an optional point,
// an optional exponent, and finite. Not "nan", "inf", "+1", "0x1p3" or "1e400".
bool parseNumber(const std::string& text, double& value) {
  std::size_t i = 0;
  const auto digits = [&] {
    const std::size_t start = i;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
    return i - start;
  };
  if (i < text.size() && text[i] == '-') ++i;
  std::size_t mantissa = digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (digits() == 0) return false;
  }
  if (i != text.size()) return false;
  value = std::strtod(text.c_str(), nullptr);
  return std::isfinite(value);
}

// A cell that reads as a number in C but is not one as hexbench writes them ("nan", "inf",
// "1e400", "+1", "0x1p3"): hexbench writes a value that failed as an empty cell.
bool isForeignNumber(const std::string& text) {
  if (text.empty()) return false;
  char* end = nullptr;
  std::strtod(text.c_str(), &end);
  double ignored = 0.0;
  return end == text.c_str() + text.size() && !parseNumber(text, ignored);
}

// Tables as large as hexbench writes them (a million-point workspace is 124 MB), and no more.
constexpr std::uintmax_t kMaxTableSize = std::uintmax_t(1) << 30;

// A table or tolerance file, or a ConfigError naming it.
std::string readTable(const fs::path& path) {
  std::string problem;
  const std::optional<std::string> text = readRegularFile(path.string(), kMaxTableSize, "a table", problem);
  if (!text) throw ConfigError({{path.string(), 0, 0, "", "", problem}});
  return *text;
}


// One line of a tolerance file.
struct ToleranceLine {
  std::string column;
  double abs = 0.0, rel = 0.0;
  std::string residual;  // as written; empty when not measured
  std::string source;    // empty in files of the first form (column,abs,rel)
  // The tolerance hexbench declared when it wrote the line (empty in older forms): a line whose
  // abs and rel differ from these was edited by a person.
  std::optional<std::pair<double, double>> declared;
};

const Row kToleranceHeader{"column", "abs", "rel", "residual", "source", "declared_abs", "declared_rel"};
const Row kFiveColumnHeader{"column", "abs", "rel", "residual", "source"};
const Row kOldToleranceHeader{"column", "abs", "rel"};

// The column a row's line `column[row]` is of: the longest of `columns` it starts with, followed
// by '[' and ending in ']'; empty when it is no row's line.
std::string rowLineColumn(const std::string& line, const Row& columns) {
  std::string best;
  if (line.size() < 3 || line.back() != ']') return best;
  for (const std::string& c : columns)
    if (line.size() > c.size() + 2 && line.compare(0, c.size(), c) == 0 && line[c.size()] == '[' && c.size() > best.size())
      best = c;
  return best;
}

// The lines of a tolerance file, checked against the reference's header `columns`. With
// `dropped`, a line for a column the table does not have is left out and its column named there
// (an update whose table lost the column), instead of being an error.
std::vector<ToleranceLine> parseTolerances(const std::string& text, const std::string& file, const Row& columns,
                                           std::vector<std::string>* dropped = nullptr) {
  const std::vector<Row> rows = parseCsv(text, file);
  if (rows[0] != kToleranceHeader && rows[0] != kFiveColumnHeader && rows[0] != kOldToleranceHeader)
    throw ConfigError({{file, 1, 1, "", "", "the header must be column,abs,rel,residual,source,declared_abs,declared_rel "
                                            "(or an older form: column,abs,rel,residual,source or column,abs,rel)"}});
  std::vector<ToleranceLine> lines;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    ToleranceLine t;
    t.column = rows[r][0];
    // Each tolerance a finite number at least 0: a negative, NaN or text tolerance would make
    // every comparison pass or fail for no reason.
    if (!parseNumber(rows[r][1], t.abs) || !parseNumber(rows[r][2], t.rel) || t.abs < 0.0 || t.rel < 0.0)
      throw ConfigError({{file, int(r + 1), 1, rows[r][0], rows[r][1] + "," + rows[r][2],
                          "tolerances must be finite numbers at least 0"}});
    if (rows[r].size() > 3) {
      double ignored = 0.0;
      t.residual = rows[r][3];
      if (!t.residual.empty() && (!parseNumber(t.residual, ignored) || ignored < 0.0))
        throw ConfigError({{file, int(r + 1), 4, rows[r][0], t.residual, "a residual is empty or a number at least 0"}});
      t.source = rows[r][4];
    }
    if (rows[r].size() > 5) {
      double abs = 0.0, rel = 0.0;
      if (!parseNumber(rows[r][5], abs) || !parseNumber(rows[r][6], rel))
        throw ConfigError({{file, int(r + 1), 6, rows[r][0], rows[r][5] + "," + rows[r][6],
                            "declared_abs and declared_rel are the numbers hexbench wrote; restore them (edit abs and rel)"}});
      t.declared = std::make_pair(abs, rel);
    }
    // A second line for a column would loosen (or tighten) the first without saying so, and a
    // line for a column the table does not have checks nothing.
    for (const ToleranceLine& earlier : lines)
      if (earlier.column == t.column)
        throw ConfigError({{file, int(r + 1), 1, rows[r][0], "", "a second tolerance for this column"}});
    // A column's line, or a row's, `column[row]`: the longest column name followed by '[' (names
    // of columns and rows may hold brackets of their own: geometry.joints.base_mm[1][x]).
    const bool is_column = std::find(columns.begin(), columns.end(), t.column) != columns.end();
    const bool row_line = !is_column && !rowLineColumn(t.column, columns).empty();
    if (!is_column && !row_line) {
      if (dropped == nullptr) throw ConfigError({{file, int(r + 1), 1, rows[r][0], "", "the reference table has no such column"}});
      dropped->push_back(t.column);
      continue;
    }
    lines.push_back(std::move(t));
  }
  return lines;
}

}  // namespace

std::vector<std::string> compareTable(const std::string& result_csv, const std::string& golden_csv,
                                      const std::optional<std::string>& tolerances_csv, const std::string& label,
                                      const std::string& tolerances_label, TableComparison* summary) {
  std::vector<std::string> differences;
  const std::vector<Row> result = parseCsv(result_csv, label), golden = parseCsv(golden_csv, label + " (reference)");
  std::map<std::string, std::pair<double, double>> tolerance;
  if (tolerances_csv) {
    const std::string file = tolerances_label.empty() ? label + " (tolerances)" : tolerances_label;
    for (const ToleranceLine& t : parseTolerances(*tolerances_csv, file, golden[0])) tolerance[t.column] = {t.abs, t.rel};
  }
  if (summary != nullptr) *summary = TableComparison{label, "", {}};
  const auto fail = [&](const std::string& why) {
    differences.push_back(label + ": " + why);
    if (summary != nullptr) summary->problem = why;
    return differences;
  };
  if (result[0] != golden[0]) return fail("the columns differ from the reference");
  if (result.size() != golden.size())
    return fail(std::to_string(result.size() - 1) + " rows, the reference has " + std::to_string(golden.size() - 1));
  const Row& header = golden[0];
  std::vector<ColumnComparison> columns(header.size());
  const auto comparisonOf = [&](ColumnComparison& column, const std::string& name) {
    column.column = name;
    const auto tol = tolerance.find(name);
    column.has_tolerance = tol != tolerance.end();
    if (column.has_tolerance) std::tie(column.abs_tolerance, column.rel_tolerance) = tol->second;
  };
  for (std::size_t c = 0; c < header.size(); ++c) comparisonOf(columns[c], header[c]);
  // The cells of a row that has a line of its own (`column[row]`, the row named by its first
  // cell) are compared, and summed up, under that line.
  std::map<std::string, ColumnComparison> row_lines;
  for (std::size_t r = 1; r < golden.size(); ++r) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string row_line = header[c] + "[" + golden[r][0] + "]";
      const bool own_line = tolerance.count(row_line) > 0;
      if (own_line && row_lines.count(row_line) == 0) comparisonOf(row_lines[row_line], row_line);
      ColumnComparison& column = own_line ? row_lines[row_line] : columns[c];
      const std::string& got = result[r][c];
      const std::string& want = golden[r][c];
      ++column.cells;
      double a = 0.0, b = 0.0;
      bool same = got == want;
      std::string allowed;
      if (parseNumber(got, a) && parseNumber(want, b)) {
        const double difference = std::abs(a - b);
        column.max_abs = std::max(column.max_abs, difference);
        if (b != 0.0) column.max_rel = std::max(column.max_rel, difference / std::abs(b));
        if (!same && column.has_tolerance) {
          const double limit = column.abs_tolerance + column.rel_tolerance * std::abs(b);
          same = difference <= limit;
          column.max_fraction = std::max(column.max_fraction, limit > 0.0 ? difference / limit : 1e300);
          allowed = " (difference " + formatNumber(a - b, 3) + ", tolerance " + formatNumber(limit, 3) + ")";
        }
      }
      if (!same) {
        ++column.beyond;
        differences.push_back(label + " row " + std::to_string(r) + " column " + header[c] + ": " + got +
                              ", reference " + want + allowed);
      }
    }
  }
  for (auto& [name, line] : row_lines) columns.push_back(std::move(line));
  if (summary != nullptr) summary->columns = std::move(columns);
  return differences;
}

namespace {

// The tables under `root` (relative paths: <scenario>/<table>.csv), tolerance files left out.
// A symbolic link anywhere under it is refused: compare neither follows one (a reference may
// live elsewhere only as a copy) nor skips one (its tables would go unreported). Folders whose
// names start with '.' (staging folders) are skipped, and so is `skip` (the references inside
// the results folder).
std::set<fs::path> tablesUnder(const std::string& root, const fs::path& skip, bool references) {
  std::set<fs::path> tables;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(root, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    const fs::directory_entry& entry = *it;
    std::error_code entry_error;
    const std::string name = entry.path().filename().string();
    if (entry.is_symlink(entry_error))
      throw ConfigError({{entry.path().string(), 0, 0, "", "",
                          std::string("is a symbolic link: compare reads ") + (references ? "references" : "results") +
                              " only where they are, and neither follows nor skips a link; put a copy there"}});
    const bool named_like_a_table = entry.path().extension() == ".csv" && name.find(".tolerances.") == std::string::npos;
    if (entry.is_directory(entry_error) && !named_like_a_table) {
      if (name.rfind('.', 0) == 0 || (!skip.empty() && fs::weakly_canonical(entry.path(), entry_error) == skip))
        it.disable_recursion_pending();
      continue;
    }
    if (!named_like_a_table) continue;
    if (!entry.is_regular_file(entry_error))
      throw ConfigError({{entry.path().string(), 0, 0, "", "", "is named like a table but is not a file"}});
    tables.insert(fs::relative(entry.path(), root, entry_error));
  }
  if (error) throw ConfigError({{root, 0, 0, "", "", "cannot read the folder: " + error.message()}});
  return tables;
}

}  // namespace

std::vector<std::string> compareWithGolden(const std::string& results_dir, const std::string& golden_dir,
                                           std::vector<std::string>* notes, std::vector<TableComparison>* summary,
                                           bool present_only) {
  std::vector<ConfigProblem> problems;
  for (const std::string& d : {results_dir, golden_dir})
    if (!fs::is_directory(d)) problems.push_back({d, 0, 0, "", "", "no such folder"});
  if (!problems.empty()) throw ConfigError(problems);
  std::vector<std::string> differences;
  std::error_code error;
  const std::set<fs::path> references = tablesUnder(golden_dir, {}, true);
  // The references themselves (results/golden inside results/) are not result tables.
  const std::set<fs::path> results = tablesUnder(results_dir, fs::weakly_canonical(golden_dir, error), false);
  if (references.empty()) differences.push_back(golden_dir + ": holds no reference tables");
  std::set<std::string> skipped;  // scenarios not in the results folder (present_only)
  std::size_t compared = 0;
  for (const fs::path& relative : references) {
    const fs::path g = fs::path(golden_dir) / relative;
    const fs::path r = fs::path(results_dir) / relative;
    std::error_code status_error;
    const fs::path scenario = fs::path(results_dir) / *relative.begin();
    if (present_only && !fs::is_directory(fs::symlink_status(scenario, status_error))) {
      skipped.insert(relative.begin()->string());
      continue;
    }
    ++compared;
    if (results.count(relative) == 0) {
      differences.push_back(relative.string() + ": missing from " + results_dir);
      if (summary != nullptr) summary->push_back({relative.string(), "missing from " + results_dir, {}});
      continue;
    }
    fs::path tolerances = g;
    tolerances.replace_extension(".tolerances.csv");
    std::optional<std::string> tolerance_text;
    if (fs::is_symlink(fs::symlink_status(tolerances, status_error)))
      throw ConfigError({{tolerances.string(), 0, 0, "", "", "is a symbolic link: compare reads references only where they are"}});
    if (fs::exists(fs::symlink_status(tolerances, status_error))) tolerance_text = readTable(tolerances);
    else if (notes != nullptr) notes->push_back(relative.string() + ": no tolerance file, compared exactly");
    TableComparison table;
    const std::vector<std::string> d =
        compareTable(readTable(r), readTable(g), tolerance_text, relative.string(), tolerances.string(), &table);
    differences.insert(differences.end(), d.begin(), d.end());
    if (summary != nullptr) summary->push_back(std::move(table));
  }
  if (present_only && compared == 0 && !references.empty())
    differences.push_back(results_dir + ": holds no scenario that " + golden_dir + " has references for");
  if (notes != nullptr && !skipped.empty())
    notes->push_back(std::to_string(skipped.size()) + " scenarios of " + golden_dir + " not in " + results_dir +
                     ", not compared (--present)");
  // A result table without a reference would never be checked: every one of them is either
  // compared above or said here.
  for (const fs::path& relative : results)
    if (references.count(relative) == 0)
      differences.push_back(relative.string() + ": no reference in " + golden_dir +
                            " (new table? `hexbench run ... --update-golden` writes one)");
  return differences;
}

std::string comparisonSummary(const std::vector<TableComparison>& summary) {
  std::string out;
  for (const TableComparison& t : summary) {
    if (!t.problem.empty()) {
      out += t.table + ": " + t.problem + "\n";
      continue;
    }
    int identical = 0;
    std::string lines;
    for (const ColumnComparison& c : t.columns) {
      if (c.max_abs == 0.0 && c.beyond == 0) {
        ++identical;
        continue;
      }
      const std::string tolerance = c.has_tolerance ? "abs " + formatNumber(c.abs_tolerance, 3) + " + rel " +
                                                          formatNumber(c.rel_tolerance, 3)
                                                    : "exact";
      char line[400];
      std::snprintf(line, sizeof line, "  %-28s max abs %-10s max rel %-10s tolerance %-22s %s\n", c.column.c_str(),
                    formatNumber(c.max_abs, 3).c_str(), formatNumber(c.max_rel, 3).c_str(), tolerance.c_str(),
                    c.beyond > 0 ? (std::to_string(c.beyond) + " of " + std::to_string(c.cells) + " cells beyond").c_str()
                    : c.has_tolerance ? (formatNumber(100.0 * c.max_fraction, 2) + " % of it").c_str()
                                      : "");
      lines += line;
    }
    out += t.table + ": " + (lines.empty() ? "identical" : "") +
           (lines.empty() ? "" : std::to_string(identical) + " of " + std::to_string(t.columns.size()) +
                                     " columns identical; the others:") +
           "\n" + lines;
  }
  return out;
}

std::string comparisonLines(const std::vector<TableComparison>& summary) {
  std::string out;
  std::size_t within = 0, identical = 0;
  for (const TableComparison& t : summary) {
    if (!t.problem.empty()) {
      out += t.table + ": " + t.problem + "\n";
      continue;
    }
    std::vector<const ColumnComparison*> beyond;
    bool same = true;
    for (const ColumnComparison& c : t.columns) {
      if (c.beyond > 0) beyond.push_back(&c);
      if (c.max_abs != 0.0 || c.beyond > 0) same = false;
    }
    if (beyond.empty()) {
      ++within;
      identical += same ? 1 : 0;
      continue;
    }
    // The worst column: a text or exact column that differs first, else the largest multiple of its tolerance.
    const auto worse = [](const ColumnComparison* a, const ColumnComparison* b) {
      const double fa = a->has_tolerance ? a->max_fraction : 1e300, fb = b->has_tolerance ? b->max_fraction : 1e300;
      return fa > fb;
    };
    std::sort(beyond.begin(), beyond.end(), worse);
    const ColumnComparison& w = *beyond.front();
    std::string names;
    for (std::size_t k = 0; k < beyond.size() && k < 4; ++k) names += (k > 0 ? ", " : "") + beyond[k]->column;
    if (beyond.size() > 4) names += ", ...";
    std::string largest = "largest " + w.column + ": ";
    if (!w.has_tolerance) largest += w.max_abs > 0.0 ? "differs by " + formatNumber(w.max_abs, 3) + ", compared exactly"
                                                     : "a text differs";
    else
      largest += "up to " + formatNumber(w.max_fraction, 3) + " times its tolerance (abs " + formatNumber(w.abs_tolerance, 3) +
                 (w.rel_tolerance > 0.0 ? " + rel " + formatNumber(w.rel_tolerance, 3) : "") + "), largest difference " +
                 formatNumber(w.max_abs, 3);
    out += t.table + ": " + std::to_string(beyond.size()) + " of " + std::to_string(t.columns.size()) +
           " columns beyond tolerance (" + names + "); " + largest + "\n";
  }
  if (within > 0)
    out += std::to_string(within) + " table" + (within == 1 ? "" : "s") + " within tolerance (" + std::to_string(identical) +
           " of them identical)\n";
  return out;
}

namespace {

bool ownedByHexbench(const ToleranceLine& t) { return t.source == "kind" || t.source.rfind("scenario ", 0) == 0; }

// A line of the tolerance file: the tolerance in force, and the one hexbench declared for the
// column (equal to it unless a person set the line).
std::string toleranceLine(const std::string& column, double abs, double rel, const std::string& residual,
                          const std::string& source, double declared_abs, double declared_rel) {
  char numbers[80], declared[80];
  std::snprintf(numbers, sizeof numbers, "%.6g,%.6g", abs, rel);
  std::snprintf(declared, sizeof declared, "%.6g,%.6g", declared_abs, declared_rel);
  return csvText(column) + "," + numbers + "," + residual + "," + csvText(source) + "," + declared + "\n";
}

// A number as the tolerance file writes it, read back (six significant digits).
double asWritten(double value) { return std::stod(formatNumber(value, 6)); }

// The residual of a column as the tolerance file writes it.
std::string residualText(const std::vector<ColumnComparison>& residuals, const std::string& column) {
  for (const ColumnComparison& c : residuals)
    if (c.column == column) return formatNumber(c.max_abs, 3);
  return "";
}

}  // namespace

namespace {

// A tolerance the table declares: a column's, or a row's of a column (`column[row]`).
struct DeclaredLine {
  std::string name;
  double abs = 0.0, rel = 0.0;
  std::string source;
  std::string of_column;  // a row's line: its column's name; empty for a column's line
  bool has_row_lines = false;  // a column's line whose rows have lines of their own
};

std::vector<DeclaredLine> declaredLines(const ResultTable& table) {
  std::vector<DeclaredLine> lines;
  for (const Column& c : table.columns) {
    const std::string source = c.tolerance_source.empty() ? "kind" : c.tolerance_source;
    lines.push_back({c.name, c.abs_tolerance, c.rel_tolerance, source, "", !c.row_tolerances.empty()});
    for (const RowTolerance& row : c.row_tolerances)
      lines.push_back({c.name + "[" + row.row + "]", row.abs, row.rel, source, c.name, false});
  }
  return lines;
}

}  // namespace

std::string tolerancesCsv(const ResultTable& table, const std::vector<ColumnComparison>& residuals) {
  std::string out = "column,abs,rel,residual,source,declared_abs,declared_rel\n";
  for (const DeclaredLine& c : declaredLines(table)) {
    if (c.abs == 0.0 && c.rel == 0.0) continue;
    out += toleranceLine(c.name, c.abs, c.rel, residualText(residuals, c.name), c.source, c.abs, c.rel);
  }
  return out;
}

namespace {

// The tolerance file a table gets at an update: the declared tolerances (tolerancesCsv), except
// where `old` (the file there before) has a line a person set, which stays. A line is a person's
// when its source is not hexbench's (`kind`, `scenario ...`), or when its abs and rel differ from
// the declared numbers hexbench wrote beside them (edited by hand); in files of the first form,
// which have neither, when its numbers differ from today's declaration. `changes` receives a
// line for each tolerance kept, set, changed or dropped. A malformed old file is a ConfigError
// naming its line: nothing a person wrote is thrown away.
std::string mergedTolerances(const ResultTable& table, const std::vector<ColumnComparison>& residuals,
                             const std::optional<std::string>& old, const std::string& label,
                             std::vector<std::string>& changes) {
  std::vector<ToleranceLine> previous;
  if (old) {
    Row header;
    for (const Column& c : table.columns) header.push_back(c.name);
    header.push_back("status");
    std::vector<std::string> dropped;
    previous = parseTolerances(*old, label, header, &dropped);
    for (const std::string& column : dropped)
      changes.push_back("  tolerances: dropped the line for " + column + ", a column the table no longer has");
  }
  std::string out = "column,abs,rel,residual,source,declared_abs,declared_rel\n";
  std::set<std::string> personal_columns;  // a column a person set: its rows take the column's line
  std::set<std::string> written;
  for (const DeclaredLine& c : declaredLines(table)) {
    if (!c.of_column.empty() && personal_columns.count(c.of_column) > 0) continue;
    written.insert(c.name);
    const std::string residual = residualText(residuals, c.name);
    const std::string& source = c.source;
    const bool declared = c.abs != 0.0 || c.rel != 0.0;
    const auto was = std::find_if(previous.begin(), previous.end(), [&](const ToleranceLine& t) { return t.column == c.name; });
    const bool same_as_declared = was != previous.end() && was->abs == asWritten(c.abs) &&
                                  was->rel == asWritten(c.rel);
    bool personal = false;
    if (was != previous.end()) {
      if (!was->source.empty() && !ownedByHexbench(*was)) personal = true;  // a source of a person's
      else if (was->declared) personal = was->abs != was->declared->first || was->rel != was->declared->second;
      else if (was->source.empty()) personal = !same_as_declared;  // the first form: no way to tell but the numbers
    }
    if (personal) {
      changes.push_back("  tolerances: kept " + c.name + " abs " + formatNumber(was->abs) + " rel " + formatNumber(was->rel) +
                        " (set by " + (was->source.empty() || ownedByHexbench(*was) ? "hand" : was->source) +
                        (declared ? "; declared: abs " + formatNumber(c.abs) + " rel " + formatNumber(c.rel) +
                                        " from " + source
                                  : "") +
                        "; delete the line to take the declared one)");
      out += toleranceLine(c.name, was->abs, was->rel, residual,
                           was->source.empty() || ownedByHexbench(*was) ? "by hand" : was->source, c.abs,
                           c.rel);
      if (c.of_column.empty()) personal_columns.insert(c.name);
      continue;
    }
    if (!declared) {
      if (was != previous.end())
        changes.push_back("  tolerances: " + c.name +
                          (c.has_row_lines ? " is now compared by a tolerance per row (lines " + c.name + "[row])"
                                           : " is now compared exactly (no tolerance declared)"));
      continue;
    }
    if (old && was == previous.end())
      changes.push_back("  tolerances: " + c.name + " abs " + formatNumber(c.abs) + " rel " +
                        formatNumber(c.rel) + " (" + source + ")");
    else if (old && (!same_as_declared || (!was->source.empty() && was->source != source)))
      changes.push_back("  tolerances: " + c.name + " abs " + formatNumber(was->abs) + " rel " + formatNumber(was->rel) +
                        " -> abs " + formatNumber(c.abs) + " rel " + formatNumber(c.rel) + " (" + source + ")");
    out += toleranceLine(c.name, c.abs, c.rel, residual, source, c.abs, c.rel);
  }
  // The old lines nothing declares any more (a row the table no longer has): a person's stays,
  // hexbench's goes, and either is said.
  for (const ToleranceLine& t : previous) {
    if (written.count(t.column) > 0) continue;
    bool declared_column = false;
    for (const Column& c : table.columns) declared_column = declared_column || c.name == t.column;
    if (declared_column) continue;  // a column's line, dealt with above
    if (!t.source.empty() && !ownedByHexbench(t)) {
      changes.push_back("  tolerances: kept " + t.column + " abs " + formatNumber(t.abs) + " rel " + formatNumber(t.rel) +
                        " (set by " + t.source + ")");
      out += toleranceLine(t.column, t.abs, t.rel, residualText(residuals, t.column), t.source,
                           t.declared ? t.declared->first : t.abs, t.declared ? t.declared->second : t.rel);
    } else {
      changes.push_back("  tolerances: dropped the line for " + t.column + ", which the table no longer declares");
    }
  }
  return out;
}

// What the second, tighter solve says about the tolerances: a tolerance within ten times the
// residual, a column compared exactly that the second solve moves.
void reportResiduals(const std::vector<ColumnComparison>& residuals, const std::string& label,
                     std::vector<std::string>& changes) {
  for (const ColumnComparison& c : residuals) {
    if (c.has_tolerance && c.max_fraction > 0.1)
      changes.push_back("  residual: " + c.column + " moves by " + formatNumber(c.max_abs, 3) + " in a tighter solve, " +
                        formatNumber(100.0 * c.max_fraction, 3) + " % of its tolerance (less than ten times the residual)");
    else if (!c.has_tolerance && c.beyond > 0)
      changes.push_back("  residual: " + c.column + " is compared exactly but a tighter solve changes " +
                        std::to_string(c.beyond) + " of its " + std::to_string(c.cells) + " cells" +
                        (c.max_abs > 0.0 ? " (by up to " + formatNumber(c.max_abs, 3) + ")" : ""));
  }
  (void)label;
}

}  // namespace

namespace {

constexpr const char* kGoldenMarkerHeader = "golden references written by hexbench: scenario ";

// The files of <golden>/<scenario> that hexbench wrote, which an update may replace: those its
// marker lists, or, in a folder from before there were markers, each table whose tolerance file
// beside it is in hexbench's form (the header it writes) and that tolerance file. Throws
// ConfigError, before anything is written, when the folder is not hexbench's (a link, a file,
// a marker that is not one or names another scenario) or a file `tables` would replace is not.
std::vector<std::string> ownedGoldenFiles(const fs::path& folder, const std::string& scenario,
                                          const std::vector<ResultTable>& tables, bool record) {
  const auto refuse = [](const fs::path& where, const std::string& why) {
    throw ConfigError({{where.string(), 0, 0, "", "", why + "; the golden references were not updated"}});
  };
  std::error_code error;
  const fs::file_status status = fs::symlink_status(folder, error);
  if (!fs::exists(status)) return {};
  if (!fs::is_directory(status))
    refuse(folder, fs::is_symlink(status) ? "is a symbolic link, not a folder of references hexbench wrote"
                                          : "is not a folder, so not references hexbench wrote");
  std::vector<std::string> listed;
  const fs::path marker = folder / kGoldenMarker;
  const fs::file_status marker_status = fs::symlink_status(marker, error);
  const bool has_marker = fs::exists(marker_status);
  if (has_marker) {
    if (!fs::is_regular_file(marker_status)) refuse(marker, "is not a marker hexbench wrote (not a regular file)");
    std::istringstream lines(readFile(marker.string()).value_or(""));
    std::string first;
    if (!std::getline(lines, first) || first.rfind(kGoldenMarkerHeader, 0) != 0)
      refuse(marker, "is not a marker hexbench wrote");
    if (first.substr(std::strlen(kGoldenMarkerHeader)) != scenario)
      refuse(marker, "marks the references of scenario " + first.substr(std::strlen(kGoldenMarkerHeader)) + ", not of " + scenario);
    for (std::string line; std::getline(lines, line);)
      if (!line.empty()) listed.push_back(line);
  }
  const auto isListed = [&](const std::string& name) { return std::find(listed.begin(), listed.end(), name) != listed.end(); };
  // A tolerance file as hexbench writes it: one of the headers parseTolerances reads, as its line.
  const auto hexbenchTolerances = [&](const fs::path& path) {
    if (!fs::is_regular_file(fs::symlink_status(path, error))) return false;
    const std::string text = readFile(path.string()).value_or("");
    const std::size_t end = text.find('\n');
    if (end == std::string::npos) return false;
    const std::string first = text.substr(0, end);
    const auto line = [](const Row& header) {
      std::string joined;
      for (const std::string& cell : header) joined += (joined.empty() ? "" : ",") + cell;
      return joined;
    };
    return first == line(kToleranceHeader) || first == line(kFiveColumnHeader) || first == line(kOldToleranceHeader);
  };
  for (const ResultTable& t : tables) {
    const std::string csv = t.name + ".csv", tolerances = t.name + ".tolerances.csv";
    const bool legacy = !has_marker && fs::is_regular_file(fs::symlink_status(folder / csv, error)) &&
                        hexbenchTolerances(folder / tolerances);
    for (const std::string& name : {csv, tolerances}) {
      const fs::file_status file = fs::symlink_status(folder / name, error);
      if (!fs::exists(file)) continue;
      if (!fs::is_regular_file(file) || !(isListed(name) || legacy))
        refuse(folder / name, "refusing to replace it: hexbench did not write it (" +
                                  std::string(has_marker ? "not listed in " : "no ") + kGoldenMarker +
                                  (has_marker ? "" : std::string(", and no tolerance file of hexbench's beside the table")) +
                                  "); move it away or name another --golden folder");
      if (legacy && !isListed(name)) listed.push_back(name);
    }
  }
  // The record: only one the marker lists is replaced.
  const fs::file_status kept = fs::symlink_status(folder / kGoldenRecord, error);
  if (record && fs::exists(kept) && (!fs::is_regular_file(kept) || !isListed(kGoldenRecord)))
    refuse(folder / kGoldenRecord, std::string("refusing to replace it: hexbench did not write it (not listed in ") + kGoldenMarker +
                                       "); move it away or name another --golden folder");
  return listed;
}

}  // namespace

std::vector<std::string> updateGolden(const std::string& golden_dir, const std::string& scenario,
                                      const std::vector<ResultTable>& tables, const std::vector<ResultTable>* resolved,
                                      const std::string* record) {
  std::vector<std::string> changes;
  const fs::path folder = fs::path(golden_dir) / scenario;
  // Everything is checked before anything is written: the folder and each file this update
  // would replace must be hexbench's.
  std::vector<std::string> listed = ownedGoldenFiles(folder, scenario, tables, record != nullptr);
  fs::create_directories(folder);
  std::vector<std::string> writes;
  for (const ResultTable& t : tables) writes.insert(writes.end(), {t.name + ".csv", t.name + ".tolerances.csv"});
  if (record != nullptr) writes.push_back(kGoldenRecord);
  for (const std::string& name : writes)
    if (std::find(listed.begin(), listed.end(), name) == listed.end()) listed.push_back(name);
  std::string marker = kGoldenMarkerHeader + scenario + "\n";
  for (const std::string& name : listed) marker += name + "\n";
  // The marker first, with every file this update writes: a run killed halfway leaves only
  // files the marker lists.
  writeFileAtomically((folder / kGoldenMarker).string(), marker);
  for (const ResultTable& t : tables) {
    const fs::path csv = folder / (t.name + ".csv"), tolerance_file = folder / (t.name + ".tolerances.csv");
    const std::string label = (fs::path(scenario) / (t.name + ".csv")).string();
    const std::string fresh = toCsv(t), declared = tolerancesCsv(t);
    std::vector<std::string> notes;
    // The residual: this table against the same table of the tighter solve, within the declared
    // tolerances.
    std::vector<ColumnComparison> residuals;
    if (resolved != nullptr) {
      const auto twin = std::find_if(resolved->begin(), resolved->end(), [&](const ResultTable& r) { return r.name == t.name; });
      TableComparison comparison;
      if (twin != resolved->end()) compareTable(toCsv(*twin), fresh, declared, label, "", &comparison);
      if (twin == resolved->end() || !comparison.problem.empty())
        notes.push_back("  residual: not measured, the tighter solve's table " +
                        (twin == resolved->end() ? std::string("is missing") : "differs in shape: " + comparison.problem));
      residuals = comparison.columns;
      reportResiduals(residuals, label, notes);
    }
    std::error_code error;
    const std::optional<std::string> old_tolerances =
        fs::exists(fs::symlink_status(tolerance_file, error)) ? std::optional<std::string>(readTable(tolerance_file)) : std::nullopt;
    const std::string tolerances = mergedTolerances(t, residuals, old_tolerances, tolerance_file.string(), notes);
    if (!fs::exists(csv)) {
      changes.push_back(label + ": new reference (" + std::to_string(t.rowCount()) + " rows)");
    } else {
      const std::string old = readTable(csv);
      const auto header = [](const std::string& text) { return text.substr(0, text.find('\n')); };
      if (old == fresh) {
        changes.push_back(label + ": unchanged");
      } else if (header(old) != header(fresh)) {
        // New or removed columns: the cells cannot be set against each other.
        changes.push_back(label + ": the columns changed, from " + header(old) + " to " + header(fresh));
      } else {
        const std::vector<std::string> beyond = compareTable(fresh, old, tolerances, label);
        const std::size_t changed = compareTable(fresh, old, std::nullopt, label).size();
        changes.push_back(label + ": " + std::to_string(beyond.size()) + " cells changed beyond tolerance, " +
                          std::to_string(changed - std::min(changed, beyond.size())) + " within it");
        for (std::size_t k = 0; k < beyond.size() && k < 20; ++k) changes.push_back("  " + beyond[k]);
        if (beyond.size() > 20) changes.push_back("  ... and " + std::to_string(beyond.size() - 20) + " more");
      }
    }
    changes.insert(changes.end(), notes.begin(), notes.end());
    writeFileAtomically(csv.string(), fresh);
    writeFileAtomically(tolerance_file.string(), tolerances);
  }
  if (record != nullptr) {
    const fs::path kept = folder / kGoldenRecord;
    std::error_code error;
    const bool had = fs::exists(fs::symlink_status(kept, error));
    changes.push_back((fs::path(scenario) / kGoldenRecord).string() + ": " +
                      (had ? "the inputs and build these references were made from, replaced"
                           : "new: the inputs and build these references were made from"));
    writeFileAtomically(kept.string(), *record);
  }
  return changes;
}

}  // namespace hexbench::sim
