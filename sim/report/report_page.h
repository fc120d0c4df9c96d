// The page of one scenario's results, and the run's index of them.
//
// A scenario's page opens with its verdict (ResultSet::verdict), then its key figures against the
// requirements, its plots (linked), what was run, and its tables; a table too long to read is
// summarised (its row counts and worst rows, reportRows) and linked as CSV. report.md and the
// scenario's section of the run's index.html are both rendered from one ScenarioPage, so they
// say the same. The index (results/index.html) is one self-contained file: a row per scenario of
// the run (verdict, key figures, time, exit status), every scenario's page with its plots as
// relative links and its tables sortable by a few lines of JavaScript, and the run's record
// (command, versions, hexapods). It loads nothing from the network.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/report/record.h"
#include "sim/report/results.h"

namespace hexbench::sim {

struct PlotLink {
  std::string name;   // file stem: <name>.png and <name>.svg
  std::string title;
};

/// A table as reports show it: every row, or only the rows reportRows picks.
struct TableExcerpt {
  ResultTable table;  // with the rows shown
  std::size_t total_rows = 0, not_ok_rows = 0;
  bool whole = true;
};

/// The overall verdict of a scenario, from its key figures.
enum class PageVerdict { kMeets, kFails, kNothingChecked, kIncomplete };
/// "meets its requirements", "fails", "no requirement checked", "incomplete".
const char* pageVerdictText(PageVerdict verdict);

struct ScenarioPage {
  std::string scenario, kind, hexapod;
  std::string description;
  std::string verdict;  // one or two sentences (ResultSet::verdict)
  PageVerdict overall = PageVerdict::kNothingChecked;
  std::vector<KeyFigure> figures;
  std::vector<PlotLink> plots;  // those drawn
  std::vector<TableExcerpt> tables;
};

/// The page of `results`; `drawn` names the plots that were drawn (a plot with nothing to draw,
/// or none without gnuplot, is left out).
ScenarioPage scenarioPage(const std::string& scenario, const std::string& kind, const std::string& hexapod,
                          const std::string& description, const ResultSet& results, const std::vector<std::string>& drawn);

/// report.md: the page in Markdown, its links relative to the scenario's folder.
std::string toMarkdown(const ScenarioPage& page);

/// One scenario of a run as the index lists it.
struct IndexRow {
  std::string name, file;
  std::string status;   // "ok", "incomplete", "bad input", "internal error", "stopped"
  int exit_code = 0;    // the code the run would exit with for this scenario alone
  double seconds = 0.0;
  std::string summary;  // what came out, or what went wrong
  std::shared_ptr<const ScenarioPage> page;  // null when the scenario wrote nothing
};

/// What the index says about the run itself (its record).
struct RunInfo {
  std::vector<std::string> command_line;
  std::string working_directory, out_dir, finished_utc;
  Json versions;
  /// Result folders in the output folder that this run did not write (from earlier runs).
  std::vector<std::string> earlier;
};

/// index.html. The marker kIndexGenerator in its head marks it as hexbench's.
std::string indexHtml(const RunInfo& run, const std::vector<IndexRow>& rows);
inline constexpr const char* kIndexGenerator = "<meta name=\"generator\" content=\"hexbench run index\">";

/// `text` with &, <, >, " and ' as HTML entities.
std::string htmlEscaped(const std::string& text);

}  // namespace hexbench::sim
