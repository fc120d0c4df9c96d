#include "sim/report/report_page.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

ResultSet sample() {
  ResultSet r;
  ResultTable t;
  t.name = "sample";
  t.title = "Sample";
  t.columns = {{"label", 0}, {"length_mm", 3}};
  t.addRow({Cell::of(std::string("a|b")), Cell::of(1.5)});
  t.addRow({Cell::of(std::string("c")), Cell::of(std::nan(""))}, "not converged");
  t.notes = "Notes with `code`.";
  r.tables.push_back(t);
  r.plots.push_back({"sample_plot", "A plot", "1 2\n", "plot 'DATA'"});
  r.plots.push_back({"empty_plot", "Nothing to draw", "", "plot 'DATA'"});
  r.summary = "two rows";
  r.figures.push_back({"error of x", "5 um (x 6 mm)", "at most 4 um (budget)", KeyFigure::Verdict::kFails, "1 of 3 moves fail"});
  r.figures.push_back({"error of y", "3 um", "at most 4 um (budget)", KeyFigure::Verdict::kMeets, ""});
  return r;
}

// The report opens with the verdict, then the figures, the plots drawn (and only those), what was
// run, then the tables; a cell's '|' does not split its Markdown cell.
TEST(ReportPage, MarkdownPutsTheVerdictFirstThenFiguresPlotsAndTables) {
  const ScenarioPage page = scenarioPage("demo", "moves", "h.yaml", "What ran.", sample(), {"sample_plot"});
  EXPECT_EQ(page.overall, PageVerdict::kFails);
  const std::string md = toMarkdown(page);
  EXPECT_EQ(md.rfind("# demo\n\n**Verdict: fails.** 1 of 2 figures checked fails its requirement, the first: error of x 5 um "
                     "(x 6 mm), required at most 4 um (budget). two rows.\n\n## Figures against the requirements\n",
                     0),
            0u)
      << md;
  const auto at = [&](const std::string& s) { return md.find(s); };
  EXPECT_LT(at("## Figures"), at("## Plots"));
  EXPECT_LT(at("## Plots"), at("## What was run"));
  EXPECT_LT(at("## What was run"), at("## Sample"));
  EXPECT_THAT(md, HasSubstr("| error of x | 5 um (x 6 mm) | at most 4 um (budget) | **fails (1 of 3 moves fail)** |"));
  EXPECT_THAT(md, HasSubstr("![A plot](sample_plot.png)"));
  EXPECT_THAT(md, Not(HasSubstr("empty_plot")));
  EXPECT_THAT(md, HasSubstr("| a\\|b | 1.500 | ok |"));
  EXPECT_THAT(md, HasSubstr("| c | - | **not converged** |"));  // never a plain number
  EXPECT_THAT(md, HasSubstr("[sample.csv](sample.csv)"));
}

TEST(ReportPage, VerdictsSayWhatWasCheckedAndNeverPassAnIncompleteRun) {
  ResultSet r = sample();
  r.figures[0].verdict = KeyFigure::Verdict::kMeets;
  EXPECT_EQ(r.verdict(), "All 2 figures checked meet their requirements. two rows.");
  EXPECT_EQ(scenarioPage("d", "k", "h", "", r, {}).overall, PageVerdict::kMeets);
  r.failed_solves = 1;
  r.solves = 4;
  EXPECT_EQ(scenarioPage("d", "k", "h", "", r, {}).overall, PageVerdict::kIncomplete);
  EXPECT_THAT(r.verdict(), HasSubstr("Incomplete: 1 of 4 solves did not converge"));
  r.failed_solves = 0;
  for (KeyFigure& f : r.figures) f.verdict = KeyFigure::Verdict::kUndeclared;
  EXPECT_THAT(r.verdict(), HasSubstr("the hexapod declares none"));
  for (KeyFigure& f : r.figures) f.verdict = KeyFigure::Verdict::kInformative;
  EXPECT_THAT(r.verdict(), HasSubstr("Nothing here is checked as pass or fail"));
  // A requirement no row could show either way makes the page incomplete, never a pass.
  r.figures[0].verdict = KeyFigure::Verdict::kMeets;
  r.figures[1].verdict = KeyFigure::Verdict::kNotShown;
  EXPECT_EQ(scenarioPage("d", "k", "h", "", r, {}).overall, PageVerdict::kIncomplete);
  EXPECT_THAT(r.verdict(), HasSubstr("1 requirement could not be shown either way"));
}

// A table longer than kReportRowLimit is summarised: its rows not ok, then its worst by the
// chosen column, at most kReportWorstRows, in table order; the CSV holds them all.
TEST(ReportPage, LongTablesAreSummarisedByTheirWorstRows) {
  ResultSet r;
  ResultTable t;
  t.name = "long";
  t.title = "Long";
  t.columns = {{"i", 0}, {"error_um", 3}};
  t.worst_by = "error_um";
  const std::size_t n = kReportRowLimit + 50;
  for (std::size_t k = 0; k < n; ++k)
    t.addRow({Cell::of(int(k)), Cell::of(k == 7 ? -1000.0 : double(k % 100))}, k == 3 ? "not converged" : "ok");
  r.tables.push_back(t);
  const std::vector<std::size_t> rows = reportRows(r.tables[0]);
  ASSERT_EQ(rows.size(), kReportWorstRows);
  EXPECT_EQ(rows[0], 3u);  // the row not ok
  EXPECT_EQ(rows[1], 7u);  // the largest magnitude
  for (const std::size_t k : rows) EXPECT_TRUE(k == 3 || k == 7 || k % 100 >= 91) << k;
  const ScenarioPage page = scenarioPage("d", "k", "h", "", r, {});
  ASSERT_EQ(page.tables.size(), 1u);
  EXPECT_FALSE(page.tables[0].whole);
  EXPECT_EQ(page.tables[0].total_rows, n);
  EXPECT_EQ(page.tables[0].not_ok_rows, 1u);
  EXPECT_THAT(toMarkdown(page), HasSubstr("250 rows, 1 of them not ok; the 20 shown are the rows not ok, then the others "
                                          "with the largest error_um. Every row is in long.csv."));
}

