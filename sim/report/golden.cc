#include "sim/report/golden.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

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


}  // namespace

std::vector<std::string> compareTable(const std::string& result_csv, const std::string& golden_csv,
                                      const std::optional<std::string>& tolerances_csv, const std::string& label,
                                      const std::string& tolerances_label) {
  std::vector<std::string> differences;
  const std::vector<Row> result = parseCsv(result_csv, label), golden = parseCsv(golden_csv, label + " (reference)");
  std::map<std::string, std::pair<double, double>> tolerance;
  if (tolerances_csv) {
    const std::string file = tolerances_label.empty() ? label + " (tolerances)" : tolerances_label;
    const std::vector<Row> rows = parseCsv(*tolerances_csv, file);
    if (rows[0] != Row{"column", "abs", "rel"}) throw ConfigError({{file, 1, 1, "", "", "the header must be column,abs,rel"}});
    for (std::size_t r = 1; r < rows.size(); ++r) {
      double abs = 0.0, rel = 0.0;
      // Each tolerance a finite number at least 0: a negative, NaN or text tolerance would make
      // every comparison pass or fail for no reason.
      if (!parseNumber(rows[r][1], abs) || !parseNumber(rows[r][2], rel) || abs < 0.0 || rel < 0.0)
        throw ConfigError({{file, int(r + 1), 1, rows[r][0], rows[r][1] + "," + rows[r][2],
                            "tolerances must be finite numbers at least 0"}});
      // A second line for a column would loosen (or tighten) the first without saying so, and a
      // line for a column the table does not have checks nothing.
      if (tolerance.count(rows[r][0]) > 0)
        throw ConfigError({{file, int(r + 1), 1, rows[r][0], "", "a second tolerance for this column"}});
      if (std::find(golden[0].begin(), golden[0].end(), rows[r][0]) == golden[0].end())
        throw ConfigError({{file, int(r + 1), 1, rows[r][0], "", "the reference table has no such column"}});
      tolerance[rows[r][0]] = {abs, rel};
    }
  }
  if (result[0] != golden[0]) {
    differences.push_back(label + ": the columns differ from the reference");
    return differences;
  }
  if (result.size() != golden.size()) {
    differences.push_back(label + ": " + std::to_string(result.size() - 1) + " rows, the reference has " +
                          std::to_string(golden.size() - 1));
    return differences;
  }
  const Row& header = golden[0];
  for (std::size_t r = 1; r < golden.size(); ++r) {
    for (std::size_t c = 0; c < header.size(); ++c) {
      const std::string got = c < result[r].size() ? result[r][c] : "";
      const std::string want = c < golden[r].size() ? golden[r][c] : "";
      double a = 0.0, b = 0.0;
      const auto tol = tolerance.find(header[c]);
      bool same = got == want;
      std::string allowed;
      if (!same && tol != tolerance.end() && parseNumber(got, a) && parseNumber(want, b)) {
        const double limit = tol->second.first + tol->second.second * std::abs(b);
        same = std::abs(a - b) <= limit;
        allowed = " (difference " + formatNumber(a - b, 3) + ", tolerance " + formatNumber(limit, 3) + ")";
      }
      if (!same)
        differences.push_back(label + " row " + std::to_string(r) + " column " + header[c] + ": " + got +
                              ", reference " + want + allowed);
    }
  }
  return differences;
}

