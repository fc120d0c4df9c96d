// The run index (results/index.html) in a real browser: Debian's chromium, headless, opens the
// index of a fresh run of the default suite. It must render without a console message, every
// image must load and every link resolve, the DOM must hold a row per scenario, and sorting by a
// column must reorder the rows. A screenshot is left in the build tree to look at
// (tests/sim/app/index_screenshot.png).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/process.h"
#include "tests/sim/app/run_command.h"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// The page that checks the index from inside the browser: it loads the index in a frame (file
// URLs are one origin with --allow-file-access-from-files), checks every image and link, sorts
// the scenario table by its time column, and writes what it found into #result.
constexpr const char* kHarness = R"(<!DOCTYPE html><html><head><meta charset="utf-8"></head><body>
<iframe id="page" src="out/index.html" style="width:1200px;height:800px"></iframe><pre id="result">pending</pre>
<script>
var frame = document.getElementById('page');
frame.addEventListener('load', function () {
  var doc = frame.contentDocument, report = {rows: [], broken_images: [], broken_links: [], images: 0, links: 0};
  doc.querySelectorAll('tr.scenario').forEach(function (r) { report.rows.push(r.getAttribute('data-scenario')); });
  doc.querySelectorAll('img').forEach(function (img) {
    report.images++;
    if (!img.complete || img.naturalWidth === 0) report.broken_images.push(img.getAttribute('src'));
  });
  var pending = 0, finished = false;
  var done = function () {
    if (pending > 0 || !finished) return;
    // Sorting: a click on the time column puts the rows in ascending order of time.
    var table = doc.getElementById('scenarios'), th = table.querySelectorAll('thead th')[4];
    th.click();
    var times = Array.prototype.map.call(table.tBodies[0].rows, function (r) { return parseFloat(r.cells[4].getAttribute('data-v')); });
    report.sorted = times.every(function (t, i) { return i === 0 || times[i - 1] <= t; });
    th.click();
    var again = Array.prototype.map.call(table.tBodies[0].rows, function (r) { return parseFloat(r.cells[4].getAttribute('data-v')); });
    report.sorted_down = again.every(function (t, i) { return i === 0 || again[i - 1] >= t; });
    document.getElementById('result').textContent = JSON.stringify(report);
  };
  doc.querySelectorAll('a[href]').forEach(function (a) {
    report.links++;
    var href = a.getAttribute('href');
    if (href.charAt(0) === '#') {
      if (!doc.getElementById(decodeURIComponent(href.substring(1)))) report.broken_links.push(href);
      return;
    }
    if (/^[a-z]+:/i.test(href)) { report.broken_links.push('not relative: ' + href); return; }
    pending++;
    var request = new XMLHttpRequest();
    request.open('GET', a.href);
    request.onload = function () { if (request.responseText.length === 0) report.broken_links.push(href); pending--; done(); };
    request.onerror = function () { report.broken_links.push(href); pending--; done(); };
    request.send();
  });
  finished = true;
  done();
});
</script></body></html>
)";

hexbench::ProgramResult chromium(const fs::path& profile, std::vector<std::string> arguments) {
  std::vector<std::string> argv = {"chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
                                   "--user-data-dir=" + profile.string()};
  argv.insert(argv.end(), arguments.begin(), arguments.end());
  return hexbench::runProgram(argv, "", 180.0);
}

TEST(IndexBrowser, TheIndexOfAFreshRunRendersWithEveryImageAndLinkAndSorts) {
  const fs::path dir = fs::temp_directory_path() / ("hexbench_index_browser_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path out = dir / "out";
  const auto run = hexbench::testing::runHexbench({"run", std::string(HEXBENCH_SOURCE_DIR) + "/scenarios", "--out", out.string(),
                                                   "--jobs", "2"});
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_TRUE(fs::exists(out / "index.html"));
  std::vector<std::string> scenarios;
  for (const auto& entry : fs::directory_iterator(std::string(HEXBENCH_SOURCE_DIR) + "/scenarios"))
    if (entry.path().extension() == ".yaml" && entry.path().stem() != "hexapod") scenarios.push_back(entry.path().stem().string());
  ASSERT_FALSE(scenarios.empty());
  { std::ofstream(dir / "check.html") << kHarness; }

  // From inside the browser: the rows, every image, every link, the sorting.
  const auto checked = chromium(dir / "profile", {"--allow-file-access-from-files", "--virtual-time-budget=20000", "--dump-dom",
                                                  "file://" + (dir / "check.html").string()});
  ASSERT_TRUE(checked.succeeded()) << checked.output;
  const std::string open = "<pre id=\"result\">";
  const std::size_t at = checked.output.find(open);
  ASSERT_NE(at, std::string::npos) << checked.output;
  const std::size_t end = checked.output.find("</pre>", at);
  ASSERT_NE(end, std::string::npos) << checked.output;
  const std::string report = checked.output.substr(at + open.size(), end - at - open.size());
  ASSERT_NE(report, "pending") << "the harness never finished: " << checked.output;
  for (const std::string& s : scenarios) EXPECT_THAT(report, HasSubstr("\"" + s + "\"")) << "no row for " << s;
  EXPECT_THAT(report, HasSubstr("\"broken_images\":[]"));
  EXPECT_THAT(report, HasSubstr("\"broken_links\":[]"));
  EXPECT_THAT(report, HasSubstr("\"sorted\":true"));
  EXPECT_THAT(report, HasSubstr("\"sorted_down\":true"));
  const std::size_t images = report.find("\"images\":");
  ASSERT_NE(images, std::string::npos) << report;
  EXPECT_GE(std::stoi(report.substr(images + 9)), int(scenarios.size())) << "fewer images than scenarios: " << report;

  // The index on its own: not one console message (an error, a warning, a log line).
  const auto opened = chromium(dir / "profile", {"--enable-logging=stderr", "--v=0", "--virtual-time-budget=5000", "--dump-dom",
                                                 "file://" + (out / "index.html").string()});
  ASSERT_TRUE(opened.succeeded()) << opened.output;
  std::istringstream lines(opened.output);
  for (std::string line; std::getline(lines, line);) EXPECT_THAT(line, ::testing::Not(HasSubstr(":CONSOLE"))) << line;
  EXPECT_THAT(opened.output, HasSubstr("id=\"scenarios\""));

  // A screenshot to look at.
  const fs::path shot = fs::current_path() / "index_screenshot.png";
  fs::remove(shot);
  const auto drawn = chromium(dir / "profile", {"--hide-scrollbars", "--window-size=1400,2400", "--screenshot=" + shot.string(),
                                                "file://" + (out / "index.html").string()});
  ASSERT_TRUE(drawn.succeeded()) << drawn.output;
  ASSERT_TRUE(fs::exists(shot));
  EXPECT_GT(fs::file_size(shot), 50000u) << "a screenshot that small is an empty page";
  fs::remove_all(dir);
}

}  // namespace