// A long table kept as CSV lines once its cells were read (keepAsCsv) writes the same CSV and the
// same report and index section as the table kept as cells: its excerpt is the rows reportRows
// chose, and its counts are the same.
TEST(ReportPage, ALongTableKeptAsCsvLinesReportsTheSameAsItsCells) {
  ResultTable t;
  t.name = "long";
  t.title = "Long";
  t.columns = {{"name", 0}, {"error_um", 3}};
  t.worst_by = "error_um";
  const std::size_t n = kReportRowLimit + 50;
  for (std::size_t k = 0; k < n; ++k)
    t.addRow({Cell::of("move " + std::to_string(k)), Cell::of(k == 11 ? -50.0 : double(k % 30))}, k == 5 ? "not converged" : "ok");
  ResultSet cells, lines;
  cells.tables.push_back(t);
  lines.tables.push_back(t);
  lines.tables[0].keepAsCsv();
  const ResultTable& kept = lines.tables[0];
  EXPECT_TRUE(kept.rows.empty());
  EXPECT_TRUE(kept.status.empty());
  EXPECT_EQ(kept.rowCount(), n);
  EXPECT_EQ(kept.csv_not_ok, 1u);
  EXPECT_EQ(kept.excerpt_rows.size(), kReportWorstRows);
  EXPECT_EQ(toCsv(kept), toCsv(t));
  const ScenarioPage from_cells = scenarioPage("d", "k", "h", "", cells, {});
  const ScenarioPage from_lines = scenarioPage("d", "k", "h", "", lines, {});
  EXPECT_EQ(toMarkdown(from_lines), toMarkdown(from_cells));
  EXPECT_THAT(toMarkdown(from_lines), HasSubstr("| move 11 |"));
  RunInfo run{{"hexbench", "run"}, "/work", "results", "2026-12-21 00:00:00 UTC", {}, {}};
  const auto row = [](const ScenarioPage& page) {
    return IndexRow{"d", "d.yaml", "ok", 0, 1.0, "", std::make_shared<const ScenarioPage>(page)};
  };
  EXPECT_EQ(indexHtml(run, {row(from_lines)}), indexHtml(run, {row(from_cells)}));
  // A second call changes nothing; lines added before the rows are turned keep their place after them.
  lines.tables[0].keepAsCsv();
  EXPECT_EQ(toCsv(lines.tables[0]), toCsv(t));
  ResultTable mixed = t;
  mixed.rows.resize(10);
  mixed.status.resize(10);
  ResultTable rest = t;
  rest.rows.erase(rest.rows.begin(), rest.rows.begin() + 10);
  rest.status.erase(rest.status.begin(), rest.status.begin() + 10);
  rest.keepAsCsv();
  mixed.csv_rows = rest.csv_rows;
  mixed.csv_row_count = rest.csv_row_count;
  mixed.csv_not_ok = rest.csv_not_ok;
  mixed.keepAsCsv();
  EXPECT_EQ(toCsv(mixed), toCsv(t));
  EXPECT_EQ(mixed.rowCount(), n);
  EXPECT_EQ(mixed.csv_not_ok, 1u);
}

// The index: escaped names and texts, one row per scenario with its anchor, the page of a
// scenario that wrote one, the run's record; no script or resource from elsewhere.
TEST(ReportPage, IndexHoldsARowPerScenarioAndEscapesEveryText) {
  ResultSet r = sample();
  r.summary = "<script>alert(1)</script>";
  IndexRow ok{"demo", "demo.yaml", "ok", 0, 1.25, "fine",
              std::make_shared<const ScenarioPage>(scenarioPage("demo", "moves", "h.yaml", "", r, {"sample_plot"}))};
  IndexRow bad{"bad \"name\"", "bad.yaml", "bad input", 2, 0.0, "line 3: <unknown key>", nullptr};
  RunInfo run{{"hexbench", "run", "scenarios"}, "/work", "results", "2026-12-21 00:00:00 UTC", {{"hexbench", "0.1.0"}}, {"old"}};
  const std::string html = indexHtml(run, {ok, bad});
  EXPECT_THAT(html, HasSubstr(kIndexGenerator));
  EXPECT_THAT(html, HasSubstr("<tr class=\"scenario\" data-scenario=\"demo\">"));
  EXPECT_THAT(html, HasSubstr("<tr class=\"scenario\" data-scenario=\"bad &quot;name&quot;\">"));
  EXPECT_THAT(html, HasSubstr("line 3: &lt;unknown key&gt;"));
  EXPECT_THAT(html, Not(HasSubstr("<script>alert")));
  EXPECT_THAT(html, HasSubstr("<img src=\"demo/sample_plot.png\""));
  EXPECT_THAT(html, HasSubstr("href=\"demo/sample.csv\""));
  EXPECT_THAT(html, HasSubstr("<section id=\"s1\""));
  EXPECT_THAT(html, Not(HasSubstr("<section id=\"s2\"")));  // the failed scenario wrote no page
  EXPECT_THAT(html, HasSubstr("href=\"old/report.md\""));
  EXPECT_THAT(html, Not(HasSubstr("http")));
}

}  // namespace
}  // namespace hexbench::sim
