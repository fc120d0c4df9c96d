#include "sim/report/results.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "common/config_error.h"
#include "common/files.h"
#include "common/sha256.h"
#include "sim/report/golden.h"
#include "common/text.h"
#include "sim/report/record.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

ResultTable sample() {
  ResultTable t;
  t.name = "sample";
  t.title = "Sample";
  t.columns = {{"label", 0}, {"length_mm", 3, 1e-6, 0}};
  t.addRow({Cell::of(std::string("a, \"quoted\"")), Cell::of(1.5)});
  t.addRow({Cell::of(std::string("b")), Cell::of(-0.0)}, "limit: leg 2: stroke 12 mm is outside [-10, 10] mm");
  t.addRow({Cell::of(std::string("c")), Cell::of(std::numeric_limits<double>::quiet_NaN())}, "not converged");
  return t;
}

TEST(Results, CsvHasOneHeaderRowUnitsAndStatus) {
  EXPECT_EQ(toCsv(sample()),
            "label,length_mm,status\n"
            "\"a, \"\"quoted\"\"\",1.5,ok\n"
            "b,0,\"limit: leg 2: stroke 12 mm is outside [-10, 10] mm\"\n"
            "c,,not converged\n");
}

// Cells are read by column name; a name the table does not have is the asking code's bug, said
// with both names.
TEST(Results, CellsAreReadByColumnName) {
  ResultTable t = sample();
  EXPECT_EQ(t.columnIndex("length_mm"), 1u);
  EXPECT_EQ(t.cell(0, "label").text, "a, \"quoted\"");
  EXPECT_DOUBLE_EQ(t.cell(0, "length_mm").number, 1.5);
  t.cell(1, "length_mm").number = 2.0;
  EXPECT_DOUBLE_EQ(t.rows[1][1].number, 2.0);
  EXPECT_THAT([&] { (void)t.columnIndex("length_um"); },
              ::testing::ThrowsMessage<std::logic_error>(HasSubstr("table sample has no column length_um")));
}

TEST(Results, TextAlignsColumns) {
  EXPECT_EQ(toText(sample()).substr(0, 42), "      label  length_mm  status\na, \"quoted\"");
}

TEST(Results, AtomicWriteLeavesOnlyTheFinalFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("hexbench_results_test_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  writeFileAtomically((dir / "a.csv").string(), "x\n1\n");
  writeFileAtomically((dir / "a.csv").string(), "x\n2\n");
  std::ifstream in(dir / "a.csv");
  std::ostringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), "x\n2\n");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()), 1);
  EXPECT_THAT([&] { writeFileAtomically((dir / "no" / "such" / "b.csv").string(), "x"); },
              ::testing::ThrowsMessage<std::runtime_error>(HasSubstr("cannot create " + (dir / "no" / "such").string())));
  std::filesystem::remove_all(dir);
}

TEST(Results, TolerancesAreDeclaredPerColumn) {
  EXPECT_EQ(tolerancesCsv(sample()), "column,abs,rel,residual,source,declared_abs,declared_rel\nlength_mm,1e-06,0,,kind,1e-06,0\n");
  EXPECT_TRUE(compareTable(toCsv(sample()), toCsv(sample()), tolerancesCsv(sample()), "s").empty());
  // The first form of the file is still read.
  EXPECT_TRUE(compareTable(toCsv(sample()), toCsv(sample()), std::string("column,abs,rel\nlength_mm,1e-06,0\n"), "s").empty());
  EXPECT_THAT([] {
    (void)compareTable(toCsv(sample()), toCsv(sample()), std::string("column,abs,rel,residual,source\nlength_mm,1e-6,0,-1,kind\n"),
                       "s");
  },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("length_mm = -1: a residual is empty or a number at least 0")));
}