std::vector<std::string> compareWithGolden(const std::string& results_dir, const std::string& golden_dir,
                                           std::vector<std::string>* notes) {
  std::vector<ConfigProblem> problems;
  for (const std::string& d : {results_dir, golden_dir})
    if (!fs::is_directory(d)) problems.push_back({d, 0, 0, "", "", "no such folder"});
  if (!problems.empty()) throw ConfigError(problems);
  std::vector<std::string> differences;
  std::vector<fs::path> tables;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(golden_dir, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    const std::string name = it->path().filename().string();
    if (it->path().extension() != ".csv" || name.find(".tolerances.") != std::string::npos) continue;
    std::error_code entry_error;
    if (!it->is_regular_file(entry_error))
      throw ConfigError({{it->path().string(), 0, 0, "", "", "is named like a table but is not a file"}});
    tables.push_back(it->path());
  }
  if (error) throw ConfigError({{golden_dir, 0, 0, "", "", "cannot read the folder: " + error.message()}});
  std::sort(tables.begin(), tables.end());
  if (tables.empty()) differences.push_back(golden_dir + ": holds no reference tables");
  for (const fs::path& g : tables) {
    const fs::path relative = fs::relative(g, golden_dir);
    const fs::path r = fs::path(results_dir) / relative;
    std::error_code status_error;
    if (!fs::exists(fs::symlink_status(r, status_error))) {
      differences.push_back(relative.string() + ": missing from " + results_dir);
      continue;
    }
    fs::path tolerances = g;
    tolerances.replace_extension(".tolerances.csv");
    std::optional<std::string> tolerance_text;
    if (fs::exists(fs::symlink_status(tolerances, status_error))) tolerance_text = readTable(tolerances);
    else if (notes != nullptr) notes->push_back(relative.string() + ": no tolerance file, compared exactly");
    const std::vector<std::string> d =
        compareTable(readTable(r), readTable(g), tolerance_text, relative.string(), tolerances.string());
    differences.insert(differences.end(), d.begin(), d.end());
  }
  // A result table without a reference would never be checked: say so. The references
  // themselves (results/golden inside results/) and staging folders are not result tables.
  std::vector<fs::path> unreferenced;
  const fs::path golden_canonical = fs::weakly_canonical(golden_dir, error);
  for (auto it = fs::recursive_directory_iterator(results_dir, error); !error && it != fs::recursive_directory_iterator();
       it.increment(error)) {
    const fs::directory_entry& entry = *it;
    std::error_code entry_error;
    if (entry.is_directory(entry_error) && (entry.path().filename().string().rfind('.', 0) == 0 ||
                                            fs::weakly_canonical(entry.path(), entry_error) == golden_canonical)) {
      it.disable_recursion_pending();
      continue;
    }
    if (entry.path().extension() != ".csv" || entry.path().filename().string().find(".tolerances.") != std::string::npos)
      continue;
    const fs::path relative = fs::relative(entry.path(), results_dir, entry_error);
    if (!fs::exists(fs::symlink_status(fs::path(golden_dir) / relative, entry_error))) unreferenced.push_back(relative);
  }
  if (error) throw ConfigError({{results_dir, 0, 0, "", "", "cannot read the folder: " + error.message()}});
  std::sort(unreferenced.begin(), unreferenced.end());
  for (const fs::path& relative : unreferenced)
    differences.push_back(relative.string() + ": no reference in " + golden_dir +
                          " (new table? `hexbench run ... --update-golden` writes one)");
  return differences;
}

std::string tolerancesCsv(const ResultTable& table) {
  std::string out = "column,abs,rel\n";
  for (const Column& c : table.columns) {
    if (c.abs_tolerance == 0.0 && c.rel_tolerance == 0.0) continue;
    char line[160];
    std::snprintf(line, sizeof line, "%s,%.6g,%.6g\n", c.name.c_str(), c.abs_tolerance, c.rel_tolerance);
    out += line;
  }
  return out;
}

std::vector<std::string> updateGolden(const std::string& golden_dir, const std::string& scenario,
                                      const std::vector<ResultTable>& tables) {
  std::vector<std::string> changes;
  const fs::path folder = fs::path(golden_dir) / scenario;
  fs::create_directories(folder);
  for (const ResultTable& t : tables) {
    const fs::path csv = folder / (t.name + ".csv");
    const std::string label = (fs::path(scenario) / (t.name + ".csv")).string();
    const std::string fresh = toCsv(t), tolerances = tolerancesCsv(t);
    if (!fs::exists(csv)) {
      changes.push_back(label + ": new reference (" + std::to_string(t.rows.size()) + " rows)");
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
    writeFileAtomically(csv.string(), fresh);
    writeFileAtomically((folder / (t.name + ".tolerances.csv")).string(), tolerances);
  }
  return changes;
}

}  // namespace hexbench::sim
