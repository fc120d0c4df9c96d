#include "sim/report/results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

std::string toCsv(const ResultTable& table) {
  std::string out;
  for (const Column& c : table.columns) out += c.name + ",";
  out += "status\n";
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    for (const Cell& cell : table.rows[r]) out += (cell.is_text ? csvText(cell.text) : csvNumber(cell.number)) + ",";
    out += csvText(table.status[r]) + "\n";
  }
  return out;
}

namespace {

std::string formatted(const Cell& cell, int digits) {
  if (cell.is_text) return cell.text;
  if (!std::isfinite(cell.number)) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, cell.number);
  return buffer;
}

}  // namespace

std::string toText(const ResultTable& table) {
  std::vector<std::vector<std::string>> grid;
  std::vector<std::string> header;
  for (const Column& c : table.columns) header.push_back(c.name);
  header.push_back("status");
  grid.push_back(header);
  for (std::size_t r = 0; r < table.rows.size(); ++r) {
    std::vector<std::string> line;
    for (std::size_t k = 0; k < table.rows[r].size(); ++k) line.push_back(formatted(table.rows[r][k], table.columns[k].digits));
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

std::string toMarkdown(const std::string& scenario, const std::string& description,
                       const std::vector<ResultTable>& tables) {
  std::string out = "# " + scenario + "\n\n";
  if (!description.empty()) out += description + "\n\n";
  for (const ResultTable& t : tables) {
    if (!t.in_report) {
      out += "## " + t.title + "\n\n" + std::to_string(t.rows.size()) + " rows: see " + t.name + ".csv.\n\n";
      continue;
    }
    out += "## " + t.title + "\n\n|";
    for (const Column& c : t.columns) out += " " + c.name + " |";
    out += " status |\n|";
    for (std::size_t k = 0; k <= t.columns.size(); ++k) out += "---|";
    out += "\n";
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      const bool flagged = t.status[r] != "ok";
      out += "|";
      for (std::size_t k = 0; k < t.rows[r].size(); ++k) {
        out += " " + formatted(t.rows[r][k], t.columns[k].digits) + " |";
      }
      out += flagged ? " **" + t.status[r] + "** |\n" : " ok |\n";
    }
    if (!t.notes.empty()) out += "\n" + t.notes + "\n";
    out += "\n";
  }
  return out;
}

}  // namespace hexbench::sim