// A column whose rows are of different quantities (a summary, one metric per row) takes a
// tolerance per row: its line `column[row]`, the row named by its first cell, in place of the
// column's; a row without one keeps the column's (here none: compared exactly).
TEST(Results, ARowMayHaveATolerancesOfItsOwn) {
  ResultTable t;
  t.name = "summary";
  t.columns = {{"metric", 0}, {"p95", 5}};
  t.columns[1].row_tolerances = {{"error_um", 1e-3, 0.0}, {"first_mode_Hz", 1e-6, 0.0}};
  t.addRow({Cell::of(std::string("error_um")), Cell::of(2.0)});
  t.addRow({Cell::of(std::string("first_mode_Hz")), Cell::of(47.0)});
  t.addRow({Cell::of(std::string("count")), Cell::of(3.0)});
  const std::string tolerances = tolerancesCsv(t);
  EXPECT_EQ(tolerances, "column,abs,rel,residual,source,declared_abs,declared_rel\n"
                        "p95[error_um],0.001,0,,kind,0.001,0\np95[first_mode_Hz],1e-06,0,,kind,1e-06,0\n");
  ResultTable moved = t;
  moved.cell(0, "p95").number = 2.0005;  // within its 1e-3
  EXPECT_TRUE(compareTable(toCsv(moved), toCsv(t), tolerances, "s").empty());
  moved.cell(1, "p95").number = 47.0005;  // beyond its 1e-6
  moved.cell(2, "p95").number = 3.0000001;  // no line: exact
  TableComparison summary;
  const std::vector<std::string> differences = compareTable(toCsv(moved), toCsv(t), tolerances, "s", "", &summary);
  ASSERT_EQ(differences.size(), 2u);
  EXPECT_THAT(differences[0], HasSubstr("row 2 column p95: 47.0005, reference 47 (difference 0.0005, tolerance 1e-06)"));
  EXPECT_THAT(differences[1], HasSubstr("row 3 column p95: 3.0000001, reference 3"));
  // The row lines are summed up under their own names, so their residuals are measured apiece.
  bool row_line = false;
  for (const ColumnComparison& c : summary.columns)
    if (c.column == "p95[first_mode_Hz]") {
      row_line = true;
      EXPECT_EQ(c.beyond, 1);
      EXPECT_NEAR(c.max_abs, 5e-4, 1e-12);
    }
  EXPECT_TRUE(row_line);
  // A row line of a column the table does not have is refused, as a column line is.
  EXPECT_THAT([&] {
    (void)compareTable(toCsv(t), toCsv(t), std::string("column,abs,rel\np99[error_um],1,0\n"), "s");
  },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("the reference table has no such column")));
}

// The per-column summary: largest absolute and relative difference, against the tolerance.
TEST(Results, ComparisonSummaryGivesTheLargestDifferencePerColumn) {
  const std::string golden = "label,length_mm,angle_deg,status\na,2,10,ok\nb,4,20,ok\n";
  const std::string result = "label,length_mm,angle_deg,status\na,2.0000005,10,ok\nb,4.000001,20,ok\n";
  TableComparison summary;
  const auto d = compareTable(result, golden, std::string("column,abs,rel\nlength_mm,0,1e-6\n"), "t.csv", "", &summary);
  EXPECT_TRUE(d.empty());
  ASSERT_EQ(summary.columns.size(), 4u);
  EXPECT_NEAR(summary.columns[1].max_abs, 1e-6, 1e-12);
  EXPECT_NEAR(summary.columns[1].max_rel, 2.5e-7, 1e-12);
  EXPECT_NEAR(summary.columns[1].max_fraction, 0.25, 1e-6);  // 1e-6 against 4e-6
  EXPECT_EQ(summary.columns[2].max_abs, 0.0);
  const std::string text = comparisonSummary({summary});
  EXPECT_THAT(text, HasSubstr("t.csv: 3 of 4 columns identical; the others:"));
  EXPECT_THAT(text, HasSubstr("length_mm"));
  EXPECT_THAT(text, HasSubstr("max rel 2.5e-07"));
  EXPECT_THAT(text, HasSubstr("25 % of it"));
  TableComparison same;
  compareTable(golden, golden, std::nullopt, "u.csv", "", &same);
  EXPECT_EQ(comparisonSummary({same}), "u.csv: identical\n");
}

