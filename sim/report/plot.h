// Drawing a result plot with gnuplot, started without a shell (common/process.h).
#pragma once

#include <string>

#include "sim/report/results.h"

namespace hexbench::sim {

/// Whether gnuplot can be run; checked once per process.
bool gnuplotAvailable();
/// gnuplot's version line, or "not installed".
const std::string& gnuplotVersion();

struct PlotOutcome {
  enum class Status {
    kDrawn,   // <name>.png and <name>.svg are complete
    kNoData,  // nothing to draw: no line of the data has only finite numbers (every solve failed)
    kFailed,  // gnuplot failed or its PNG is incomplete (a full disk, a bug in the script)
  };
  Status status = Status::kFailed;
  std::string message;  // why not drawn; empty when drawn
};

/// Renders `plot` into `folder` as <name>.png and <name>.svg. gnuplot runs in `folder` on files of
/// fixed names (<name>.dat, <name>.gp), so no path reaches its script; both are removed
/// afterwards, and so are a PNG and SVG that are not both complete. Throws when the data or
/// script cannot be written.
///
/// The script may use the gnuplot string TITLE: the plot's title, with `heading` (the scenario
/// and the hexapod) on a second line. A script without a multiplot is given it as its title.
PlotOutcome renderPlot(const Plot& plot, const std::string& folder, const std::string& heading = "");

/// Okabe–Ito colours, distinguishable with every common colour-vision deficiency: blue, orange,
/// bluish green, vermillion, reddish purple, sky blue, black (yellow left out: too light on white).
inline constexpr const char* kPlotColours[] = {"#0072B2", "#E69F00", "#009E73", "#D55E00", "#CC79A7", "#56B4E9", "#000000"};
/// Greys for marks, bands and hatching behind the data.
inline constexpr const char* kPlotGrey = "#888888";
inline constexpr const char* kPlotLightGrey = "#DDDDDD";
inline constexpr const char* kPlotDarkGrey = "#555555";
/// A colour as a gnuplot colour specification: rgb '#0072B2'.
inline std::string gnuplotColour(const char* colour) { return std::string("rgb '") + colour + "'"; }

/// `text` as an inert gnuplot string expression: single-quoted pieces (no backquote, macro or
/// escape is processed there) joined by double-quoted octal escapes ("\047") of the characters
/// that may not stand in them (quotes, backslash, < and |) and by "\n" for a line break; other
/// control characters and bytes that are not UTF-8 are shown as \xNN. Every text a script holds that a kind did not write itself
/// (names, labels, keys, units from a file) goes through it.
std::string gnuplotString(const std::string& text);

/// `text` as a label in a plot's data file: double-quoted, with its double quotes shown as single
/// ones and control characters as \xNN, so that it stays one field of its line.
std::string gnuplotDataLabel(const std::string& text);

/// What in a gnuplot script could run a program or expand text (a backquote or macro outside a
/// single-quoted string, a backquote or a quote in a double-quoted one, a '!' command line, a
/// string starting with '<' or '|', which gnuplot would open through a shell as a file name,
/// system, evaluate, load, call, shell, save, cd, import by any abbreviation), or empty when there
/// is nothing. renderPlot refuses such a script.
std::string uninertPart(const std::string& script);

/// Whether some line of plot data is a point: at least two numeric fields, each finite (fields in
/// double quotes are labels and are skipped).
bool hasFinitePoint(const std::string& data);

}  // namespace hexbench::sim
