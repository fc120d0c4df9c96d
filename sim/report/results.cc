#include "sim/report/results.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <cstdio>
#include <iterator>
#include <stdexcept>

namespace hexbench::sim {
namespace {

std::string csvNumber(double value) {
  if (!std::isfinite(value)) return "";
  if (value == 0.0) return "0";  // no "-0"
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.12g", value);
  return buffer;
}

}  // namespace

std::string csvText(const std::string& original) {
  // A text that a spreadsheet would take for a formula (=, +, - or @ first, or a tab or carriage
  // return, which some strip before looking) gets a leading apostrophe, the spreadsheets' own
  // mark of a text cell: a name from a file can never run as a formula. A lone "-" is no formula.
  const bool formula = !original.empty() && (std::string("\t\r").find(original[0]) != std::string::npos ||
                                             (original.size() > 1 && std::string("=+-@").find(original[0]) != std::string::npos));
  const std::string text = formula ? "'" + original : original;
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

namespace {

void appendCsvLine(std::string& out, const std::vector<Cell>& cells, const std::string& status) {
  for (const Cell& cell : cells) out += (cell.is_text ? csvText(cell.text) : csvNumber(cell.number)) + ",";
  out += csvText(status) + "\n";
}

// Appends a line to the last piece, or to a new one where it would not fit: no piece ever grows.
void appendCsvPiece(std::vector<std::string>& pieces, const std::vector<Cell>& cells, const std::string& status) {
  std::string line;
  appendCsvLine(line, cells, status);
  if (pieces.empty() || pieces.back().size() + line.size() > pieces.back().capacity()) {
    pieces.emplace_back();
    pieces.back().reserve(std::max(ResultTable::kCsvPiece, line.size()));
  }
  pieces.back() += line;
}

}  // namespace

void ResultTable::addCsvRow(const std::vector<Cell>& cells, const std::string& row_status) {
  appendCsvPiece(csv_rows, cells, row_status);
  ++csv_row_count;
  if (row_status != "ok") ++csv_not_ok;
}

void ResultTable::keepAsCsv() {
  if (rows.empty()) return;
  const std::vector<std::size_t> shown = reportRows(*this);
  // Each row's cells are freed once its line is written, so that the cells and their lines are
  // never all held at once. The rows come before any lines already kept, as writeCsv has them.
  std::vector<std::string> lines;
  std::size_t next = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (next < shown.size() && shown[next] == r) {
      excerpt_rows.push_back(rows[r]);
      excerpt_status.push_back(status[r]);
      ++next;
    }
    appendCsvPiece(lines, rows[r], status[r]);
    if (status[r] != "ok") ++csv_not_ok;
    std::vector<Cell>().swap(rows[r]);
  }
  csv_row_count += rows.size();
  lines.insert(lines.end(), std::make_move_iterator(csv_rows.begin()), std::make_move_iterator(csv_rows.end()));
  csv_rows.swap(lines);
  std::vector<std::vector<Cell>>().swap(rows);
  std::vector<std::string>().swap(status);
}

void ResultTable::addRow(std::vector<Cell> cells, std::string row_status) {
  rows.push_back(std::move(cells));
  status.push_back(std::move(row_status));
}

std::size_t ResultTable::columnIndex(const std::string& column_name) const {
  for (std::size_t c = 0; c < columns.size(); ++c)
    if (columns[c].name == column_name) return c;
  throw std::logic_error("table " + name + " has no column " + column_name);
}

const ResultTable& ResultSet::table(const std::string& name) const {
  for (const ResultTable& t : tables)
    if (t.name == name) return t;
  throw std::logic_error("the results have no table " + name);
}

std::string ResultSet::fullSummary() const {
  if (failed_solves == 0) return summary;
  return std::to_string(failed_solves) + " of " + std::to_string(solves) + " solves did not converge; " + summary;
}

void writeCsv(const ResultTable& table, const std::function<void(std::string_view)>& sink) {
  std::string line;
  for (const Column& c : table.columns) line += c.name + ",";
  line += "status\n";
  sink(line);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    line.clear();
    appendCsvLine(line, table.rows[r], table.status[r]);
    sink(line);
  }
  for (const std::string& piece : table.csv_rows) sink(piece);
}

std::string toCsv(const ResultTable& table) {
  std::string out;
  writeCsv(table, [&](std::string_view piece) { out.append(piece.data(), piece.size()); });
  return out;
}

std::string formattedCell(const Cell& cell, int digits) {
  if (cell.is_text) return cell.text;
  if (!std::isfinite(cell.number)) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, cell.number);
  return buffer;
}