// --update-golden: the declared tolerances are written with their source and the residual of a
// second solve; a line a person set is kept (and said to be kept) however the declaration
// changes; a scenario's line follows the scenario.
// Row lines at an update: each row's residual measured on its own; a person's line for a column
// takes its rows (no row lines are written under it); a person's row line stays; a line of
// hexbench's for a row no longer declared is dropped, and said.
TEST(Results, UpdateGoldenHandlesRowLines) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexbench_row_lines_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  ResultTable t;
  t.name = "summary";
  t.columns = {{"metric", 0}, {"p95", 5}, {"worst", 5}};
  for (const char* name : {"p95", "worst"}) t.columns[t.columnIndex(name)].row_tolerances = {{"a_um", 1e-3, 0.0}, {"b_Hz", 1e-6, 0.0}};
  t.addRow({Cell::of(std::string("a_um")), Cell::of(2.0), Cell::of(3.0)});
  t.addRow({Cell::of(std::string("b_Hz")), Cell::of(47.0), Cell::of(48.0)});
  ResultTable resolved = t;
  resolved.cell(0, "p95").number += 2e-5;
  resolved.cell(1, "p95").number += 2e-8;
  std::vector<ResultTable> twin{resolved};
  (void)updateGolden(dir.string(), "s", {t}, &twin);
  const fs::path file = dir / "s" / "summary.tolerances.csv";
  const std::string header = "column,abs,rel,residual,source,declared_abs,declared_rel\n";
  EXPECT_EQ(readFile(file.string()).value_or(""),
            header + "p95[a_um],0.001,0,2e-05,kind,0.001,0\np95[b_Hz],1e-06,0,2e-08,kind,1e-06,0\n"
                     "worst[a_um],0.001,0,0,kind,0.001,0\nworst[b_Hz],1e-06,0,0,kind,1e-06,0\n");
  writeFileAtomically(file.string(), header + "p95,0.5,0,,J. Smith,0,0\nworst[b_Hz],0.1,0,,J. Smith,1e-06,0\n"
                                              "worst[gone_um],1,0,,kind,1,0\n");
  const std::vector<std::string> changes = updateGolden(dir.string(), "s", {t});
  EXPECT_EQ(readFile(file.string()).value_or(""),
            header + "p95,0.5,0,,J. Smith,0,0\nworst[a_um],0.001,0,,kind,0.001,0\nworst[b_Hz],0.1,0,,J. Smith,1e-06,0\n");
  EXPECT_THAT(changes, ::testing::Contains(HasSubstr("dropped the line for worst[gone_um]")));
  // The person's p95 line compares both rows.
  ResultTable moved = t;
  moved.cell(1, "p95").number = 47.3;
  EXPECT_TRUE(compareTable(toCsv(moved), toCsv(t), readFile(file.string()), "s").empty());
  fs::remove_all(dir);
}

