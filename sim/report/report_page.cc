// Tests: tests/sim/report/report_page_test.cc; the index in a browser: tests/sim/app/index_browser_test.cc.
#include "sim/report/report_page.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "common/text.h"

namespace hexbench::sim {
namespace {

std::string csvName(const ResultTable& t) { return t.name + ".csv"; }

std::string figureVerdict(const KeyFigure& f) {
  std::string v = verdictText(f.verdict);
  if (!f.detail.empty()) v += " (" + f.detail + ")";
  return v;
}

// What an excerpt leaves out, in one sentence.
std::string excerptSentence(const TableExcerpt& e) {
  std::string s = std::to_string(e.total_rows) + " rows";
  if (e.not_ok_rows > 0) s += ", " + std::to_string(e.not_ok_rows) + " of them not ok";
  if (e.table.rows.empty()) return s + ", too many to show here. Every row is in " + csvName(e.table) + ".";
  const std::size_t shown = e.table.rows.size();
  const std::string by = e.table.worst_by.empty() ? "" : " with the largest " + e.table.worst_by;
  s += "; the " + std::to_string(shown) + " shown are ";
  if (e.not_ok_rows >= shown) s += "rows not ok" + by;
  else if (e.not_ok_rows > 0) s += "the rows not ok, then the others" + by;
  else s += e.table.worst_by.empty() ? "the first" : "those" + by;
  return s + ". Every row is in " + csvName(e.table) + ".";
}

// A Markdown table cell: a '|' would end it.
std::string markdownCell(const std::string& text) {
  std::string out;
  for (const char c : text) out += c == '|' ? std::string("\\|") : c == '\n' ? std::string(" ") : std::string(1, c);
  return out;
}

// A path segment of a relative URL: every byte but the unreserved ones percent-encoded.
std::string urlSegment(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += c;
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", u);
      out += hex;
    }
  }
  return out;
}

