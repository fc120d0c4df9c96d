// What hexbench writes to a terminal: what goes through std::cout and std::cerr passes a filter
// that shows control characters escaped (common/text.h, terminalEscaped; line feeds and tabs
// pass), whatever the message holds. Only the progress line, which redraws itself with carriage
// returns, writes through the unfiltered stream.
#pragma once

#include <ostream>

namespace hexbench {

/// Puts the filter on std::cout and std::cerr (idempotent). Call once at the start of main().
void filterTerminalOutput();

/// Standard error without the filter: for text hexbench composed itself from escaped parts.
std::ostream& unfilteredStderr();

}  // namespace hexbench