TEST(Results, UpdateGoldenKeepsTolerancesAPersonSet) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexbench_tolerances_test_" + std::to_string(getpid()));
  fs::remove_all(dir);
  ResultTable t;
  t.name = "t";
  t.columns = {{"length_mm", 3, 1e-6, 0}, {"angle_deg", 3, 1e-3, 0}, {"count", 0}};
  t.addRow({Cell::of(2.0), Cell::of(10.0), Cell::of(3)});
  ResultTable resolved = t;
  resolved.rows[0][0].number += 5e-7;  // half the tolerance: fewer than ten times the residual
  resolved.rows[0][2].number = 4;      // a column compared exactly that the second solve changes
  std::vector<ResultTable> twin{resolved};
  auto changes = updateGolden(dir.string(), "s", {t}, &twin);
  const fs::path file = dir / "s" / "t.tolerances.csv";
  const std::string header = "column,abs,rel,residual,source,declared_abs,declared_rel\n";
  EXPECT_EQ(readFile(file.string()).value_or(""),
            header + "length_mm,1e-06,0,5e-07,kind,1e-06,0\nangle_deg,0.001,0,0,kind,0.001,0\n");
  EXPECT_THAT(changes, ::testing::Contains(HasSubstr("residual: length_mm moves by 5e-07 in a tighter solve, 50 %")));
  EXPECT_THAT(changes, ::testing::Contains(HasSubstr("residual: count is compared exactly but a tighter solve changes 1 of its 1 cells")));
  // A person loosens angle_deg (its source left at `kind`, its declared numbers as hexbench wrote
  // them) and sets length_mm with a source of their own; the kind then declares other tolerances.
  writeFileAtomically(file.string(), header + "length_mm,1e-05,0,,J. Smith: fixture drift,1e-06,0\n"
                                              "angle_deg,0.01,0,,kind,0.001,0\n");
  t.columns[0].abs_tolerance = 2e-6;
  t.columns[1].abs_tolerance = 2e-3;
  changes = updateGolden(dir.string(), "s", {t});
  EXPECT_EQ(readFile(file.string()).value_or(""), header + "length_mm,1e-05,0,,J. Smith: fixture drift,2e-06,0\n"
                                                           "angle_deg,0.01,0,,by hand,0.002,0\n");
  EXPECT_THAT(changes, ::testing::Contains(HasSubstr("tolerances: kept length_mm abs 1e-05 rel 0 (set by J. Smith: fixture drift")));
  EXPECT_THAT(changes, ::testing::Contains(HasSubstr("tolerances: kept angle_deg abs 0.01 rel 0 (set by hand")));
  // A line hexbench wrote follows the kind's declaration when that changes (a developer's new
  // default), also in the five-column form, which had no declared numbers.
  writeFileAtomically(file.string(), "column,abs,rel,residual,source\nangle_deg,0.001,0,,kind\n");
  changes = updateGolden(dir.string(), "s", {t});
  EXPECT_THAT(readFile(file.string()).value_or(""), HasSubstr("angle_deg,0.002,0,,kind,0.002,0\n"));
  EXPECT_THAT(changes, ::testing::Contains(HasSubstr("angle_deg abs 0.001 rel 0 -> abs 0.002 rel 0 (kind)")));
  // A scenario's declaration replaces a kind's, and follows the scenario; a scenario's line edited
  // by hand is a person's.
  t.columns[1].tolerance_source = "scenario s.yaml:7";
  changes = updateGolden(dir.string(), "s", {t});
  EXPECT_THAT(readFile(file.string()).value_or(""), HasSubstr("angle_deg,0.002,0,,scenario s.yaml:7,0.002,0\n"));
  t.columns[1].abs_tolerance = 5e-3;
  t.columns[1].tolerance_source = "scenario s.yaml:8";
  changes = updateGolden(dir.string(), "s", {t});
  EXPECT_THAT(readFile(file.string()).value_or(""), HasSubstr("angle_deg,0.005,0,,scenario s.yaml:8,0.005,0\n"));
  EXPECT_THAT(changes, ::testing::Contains(HasSubstr("angle_deg abs 0.002 rel 0 -> abs 0.005 rel 0 (scenario s.yaml:8)")));
  EXPECT_THAT(updateGolden(dir.string(), "s", {t}), ::testing::Not(::testing::Contains(HasSubstr("angle_deg"))));
  writeFileAtomically(file.string(), header + "angle_deg,0.05,0,,scenario s.yaml:8,0.005,0\n");
  EXPECT_THAT(updateGolden(dir.string(), "s", {t}), ::testing::Contains(HasSubstr("tolerances: kept angle_deg abs 0.05")));
  // A line for a column the table no longer has is dropped and said; a malformed file is an
  // error naming its line, and nothing of it is lost.
  writeFileAtomically(file.string(), header + "gone_mm,1,0,,kind,1,0\n");
  EXPECT_THAT(updateGolden(dir.string(), "s", {t}), ::testing::Contains(HasSubstr("dropped the line for gone_mm")));
  const std::string broken = header + "angle_deg,0.05,x,,by hand,0.005,0\n";
  writeFileAtomically(file.string(), broken);
  EXPECT_THAT([&] { (void)updateGolden(dir.string(), "s", {t}); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("t.tolerances.csv:2:1: angle_deg = 0.05,x: tolerances must be finite numbers at least 0")));
  EXPECT_EQ(readFile(file.string()).value_or(""), broken);
  fs::remove_all(dir);
}

TEST(Results, GoldenDifferencesArePrintedWithDigitsThatShowThem) {
  const std::string tolerances = "column,abs,rel\nlength_mm,1e-09,0\n";
  const auto d = compareTable("label,length_mm,status\na,1.000000003,ok\n", "label,length_mm,status\na,1.000000001,ok\n",
                              tolerances, "t.csv");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0], "t.csv row 1 column length_mm: 1.000000003, reference 1.000000001 (difference 2e-09, tolerance 1e-09)");
}