// The little Markdown that descriptions and notes use, as HTML: paragraphs at blank lines, "- "
// lines as a list, `code` and **bold**.
std::string inlineHtml(const std::string& text) {
  const std::string escaped = htmlEscaped(text);
  std::string out;
  bool code = false, bold = false;
  for (std::size_t i = 0; i < escaped.size(); ++i) {
    if (escaped[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && escaped.compare(i, 2, "**") == 0) {
      out += bold ? "</strong>" : "<strong>";
      bold = !bold;
      ++i;
    } else {
      out += escaped[i];
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</strong>";
  return out;
}

std::string blockHtml(const std::string& text) {
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find("\n\n", start);
    if (end == std::string::npos) end = text.size();
    const std::string block = text.substr(start, end - start);
    start = end + 2;
    if (block.empty()) continue;
    std::string paragraph, list;
    std::size_t line_start = 0;
    while (line_start <= block.size()) {
      std::size_t line_end = block.find('\n', line_start);
      if (line_end == std::string::npos) line_end = block.size();
      const std::string line = block.substr(line_start, line_end - line_start);
      line_start = line_end + 1;
      if (line.rfind("- ", 0) == 0) list += "<li>" + inlineHtml(line.substr(2)) + "</li>";
      else if (!line.empty()) paragraph += (paragraph.empty() ? "" : " ") + inlineHtml(line);
      if (line_end == block.size()) break;
    }
    if (!paragraph.empty()) out += "<p>" + paragraph + "</p>\n";
    if (!list.empty()) out += "<ul>" + list + "</ul>\n";
  }
  return out;
}

const char* verdictClass(KeyFigure::Verdict v) {
  switch (v) {
    case KeyFigure::Verdict::kMeets: return "meets";
    case KeyFigure::Verdict::kFails: return "fails";
    case KeyFigure::Verdict::kUndeclared: return "none";
    case KeyFigure::Verdict::kNotShown: return "fails";
    case KeyFigure::Verdict::kInformative: break;
  }
  return "info";
}

const char* pageClass(PageVerdict v) {
  switch (v) {
    case PageVerdict::kMeets: return "meets";
    case PageVerdict::kFails: return "fails";
    case PageVerdict::kIncomplete: return "fails";
    case PageVerdict::kNothingChecked: break;
  }
  return "none";
}

// A table cell with the number it holds (full precision) for sorting.
std::string numberCell(const Cell& cell, int digits) {
  if (cell.is_text) return "<td>" + htmlEscaped(cell.text) + "</td>";
  if (!std::isfinite(cell.number)) return "<td class=\"empty\">-</td>";
  char value[40];
  std::snprintf(value, sizeof value, "%.12g", cell.number);
  return "<td class=\"num\" data-v=\"" + std::string(value) + "\">" + formattedCell(cell, digits) + "</td>";
}

std::string figuresHtml(const std::vector<KeyFigure>& figures) {
  if (figures.empty()) return "<p>No key figures.</p>\n";
  std::string out = "<table class=\"sortable figures\"><thead><tr><th>figure</th><th>value</th><th>requirement</th>"
                    "<th>verdict</th></tr></thead><tbody>\n";
  for (const KeyFigure& f : figures)
    out += "<tr><td>" + htmlEscaped(f.what) + "</td><td>" + htmlEscaped(f.value) + "</td><td>" +
           htmlEscaped(f.required.empty() ? "-" : f.required) + "</td><td class=\"" + verdictClass(f.verdict) + "\">" +
           htmlEscaped(figureVerdict(f)) + "</td></tr>\n";
  return out + "</tbody></table>\n";
}

std::string tableHtml(const TableExcerpt& e, const std::string& folder) {
  const ResultTable& t = e.table;
  std::string out = "<h4>" + htmlEscaped(t.title) + " <a class=\"csv\" href=\"" + folder + urlSegment(csvName(t)) + "\">" +
                    htmlEscaped(csvName(t)) + "</a></h4>\n";
  if (!e.whole) out += "<p class=\"excerpt\">" + htmlEscaped(excerptSentence(e)) + "</p>\n";
  if (t.rows.empty() && !e.whole) return out + (t.notes.empty() ? "" : "<div class=\"notes\">" + blockHtml(t.notes) + "</div>\n");
  out += "<div class=\"scroll\"><table class=\"sortable\"><thead><tr>";
  for (const Column& c : t.columns) out += "<th>" + htmlEscaped(c.name) + "</th>";
  out += "<th>status</th></tr></thead><tbody>\n";
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    out += "<tr>";
    for (std::size_t k = 0; k < t.rows[r].size(); ++k) out += numberCell(t.rows[r][k], t.columns[k].digits);
    out += t.status[r] == "ok" ? "<td>ok</td>" : "<td class=\"fails\">" + htmlEscaped(t.status[r]) + "</td>";
    out += "</tr>\n";
  }
  out += "</tbody></table></div>\n";
  if (!t.notes.empty()) out += "<div class=\"notes\">" + blockHtml(t.notes) + "</div>\n";
  return out;
}

// The key figures an index row shows: the failing ones first, then the rest, at most three.
std::string keyFiguresHtml(const std::vector<KeyFigure>& figures) {
  std::vector<const KeyFigure*> order;
  for (const KeyFigure& f : figures)
    if (f.verdict == KeyFigure::Verdict::kFails) order.push_back(&f);
  for (const KeyFigure& f : figures)
    if (f.verdict != KeyFigure::Verdict::kFails) order.push_back(&f);
  std::string out;
  for (std::size_t k = 0; k < order.size() && k < 3; ++k)
    out += "<div class=\"" + std::string(verdictClass(order[k]->verdict)) + "\">" + htmlEscaped(order[k]->what) + ": " +
           htmlEscaped(order[k]->value) + "</div>";
  if (order.size() > 3) out += "<div class=\"more\">and " + std::to_string(order.size() - 3) + " more</div>";
  return out;
}

constexpr const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;color:#222;max-width:110em}
h1{margin-bottom:.2em}h2{border-top:2px solid #0072B2;padding-top:.6em;margin-top:2em}
table{border-collapse:collapse;font-size:.85em;margin:.4em 0}
th,td{border:1px solid #ccc;padding:.2em .45em;vertical-align:top}
th{background:#eef3f8;cursor:pointer;white-space:nowrap}th:hover{background:#dde7f1}
td.num{text-align:right;font-variant-numeric:tabular-nums}td.empty{text-align:center;color:#888}
.fails{color:#B24000;font-weight:bold}.meets{color:#007A55}.none,.info{color:#555}.more{color:#888}
p.verdict{font-size:1.1em;padding:.5em .8em;border-left:5px solid #888;background:#f6f6f6}
p.verdict.fails{border-color:#D55E00;font-weight:normal;color:#222}p.verdict.meets{border-color:#009E73;color:#222}
.scroll{overflow-x:auto}.scroll td{white-space:nowrap}figure{display:inline-block;margin:.5em 1em .5em 0;max-width:100%}figure img{max-width:100%;border:1px solid #ddd}
figcaption{font-size:.85em;color:#555}.notes{font-size:.85em;color:#333;max-width:90em}a.csv{font-size:.75em;font-weight:normal}
code{background:#f2f2f2;padding:0 .2em}#scenarios td:nth-child(5){text-align:right})";

// Sorting by a header's column: numbers by their data-v, texts as text, empty cells last.
constexpr const char* kScript = R"(document.querySelectorAll('table.sortable').forEach(function (table) {
  table.querySelectorAll('thead th').forEach(function (th, column) {
    th.title = 'sort by this column';
    th.addEventListener('click', function () {
      var up = th.getAttribute('data-dir') !== 'up';
      th.setAttribute('data-dir', up ? 'up' : 'down');
      var body = table.tBodies[0];
      var rows = Array.prototype.slice.call(body.rows);
      var key = function (row) {
        var cell = row.cells[column];
        if (!cell) return null;
        var v = cell.getAttribute('data-v');
        return v !== null ? parseFloat(v) : (cell.classList.contains('empty') ? null : cell.textContent);
      };
      rows.sort(function (a, b) {
        var x = key(a), y = key(b);
        if (x === null || y === null) return x === y ? 0 : (x === null ? 1 : -1);
        var order = typeof x === 'number' && typeof y === 'number' ? x - y : String(x).localeCompare(String(y));
        return up ? order : -order;
      });
      rows.forEach(function (row) { body.appendChild(row); });
    });
  });
});)";

}  // namespace

const char* pageVerdictText(PageVerdict verdict) {
  switch (verdict) {
    case PageVerdict::kMeets: return "meets its requirements";
    case PageVerdict::kFails: return "fails";
    case PageVerdict::kIncomplete: return "incomplete";
    case PageVerdict::kNothingChecked: break;
  }
  return "no requirement checked";
}

std::string htmlEscaped(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

ScenarioPage scenarioPage(const std::string& scenario, const std::string& kind, const std::string& hexapod,
                          const std::string& description, const ResultSet& results, const std::vector<std::string>& drawn) {
  ScenarioPage page;
  page.scenario = scenario;
  page.kind = kind;
  page.hexapod = hexapod;
  page.description = description;
  page.verdict = results.verdict();
  page.figures = results.figures;
  const bool fails = std::any_of(results.figures.begin(), results.figures.end(),
                                 [](const KeyFigure& f) { return f.verdict == KeyFigure::Verdict::kFails; });
  const bool meets = std::any_of(results.figures.begin(), results.figures.end(),
                                 [](const KeyFigure& f) { return f.verdict == KeyFigure::Verdict::kMeets; });
  const bool not_shown = std::any_of(results.figures.begin(), results.figures.end(),
                                     [](const KeyFigure& f) { return f.verdict == KeyFigure::Verdict::kNotShown; });
  page.overall = fails                                    ? PageVerdict::kFails
                 : results.failed_solves > 0 || not_shown ? PageVerdict::kIncomplete
                 : meets                                  ? PageVerdict::kMeets
                                                          : PageVerdict::kNothingChecked;
  for (const Plot& p : results.plots)
    if (std::find(drawn.begin(), drawn.end(), p.name) != drawn.end()) page.plots.push_back({p.name, p.title});
  for (const ResultTable& t : results.tables) {
    TableExcerpt e;
    e.total_rows = t.rowCount();
    e.not_ok_rows = t.csv_not_ok + std::size_t(std::count_if(t.status.begin(), t.status.end(), [](const std::string& s) { return s != "ok"; }));
    e.whole = shownWhole(t);
    e.table.name = t.name;
    e.table.title = t.title;
    e.table.columns = t.columns;
    e.table.notes = t.notes;
    e.table.worst_by = t.worst_by;
    for (const std::size_t r : reportRows(t)) e.table.addRow(t.rows[r], t.status[r]);
    for (std::size_t r = 0; r < t.excerpt_rows.size(); ++r) e.table.addRow(t.excerpt_rows[r], t.excerpt_status[r]);
    page.tables.push_back(std::move(e));
  }
  return page;
}

std::string toMarkdown(const ScenarioPage& page) {
  std::string out = "# " + page.scenario + "\n\n**Verdict: " + pageVerdictText(page.overall) + ".** " + page.verdict + "\n\n";
  out += "## Figures against the requirements\n\n";
  if (page.figures.empty()) {
    out += "No key figures.\n\n";
  } else {
    out += "| figure | value | requirement | verdict |\n|---|---|---|---|\n";
    for (const KeyFigure& f : page.figures) {
      const std::string verdict = figureVerdict(f);
      out += "| " + markdownCell(f.what) + " | " + markdownCell(f.value) + " | " +
             markdownCell(f.required.empty() ? "-" : f.required) + " | " +
             (f.verdict == KeyFigure::Verdict::kFails ? "**" + verdict + "**" : verdict) + " |\n";
    }
    out += "\n";
  }
  if (!page.plots.empty()) {
    out += "## Plots\n\n";
    for (const PlotLink& p : page.plots)
      out += "![" + p.title + "](" + urlSegment(p.name + ".png") + ")\n\n" + p.title + " ([PNG](" + urlSegment(p.name + ".png") +
             "), [SVG](" + urlSegment(p.name + ".svg") + "))\n\n";
  }
  if (!page.description.empty()) out += "## What was run\n\n" + page.description + "\n\n";
  for (const TableExcerpt& e : page.tables) {
    const ResultTable& t = e.table;
    out += "## " + t.title + "\n\n";
    out += e.whole ? "All rows, also in [" + csvName(t) + "](" + urlSegment(csvName(t)) + ").\n\n"
                   : excerptSentence(e) + " ([" + csvName(t) + "](" + urlSegment(csvName(t)) + "))\n\n";
    if (t.rows.empty() && !e.whole) {
      if (!t.notes.empty()) out += t.notes + "\n\n";
      continue;
    }
    out += "|";
    for (const Column& c : t.columns) out += " " + c.name + " |";
    out += " status |\n|";
    for (std::size_t k = 0; k <= t.columns.size(); ++k) out += "---|";
    out += "\n";
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
      out += "|";
      for (std::size_t k = 0; k < t.rows[r].size(); ++k) out += " " + markdownCell(formattedCell(t.rows[r][k], t.columns[k].digits)) + " |";
      out += t.status[r] != "ok" ? " **" + markdownCell(t.status[r]) + "** |\n" : " ok |\n";
    }
    if (!t.notes.empty()) out += "\n" + t.notes + "\n";
    out += "\n";
  }
  return out;
}

std::string indexHtml(const RunInfo& run, const std::vector<IndexRow>& rows) {
  std::size_t failing = 0, meeting = 0, broken = 0;
  for (const IndexRow& r : rows) {
    if (!r.page || r.status != "ok") ++broken;
    else if (r.page->overall == PageVerdict::kFails) ++failing;
    else if (r.page->overall == PageVerdict::kMeets) ++meeting;
  }
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">" + std::string(kIndexGenerator) +
                    "<meta name=\"viewport\" content=\"width=device-width\"><title>hexbench results: " +
                    htmlEscaped(run.out_dir) + "</title><style>" + kStyle + "</style></head><body>\n";
  out += "<h1 id=\"top\">hexbench results</h1>\n<p>" + std::to_string(rows.size()) + " scenarios in " + htmlEscaped(run.out_dir) +
         ", finished " + htmlEscaped(run.finished_utc) + ": " + std::to_string(meeting) + " meet their requirements, " +
         std::to_string(failing) + " fail some, " + std::to_string(rows.size() - meeting - failing - broken) +
         " check none, " + std::to_string(broken) + " did not run or did not complete. <a href=\"#run\">The run's record</a>.</p>\n";
  out += "<table id=\"scenarios\" class=\"sortable\"><thead><tr><th>scenario</th><th>kind</th><th>verdict</th>"
         "<th>key figures</th><th>time_s</th><th>run (exit code)</th><th>summary</th></tr></thead><tbody>\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const IndexRow& r = rows[i];
    const std::string anchor = "s" + std::to_string(i + 1);
    const std::string name = r.page ? "<a href=\"#" + anchor + "\">" + htmlEscaped(r.name) + "</a>" : htmlEscaped(r.name);
    const PageVerdict v = r.page ? r.page->overall : PageVerdict::kIncomplete;
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%.2f", r.seconds);
    out += "<tr class=\"scenario\" data-scenario=\"" + htmlEscaped(r.name) + "\"><td>" + name + "</td><td>" +
           htmlEscaped(r.page ? r.page->kind : "") + "</td><td class=\"" + pageClass(v) + "\">" +
           (r.page ? pageVerdictText(v) : "not written") + "</td><td>" + (r.page ? keyFiguresHtml(r.page->figures) : "") +
           "</td><td class=\"num\" data-v=\"" + seconds + "\">" + seconds + "</td><td" +
           (r.exit_code != 0 ? " class=\"fails\"" : "") + ">" + htmlEscaped(r.status) + " (" + std::to_string(r.exit_code) +
           ")</td><td>" + htmlEscaped(r.summary) + "</td></tr>\n";
  }
  out += "</tbody></table>\n";
  if (!run.earlier.empty()) {
    out += "<p>Result folders here from earlier runs (not part of this one): ";
    for (std::size_t k = 0; k < run.earlier.size(); ++k)
      out += (k > 0 ? ", " : "") + std::string("<a href=\"") + urlSegment(run.earlier[k]) + "/report.md\">" +
             htmlEscaped(run.earlier[k]) + "</a>";
    out += ".</p>\n";
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (!rows[i].page) continue;
    const ScenarioPage& p = *rows[i].page;
    const std::string folder = urlSegment(rows[i].name) + "/";
    out += "<section id=\"s" + std::to_string(i + 1) + "\" class=\"page\"><h2>" + htmlEscaped(p.scenario) + " <a class=\"csv\" href=\"" +
           folder + "report.md\">report.md</a> <a class=\"csv\" href=\"" + folder + "record.json\">record.json</a></h2>\n";
    out += "<p class=\"verdict " + std::string(pageClass(p.overall)) + "\"><strong>" + pageVerdictText(p.overall) + ".</strong> " +
           htmlEscaped(p.verdict) + "</p>\n";
    out += "<h3>Figures against the requirements</h3>\n" + figuresHtml(p.figures);
    if (!p.plots.empty()) {
      out += "<h3>Plots</h3>\n";
      for (const PlotLink& plot : p.plots) {
        const std::string png = folder + urlSegment(plot.name + ".png"), svg = folder + urlSegment(plot.name + ".svg");
        out += "<figure><a href=\"" + png + "\"><img src=\"" + png + "\" alt=\"" + htmlEscaped(plot.title) + "\"></a><figcaption>" +
               htmlEscaped(plot.title) + " (<a href=\"" + svg + "\">SVG</a>)</figcaption></figure>\n";
      }
    }
    out += "<h3>What was run</h3>\n<p>Kind " + htmlEscaped(p.kind) + ", hexapod " + htmlEscaped(p.hexapod) + ".</p>\n" +
           blockHtml(p.description);
    out += "<h3>Tables</h3>\n";
    for (const TableExcerpt& e : p.tables) out += tableHtml(e, folder);
    out += "<p><a href=\"#top\">back to the scenarios</a></p></section>\n";
  }
  out += "<section id=\"run\"><h2>The run's record</h2>\n<table><tbody>";
  std::string command;
  for (const std::string& a : run.command_line) command += (command.empty() ? "" : " ") + a;
  out += "<tr><th>command</th><td><code>" + htmlEscaped(command) + "</code></td></tr>";
  out += "<tr><th>working directory</th><td>" + htmlEscaped(run.working_directory) + "</td></tr>";
  out += "<tr><th>finished</th><td>" + htmlEscaped(run.finished_utc) + "</td></tr>";
  for (auto it = run.versions.begin(); it != run.versions.end(); ++it)
    out += "<tr><th>" + htmlEscaped(it.key()) + "</th><td>" + htmlEscaped(it->is_string() ? it->get<std::string>() : it->dump()) +
           "</td></tr>";
  out += "</tbody></table>\n<table class=\"sortable\"><thead><tr><th>scenario</th><th>file</th><th>hexapod</th></tr></thead><tbody>";
  for (const IndexRow& r : rows)
    out += "<tr><td>" + htmlEscaped(r.name) + "</td><td>" + htmlEscaped(r.file) + "</td><td>" +
           htmlEscaped(r.page ? r.page->hexapod : "") + "</td></tr>";
  out += "</tbody></table></section>\n<script>" + std::string(kScript) + "</script>\n</body></html>\n";
  return out;
}

}  // namespace hexbench::sim