std::string toText(const ResultTable& table) {
  std::vector<std::vector<std::string>> grid;
  std::vector<std::string> header;
  for (const Column& c : table.columns) header.push_back(c.name);
  header.push_back("status");
  grid.push_back(header);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<std::string> line;
    for (std::size_t k = 0; k < table.rows[r].size(); ++k) line.push_back(formattedCell(table.rows[r][k], table.columns[k].digits));
    line.push_back(table.status[r]);
    grid.push_back(line);
  }
  std::vector<std::size_t> width(header.size(), 0);
  for (const auto& line : grid)
    for (std::size_t k = 0; k < line.size(); ++k) width[k] = std::max(width[k], line[k].size());
  std::string out;
  for (const auto& line : grid) {
    for (std::size_t k = 0; k < line.size(); ++k) {
      const bool last = k + 1 == line.size();
      out += last ? line[k] : std::string(width[k] - line[k].size(), ' ') + line[k] + "  ";
    }
    out += "\n";
  }
  return out;
}

const char* verdictText(KeyFigure::Verdict verdict) {
  switch (verdict) {
    case KeyFigure::Verdict::kMeets: return "meets";
    case KeyFigure::Verdict::kFails: return "fails";
    case KeyFigure::Verdict::kUndeclared: return "no requirement declared";
    case KeyFigure::Verdict::kNotShown: return "not shown";
    case KeyFigure::Verdict::kInformative: break;
  }
  return "-";
}

std::string ResultSet::verdict() const {
  std::size_t checked = 0, failed = 0;
  const KeyFigure* first_failure = nullptr;
  for (const KeyFigure& f : figures) {
    if (f.verdict != KeyFigure::Verdict::kMeets && f.verdict != KeyFigure::Verdict::kFails) continue;
    ++checked;
    if (f.verdict == KeyFigure::Verdict::kFails) {
      ++failed;
      if (first_failure == nullptr) first_failure = &f;
    }
  }
  const auto count = [&](KeyFigure::Verdict v) {
    return std::size_t(std::count_if(figures.begin(), figures.end(), [&](const KeyFigure& f) { return f.verdict == v; }));
  };
  const std::size_t not_shown = count(KeyFigure::Verdict::kNotShown);
  std::string first;
  if (checked == 0 && not_shown == 0) {
    first = count(KeyFigure::Verdict::kUndeclared) > 0 ? "No requirement checked: the hexapod declares none on these figures."
            : figures.empty() ? "No key figures: nothing here is checked against a requirement."
                              : "Nothing here is checked as pass or fail: these figures are a study's, or no requirement bounds them.";
  } else if (failed == 0) {
    first = checked == 0         ? std::string("No figure checked could be shown to meet or miss its requirement.")
            : checked == 1       ? std::string("The one figure checked meets its requirement.")
                                 : "All " + std::to_string(checked) + " figures checked meet their requirements.";
  } else {
    first = std::to_string(failed) + " of " + std::to_string(checked) + " figures checked " +
            (failed == 1 ? "fails its requirement" : "fail their requirements") + ", the first: " + first_failure->what + " " +
            first_failure->value + ", required " + first_failure->required + ".";
  }
  if (not_shown > 0)
    first += " " + std::to_string(not_shown) + (not_shown == 1 ? " requirement" : " requirements") +
             " could not be shown either way (not shown in the table below).";
  // A run that did not converge everywhere says so first, and is never a pass.
  if (failed_solves > 0)
    first = "Incomplete: " + std::to_string(failed_solves) + " of " + std::to_string(solves) +
            " solves did not converge; the figures are those of the solves that did. " + first;
  std::string second = summary;
  if (!second.empty() && second.back() != '.') second += '.';
  return second.empty() ? first : first + " " + second;
}

bool shownWhole(const ResultTable& table) {
  return table.in_report && table.csv_row_count == 0 && table.rows.size() <= kReportRowLimit;
}

std::vector<std::size_t> reportRows(const ResultTable& table) {
  std::vector<std::size_t> rows;
  if (shownWhole(table)) {
    for (std::size_t r = 0; r < table.rows.size(); ++r) rows.push_back(r);
    return rows;
  }
  // The rows not ok first, then the others; each group by worst_by's magnitude when there is one.
  std::vector<std::size_t> order;
  for (std::size_t r = 0; r < table.rows.size(); ++r) order.push_back(r);
  const std::size_t c = table.worst_by.empty() ? 0 : table.columnIndex(table.worst_by);
  const auto magnitude = [&](std::size_t r) {
    if (table.worst_by.empty()) return 0.0;
    const Cell& cell = table.rows[r][c];
    return cell.is_text || !std::isfinite(cell.number) ? -1.0 : std::abs(cell.number);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const bool a_bad = table.status[a] != "ok", b_bad = table.status[b] != "ok";
    if (a_bad != b_bad) return a_bad;
    return magnitude(a) > magnitude(b);
  });
  std::vector<char> chosen(table.rows.size(), 0);
  for (std::size_t k = 0; k < order.size() && k < kReportWorstRows; ++k) chosen[order[k]] = 1;
  for (std::size_t r = 0; r < table.rows.size(); ++r)
    if (chosen[r]) rows.push_back(r);
  return rows;
}

}  // namespace hexbench::sim