TEST(Results, MalformedTablesAndTolerancesAreErrorsNotDifferences) {
  const std::string good = "label,length_mm,status\na,1,ok\n";
  const auto message = [&](const std::string& result, const std::optional<std::string>& tolerances) {
    try {
      compareTable(result, good, tolerances, "t.csv");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("label,length_mm,status\r\na,1,ok\r\n", std::nullopt), HasSubstr("t.csv:1:1: has a carriage return"));
  EXPECT_THAT(message("label,length_mm,status\na,1\n", std::nullopt), HasSubstr("t.csv:2:1: row 1 has 2 cells, the header has 3"));
  EXPECT_THAT(message("label,length_mm,status\na,1,ok,extra\n", std::nullopt), HasSubstr("row 1 has 4 cells"));
  EXPECT_THAT(message("", std::nullopt), HasSubstr("t.csv: is empty"));
  EXPECT_THAT(message("label,\"open\n", std::nullopt), HasSubstr("ends inside a quoted cell"));
  // Found by tests/fuzz/compare_fuzzer: one empty quoted cell and no line end was read as no
  // row at all, and the header of nothing was read out of bounds.
  // It is a table of one empty header cell, which is not the reference's.
  EXPECT_THAT(compareTable("\"\"", good, std::nullopt, "t.csv"), ::testing::ElementsAre("t.csv: the columns differ from the reference"));
  EXPECT_THAT(message(good, "\"\""), HasSubstr("the header must be column,abs,rel"));
  for (const char* bad : {"length_mm,-1e-6,0", "length_mm,nan,0", "length_mm,tiny,0", "length_mm,1e-6,inf"})
    EXPECT_THAT(message(good, std::string("column,abs,rel\n") + bad + "\n"),
                HasSubstr("t.csv (tolerances):2:1: ")) << bad;
  EXPECT_THAT(message(good, "name,abs,rel\n"), HasSubstr("the header must be column,abs,rel"));
  EXPECT_EQ(message(good, "column,abs,rel\nlength_mm,1e-6,0\n"), "no error");
  // Found by a hostile pass: each of these was accepted.
  EXPECT_THAT(message(good, ""), HasSubstr("t.csv (tolerances): is empty"));
  EXPECT_THAT(message(good, "column,abs,rel\nlength_mm,1e-6,0\nlength_mm,5,5\n"),
              HasSubstr("t.csv (tolerances):3:1: length_mm: a second tolerance for this column"));
  EXPECT_THAT(message(good, "column,abs,rel\nwidth_mm,1e-6,0\n"), HasSubstr("the reference table has no such column"));
  for (const char* cell : {"nan", "inf", "-infinity", "1e400", "+1", "0x1.1ap+7"})
    EXPECT_THAT(message(std::string("label,length_mm,status\na,") + cell + ",ok\n", std::nullopt),
                HasSubstr("t.csv:2:1: cell '" + std::string(cell) + "' is not a number as hexbench writes them"))
        << cell;
  EXPECT_EQ(message("label,length_mm,status\na,-1.5e-3,ok\n", std::nullopt), "no error");  // a difference, not an error
}

// --update-golden replaced <golden>/<scenario>/<table>.csv whatever it held. Golden folders have
// the result folders' rule now: only what hexbench wrote is replaced, and nothing is written
// when anything would replace what it did not.
TEST(Results, UpdateGoldenReplacesOnlyWhatHexbenchWrote) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexbench_golden_owner_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "s");
  ResultTable t = sample();
  t.name = "t";
  const auto refusal = [&](const std::string& scenario) {
    try {
      updateGolden(dir.string(), scenario, {t});
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("updated");
  };
  // A user's table of the same name, without a tolerance file of hexbench's beside it.
  writeFileAtomically((dir / "s" / "t.csv").string(), "mine\n");
  EXPECT_THAT(refusal("s"), HasSubstr("t.csv: refusing to replace it: hexbench did not write it (no .hexbench-golden"));
  EXPECT_EQ(readFile((dir / "s" / "t.csv").string()).value_or(""), "mine\n");
  EXPECT_FALSE(fs::exists(dir / "s" / kGoldenMarker));
  EXPECT_FALSE(fs::exists(dir / "s" / "t.tolerances.csv"));  // nothing half-written
  // A folder from before the marker: the table with its tolerance file in hexbench's form.
  writeFileAtomically((dir / "s" / "t.tolerances.csv").string(), "column,abs,rel,residual,source,declared_abs,declared_rel\n");
  writeFileAtomically((dir / "s" / "notes.txt").string(), "the user's\n");
  EXPECT_EQ(refusal("s"), "updated");
  EXPECT_EQ(readFile((dir / "s" / "t.csv").string()).value_or(""), toCsv(t));
  EXPECT_EQ(readFile((dir / "s" / kGoldenMarker).string()).value_or(""),
            "golden references written by hexbench: scenario s\nt.csv\nt.tolerances.csv\n");
  EXPECT_EQ(readFile((dir / "s" / "notes.txt").string()).value_or(""), "the user's\n");  // left alone
  // With the marker, a file it does not list is the user's.
  ResultTable u = t;
  u.name = "u";
  writeFileAtomically((dir / "s" / "u.csv").string(), "mine too\n");
  try {
    updateGolden(dir.string(), "s", {t, u});
    ADD_FAILURE() << "u.csv was replaced";
  } catch (const ConfigError& e) {
    EXPECT_THAT(e.what(), HasSubstr("u.csv: refusing to replace it: hexbench did not write it (not listed in .hexbench-golden)"));
  }
  EXPECT_EQ(readFile((dir / "s" / "u.csv").string()).value_or(""), "mine too\n");
  // A marker of another scenario's, a marker that is not one, a link for a folder.
  writeFileAtomically((dir / "s" / kGoldenMarker).string(), "golden references written by hexbench: scenario other\n");
  EXPECT_THAT(refusal("s"), HasSubstr("marks the references of scenario other, not of s"));
  writeFileAtomically((dir / "s" / kGoldenMarker).string(), "hello\n");
  EXPECT_THAT(refusal("s"), HasSubstr(".hexbench-golden: is not a marker hexbench wrote"));
  fs::create_directories(dir / "elsewhere");
  fs::create_directory_symlink(dir / "elsewhere", dir / "linked");
  EXPECT_THAT(refusal("linked"), HasSubstr("linked: is a symbolic link, not a folder of references hexbench wrote"));
  EXPECT_TRUE(fs::is_empty(dir / "elsewhere"));
  fs::remove_all(dir);
}

