// Drawing a result plot with gnuplot, started without a shell (common/process.h).
#pragma once

#include <string>

#include "sim/report/results.h"

namespace hexbench::sim {

/// Whether gnuplot can be run; checked once per process.
bool gnuplotAvailable();
/// gnuplot's version line, or "not installed".
const std::string& gnuplotVersion();

/// Renders `plot` into `folder` as <name>.png. gnuplot runs in `folder` on files of fixed names
/// (<name>.dat, <name>.gp), so no path reaches its script; both are removed afterwards.
/// Returns what went wrong, or "" when the PNG is complete.
std::string renderPlot(const Plot& plot, const std::string& folder);

}  // namespace hexbench::sim
