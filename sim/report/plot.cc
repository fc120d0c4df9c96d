#include "sim/report/plot.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "common/files.h"
#include "common/process.h"

namespace hexbench::sim {
namespace {

namespace fs = std::filesystem;

// A complete SVG: gnuplot ends it with the closing tag.
bool isCompleteSvg(const fs::path& path) {
  std::string content = readFile(path.string()).value_or("");
  while (!content.empty() && (content.back() == '\n' || content.back() == ' ')) content.pop_back();
  return content.size() > 6 && content.compare(content.size() - 6, 6, "</svg>") == 0;
}

// A complete PNG: the signature first and the IEND chunk last (a file cut short by a full disk
// has the first and not the second).
bool isCompletePng(const fs::path& path) {
  const std::string content = readFile(path.string()).value_or("");
  const std::string signature("\x89PNG\r\n\x1a\n", 8);
  const std::string iend("\0\0\0\0IEND\xae\x42\x60\x82", 12);
  return content.size() >= signature.size() + iend.size() && content.compare(0, 8, signature) == 0 &&
         content.compare(content.size() - iend.size(), iend.size(), iend) == 0;
}

}  // namespace

// gnuplot's version line, or nothing when it cannot be run; asked once per process.
const std::optional<std::string>& gnuplotProbe() {
  static const std::optional<std::string> probe = []() -> std::optional<std::string> {
    const ProgramResult r = runProgram({"gnuplot", "--version"});
    if (!r.succeeded()) return std::nullopt;
    std::string out = r.output;
    while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
    return out;
  }();
  return probe;
}

bool gnuplotAvailable() { return gnuplotProbe().has_value(); }

const std::string& gnuplotVersion() {
  static const std::string missing = "not installed";
  return gnuplotAvailable() ? *gnuplotProbe() : missing;
}

bool hasFinitePoint(const std::string& data) {
  std::istringstream lines(data);
  for (std::string line; std::getline(lines, line);) {
    int count = 0;
    bool finite = true;
    for (std::size_t i = 0; finite && i < line.size();) {
      if (line[i] == ' ' || line[i] == '\t') {
        ++i;
        continue;
      }
      if (line[i] == '"') {  // a label ("x error"), not a number
        const std::size_t close = line.find('"', i + 1);
        i = close == std::string::npos ? line.size() : close + 1;
        continue;
      }
      const std::size_t end_of_field = line.find_first_of(" \t", i);
      const std::string field = line.substr(i, end_of_field == std::string::npos ? std::string::npos : end_of_field - i);
      i = end_of_field == std::string::npos ? line.size() : end_of_field;
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      finite = *end == '\0' && std::isfinite(value);
      ++count;
    }
    if (finite && count >= 2) return true;
  }
  return false;
}

std::string gnuplotString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out + "\"";
}

PlotOutcome renderPlot(const Plot& plot, const std::string& folder, const std::string& heading) {
  const std::string data = plot.name + ".dat", script = plot.name + ".gp", png = plot.name + ".png", svg = plot.name + ".svg";
  if (!hasFinitePoint(plot.data))
    return {PlotOutcome::Status::kNoData, png + " not drawn: its data has no point (no solve of it converged)"};
  const fs::path dir(folder);
  std::string body = plot.script;
  for (std::size_t at = body.find("'DATA'"); at != std::string::npos; at = body.find("'DATA'", at))
    body.replace(at, 6, "'" + data + "'");
  // Every plot names what it shows, the scenario and the hexapod; the colours cycle through the
  // colour-blind-safe palette.
  std::string style = "TITLE = " + gnuplotString(plot.title + (heading.empty() ? "" : "\n" + heading)) + "\n";
  for (std::size_t k = 0; k < std::size(kPlotColours); ++k)
    style += "set linetype " + std::to_string(k + 1) + " lc rgb '" + kPlotColours[k] + "' lw 2 pt 7 ps 0.7\n";
  style += "set linetype cycle " + std::to_string(std::size(kPlotColours)) + "\n";
  if (body.find("multiplot") == std::string::npos) style += "set title TITLE\n";
  body = style + body;
  writeFileAtomically((dir / data).string(), plot.data);
  // The same script twice: a PNG to look at and an SVG (vector) for reports. Each run resets
  // gnuplot's state, which a multiplot's replot would not.
  const std::string size = std::to_string(plot.width) + "," + std::to_string(plot.height);
  const std::string terminals[2] = {"set terminal pngcairo noenhanced size " + size + " font 'sans,11'\nset output '" + png + "'\n",
                                    "set terminal svg noenhanced size " + size + " font 'sans,11'\nset output '" + svg + "'\n"};
  ProgramResult run;
  for (const std::string& terminal : terminals) {
    writeFileAtomically((dir / script).string(), terminal + body);
    run = runProgram({"gnuplot", script}, folder);
    if (!run.succeeded()) break;
  }
  fs::remove(dir / data);
  fs::remove(dir / script);
  if (!run.succeeded() || !isCompletePng(dir / png) || !isCompleteSvg(dir / svg)) {
    fs::remove(dir / png);
    fs::remove(dir / svg);
    std::string output = run.output;
    while (!output.empty() && (output.back() == '\n' || output.back() == '\r')) output.pop_back();
    std::string why = !run.started ? "gnuplot could not be started"
                      : run.timed_out ? "gnuplot ran out of time"
                      : run.exit_code != 0 ? "gnuplot exited with status " + std::to_string(run.exit_code)
                                          : "gnuplot's PNG or SVG is incomplete (is the disk full?)";
    return {PlotOutcome::Status::kFailed, "cannot draw " + png + ": " + why + (output.empty() ? "" : ": " + output)};
  }
  return {PlotOutcome::Status::kDrawn, ""};
}

}  // namespace hexbench::sim