// A text cell from a file (a scenario's or a material's name, a pose's label) that a spreadsheet
// would evaluate as a formula is written as text.
TEST(Results, CsvTextNeverBecomesASpreadsheetFormula) {
  EXPECT_EQ(csvText("=HYPERLINK(\"http://x\")"), "\"'=HYPERLINK(\"\"http://x\"\")\"");
  EXPECT_EQ(csvText("+1+1"), "'+1+1");
  EXPECT_EQ(csvText("-2+3"), "'-2+3");
  EXPECT_EQ(csvText("@SUM(A1)"), "'@SUM(A1)");
  EXPECT_EQ(csvText("\t=1"), "'\t=1");
  EXPECT_EQ(csvText("\r=1"), "\"'\r=1\"");
  EXPECT_EQ(csvText("-"), "-");  // a lone dash (no binding limit) is no formula
  EXPECT_EQ(csvText("x = 1"), "x = 1");
  ResultTable t;
  t.name = "t";
  t.columns = {{"label", 0}, {"value_mm", 3}};
  t.addRow({Cell::of(std::string("=cmd|' /C calc'!A0")), Cell::of(-1.5)}, "ok");
  EXPECT_EQ(toCsv(t), "label,value_mm,status\n'=cmd|' /C calc'!A0,-1.5,ok\n");  // numbers stay numbers
}

