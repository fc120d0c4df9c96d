#include "sim/report/plot.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <vector>

#include "common/files.h"
#include "common/text.h"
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
  // gnuplot substitutes backquoted commands and @macros on a command line everywhere except
  // inside single-quoted strings, which process no escape either. Its macro scanner, though,
  // counts a quote inside a double-quoted string as the start of a single-quoted one (5.4:
  // 'a'."'".'@M' expands @M). So the text goes into single-quoted runs that hold no quote of
  // either kind, no backslash and no control character, and those characters go into their own
  // double-quoted octal escapes ("\047"), which hold nothing of the text; the runs and escapes are
  // joined with '.'. Other control characters and bytes that are not UTF-8 are shown as \xNN.
  std::vector<std::string> parts;
  std::string run;
  const auto endRun = [&] {
    if (!run.empty()) parts.push_back("'" + run + "'");
    run.clear();
  };
  const auto escape = [&](unsigned char byte) {  // a character of its own, as an octal escape
    endRun();
    char octal[12];
    std::snprintf(octal, sizeof octal, "\"\\%03o\"", static_cast<unsigned>(byte));
    parts.push_back(octal);
  };
  for (const char c : utf8Escaped(text)) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '\n') {
      endRun();
      parts.push_back("\"\\n\"");
    } else if (c == '\'' || c == '"' || c == '\\' || c == '<' || c == '|') {
      escape(byte);  // (< and |: no literal piece of a text may look like a pipe)
    } else if (byte < 0x20 || byte == 0x7f) {  // shown as \xNN: the backslash escaped, the rest text
      escape('\\');
      char hex[8];
      std::snprintf(hex, sizeof hex, "x%02x", static_cast<unsigned>(byte));
      run = hex;
    } else {
      run += c;
    }
  }
  endRun();
  if (parts.empty()) return "''";
  std::string out;
  for (const std::string& part : parts) out += (out.empty() ? "" : ".") + part;
  return out;
}

std::string gnuplotDataLabel(const std::string& text) {
  // A data file is read as data, never as commands: only the label's own quotes and line breaks
  // could break its line into other fields.
  std::string out = "\"";
  for (const char c : utf8Escaped(text)) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"') {
      out += '\'';
    } else if (byte < 0x20 || byte == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(byte));
      out += hex;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

namespace {

// Whether a string literal's text would be a pipe as a file name: '<' or '|' first, after blanks.
bool startsAPipe(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t");
  return first != std::string::npos && (text[first] == '<' || text[first] == '|');
}

}  // namespace

std::string uninertPart(const std::string& script) {
  // Outside strings, the ways a gnuplot script reaches a shell or evaluates text: backquotes,
  // macros (@name), a command line starting with '!', and the commands and functions that run
  // or load text. Double-quoted strings may hold escapes but never a backquote (gnuplot would
  // run it). Single-quoted strings are inert.
  // gnuplot takes a command or function by any abbreviation down to its shortest form
  // (sy$stem, l$oad): each entry is the full word and how short it may get.
  static const std::pair<const char*, std::size_t> kWords[] = {{"system", 2}, {"shell", 2},  {"evaluate", 4}, {"load", 1},
                                                               {"call", 2},   {"save", 2},   {"cd", 2},       {"import", 2},
                                                               {"pipe", 4},   {"popen", 5}};
  bool line_start = true;
  for (std::size_t i = 0; i < script.size();) {
    const char c = script[i];
    if (c == '\n') {
      line_start = true;
      ++i;
      continue;
    }
    if (c == ' ' || c == '\t') {
      ++i;
      continue;
    }
    if (c == '!' && line_start) return "a command line starting with '!' (a shell command)";
    line_start = false;
    if (c == '\'') {
      // The next quote ends it (a doubled quote is two strings to this gate: inert either way).
      const std::size_t close = script.find_first_of("'\n", i + 1);
      if (close != std::string::npos && script[close] == '\n') return "a single-quoted string that does not end on its line";
      if (close != std::string::npos && startsAPipe(script.substr(i + 1, close - i - 1)))
        return "a string starting with '<' or '|' (gnuplot opens such a file name through a shell)";
      if (close == std::string::npos) return "a single-quoted string that does not end on its line";
      if (script.find('"', i + 1) < close) return "a double quote inside a single-quoted string";
      i = close + 1;
      continue;
    }
    if (c == '"') {
      std::size_t at = i + 1;
      for (; at < script.size() && script[at] != '"' && script[at] != '\n'; ++at) {
        if (script[at] == '`') return "a backquote inside a double-quoted string";
        // (gnuplot's macro scanner would take it for the start of a single-quoted string)
        if (script[at] == '\'') return "a single quote inside a double-quoted string";
        if (script[at] == '\\') ++at;
      }
      if (at >= script.size() || script[at] != '"') return "a double-quoted string that does not end on its line";
      if (startsAPipe(script.substr(i + 1, at - i - 1)))
        return "a string starting with '<' or '|' (gnuplot opens such a file name through a shell)";
      i = at + 1;
      continue;
    }
    if (c == '`') return "a backquote outside a single-quoted string";
    if (c == '@') return "a macro (@) outside a string";
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
      std::size_t end = i;
      while (end < script.size() && (std::isalnum(static_cast<unsigned char>(script[end])) || script[end] == '_')) ++end;
      const std::string word = script.substr(i, end - i);
      for (const auto& [full, shortest] : kWords)
        if (word.size() >= shortest && std::string(full).compare(0, word.size(), word) == 0)
          return "the command or function '" + word + "' (" + full + ")";
      i = end;
      continue;
    }
    ++i;
  }
  return "";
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
  // The gate every script passes, whatever a kind wrote: nothing in it may run or expand text.
  if (const std::string why = uninertPart(body); !why.empty())
    return {PlotOutcome::Status::kFailed, "internal error: the script of " + png + " holds " + why + "; not run"};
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