TEST(Results, CompareReadsOnlyRegularFilesAsTablesAndTolerances) {
  // A FIFO would block and /dev/zero never end; a folder or a loop is no tolerance file either.
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexbench_compare_files_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "r" / "s");
  fs::create_directories(dir / "g" / "s");
  std::ofstream(dir / "r" / "s" / "t.csv") << "x,status\n1,ok\n";
  std::ofstream(dir / "g" / "s" / "t.csv") << "x,status\n1,ok\n";
  const fs::path tolerances = dir / "g" / "s" / "t.tolerances.csv";
  const auto problem = [&] {
    try {
      compareWithGolden((dir / "r").string(), (dir / "g").string());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  ASSERT_EQ(mkfifo(tolerances.c_str(), 0600), 0);
  EXPECT_EQ(problem(), tolerances.string() + ": is not a regular file (a FIFO, socket or device)");
  fs::remove(tolerances);
  fs::create_directories(tolerances);
  EXPECT_EQ(problem(), tolerances.string() + ": is a folder, not a file");
  fs::remove(tolerances);
  // A link is refused, not followed (to /dev/zero, around a loop) and not skipped.
  const std::string linked = ": is a symbolic link: compare reads references only where they are";
  fs::create_symlink("/dev/zero", tolerances);
  EXPECT_THAT(problem(), HasSubstr(tolerances.string() + linked));
  fs::remove(tolerances);
  fs::create_symlink("loop_b", tolerances);
  fs::create_symlink(tolerances.filename(), dir / "g" / "s" / "loop_b");
  EXPECT_THAT(problem(), HasSubstr("is a symbolic link"));
  fs::remove_all(dir);
}

// A reference folder that is a link was skipped, and its results' tables were not reported as
// unreferenced either: a 5 % difference passed. Links are refused on both sides, and every
// result table is compared or reported.
TEST(Results, CompareRefusesLinksAndReportsEveryResultTable) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexbench_compare_links_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "r" / "s");
  fs::create_directories(dir / "elsewhere" / "s");
  fs::create_directories(dir / "g");
  std::ofstream(dir / "r" / "s" / "t.csv") << "x,status\n1.05,ok\n";
  std::ofstream(dir / "elsewhere" / "s" / "t.csv") << "x,status\n1,ok\n";
  std::ofstream(dir / "g" / "other.csv") << "x,status\n1,ok\n";
  fs::create_symlink(dir / "elsewhere" / "s", dir / "g" / "s");
  const auto problem = [&](const fs::path& results, const fs::path& golden) {
    try {
      const auto d = compareWithGolden(results.string(), golden.string());
      return "differences: " + std::to_string(d.size());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
  };
  EXPECT_EQ(problem(dir / "r", dir / "g"), (dir / "g" / "s").string() +
                                               ": is a symbolic link: compare reads references only where they are, and "
                                               "neither follows nor skips a link; put a copy there");
  fs::remove(dir / "g" / "s");
  // Without the link: s/t.csv has no reference (reported), other.csv is missing from the results.
  std::vector<std::string> differences = compareWithGolden((dir / "r").string(), (dir / "g").string());
  EXPECT_THAT(differences, ::testing::UnorderedElementsAre(HasSubstr("other.csv: missing from"), HasSubstr("s/t.csv: no reference in")));
  // A linked table on the results' side is refused too.
  fs::create_symlink(dir / "elsewhere" / "s" / "t.csv", dir / "r" / "s" / "u.csv");
  EXPECT_THAT(problem(dir / "r", dir / "g"), HasSubstr("u.csv: is a symbolic link: compare reads results only where they are"));
  fs::remove_all(dir);
}

TEST(Results, CompareSkipsTheReferencesInsideTheResultsAndSaysWhatIsComparedExactly) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("hexbench_compare_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "results" / "s");
  fs::create_directories(dir / "results" / "golden" / "s");
  fs::create_directories(dir / "results" / ".staging.s.1");
  std::ofstream(dir / "results" / "s" / "t.csv") << "x,status\n1,ok\n";
  std::ofstream(dir / "results" / "golden" / "s" / "t.csv") << "x,status\n1,ok\n";
  std::ofstream(dir / "results" / ".staging.s.1" / "t.csv") << "x,status\n2,ok\n";
  std::vector<std::string> notes;
  EXPECT_TRUE(compareWithGolden((dir / "results").string(), (dir / "results" / "golden").string(), &notes).empty());
  EXPECT_THAT(notes, ::testing::ElementsAre("s/t.csv: no tolerance file, compared exactly"));
  // A folder named like a table is an error, not a table.
  fs::create_directories(dir / "results" / "golden" / "s" / "u.csv");
  EXPECT_THAT([&] { (void)compareWithGolden((dir / "results").string(), (dir / "results" / "golden").string()); },
              ::testing::ThrowsMessage<ConfigError>(HasSubstr("u.csv: is named like a table but is not a file")));
  fs::remove_all(dir);
}

TEST(Record, TablesGoIntoTheRecordWithNullForCellsThatAreNotNumbers) {
  ResultTable t = sample();
  t.addRow({Cell::of(std::string("d")), Cell::of(std::numeric_limits<double>::infinity())}, "not converged");
  const Json record = Json::parse(recordText({{"tables", tablesJson({t})}}));
  const Json& table = record["tables"][0];
  EXPECT_EQ(table["name"], t.name);
  EXPECT_EQ(table["columns"].back(), "status");
  EXPECT_EQ(table["rows"][0][1], 1.5);
  EXPECT_TRUE(table["rows"][2][1].is_null());     // NaN
  EXPECT_TRUE(table["rows"].back()[1].is_null());  // infinity
  EXPECT_EQ(table["rows"].back().back(), "not converged");
}

TEST(Record, EveryStringIsMadeValidUtf8SoThatAnyFileNameParses) {
  const std::string name = std::string("r\xc3\xa9sultat-") + "\xff\xfe" + "-\xe2\x82" + "\"q\"\n";  // é, two bad bytes, a cut euro sign
  EXPECT_EQ(utf8Escaped(name), std::string("r\xc3\xa9sultat-\\xFF\\xFE-\\xE2\\x82\"q\"\n"));
  const std::string text = recordText({{"source", name}, {name, {1.0, std::numeric_limits<double>::infinity()}}});
  const Json parsed = Json::parse(text);  // throws on invalid UTF-8
  EXPECT_EQ(parsed["source"], utf8Escaped(name));
  EXPECT_TRUE(parsed[utf8Escaped(name)][1].is_null());
}

}  // namespace
}  // namespace hexbench::sim

namespace hexbench::sim {
namespace {

// A table kept as CSV lines writes the same file as one kept as cells, and is counted the same.
TEST(Results, RowsKeptAsCsvLinesWriteTheSameFile) {
  ResultTable cells = sample(), lines = sample();
  lines.rows.clear();
  lines.status.clear();
  const ResultTable original = sample();
  for (std::size_t r = 0; r < original.rows.size(); ++r) lines.addCsvRow(original.rows[r], original.status[r]);
  EXPECT_EQ(toCsv(lines), toCsv(cells));
  EXPECT_EQ(lines.rowCount(), 3u);
  EXPECT_EQ(lines.csv_not_ok, 2u);
  std::string streamed;
  writeCsv(cells, [&](std::string_view piece) { streamed.append(piece.data(), piece.size()); });
  EXPECT_EQ(streamed, toCsv(cells));
}

// A record embeds a table up to kRecordRowLimit rows; a longer one (or one kept as CSV lines) it
// names by its CSV, with that file's SHA-256 and its row count.
TEST(Results, RecordsNameLongTablesByTheirCsvAndItsSha256) {
  ResultTable big;
  big.name = "big";
  big.title = "Big";
  big.columns = {{"i", 0}};
  for (std::size_t k = 0; k <= kRecordRowLimit; ++k) big.addRow({Cell::of(int(k))});
  const Json json = tablesJson({sample(), big});
  ASSERT_EQ(json.size(), 2u);
  EXPECT_TRUE(json[0].contains("rows"));
  EXPECT_FALSE(json[1].contains("rows"));
  EXPECT_EQ(json[1]["csv"], "big.csv");
  EXPECT_EQ(json[1]["row_count"], kRecordRowLimit + 1);
  EXPECT_EQ(json[1]["sha256"], sha256Hex(toCsv(big)));
}

}  // namespace
}  // namespace hexbench::sim
