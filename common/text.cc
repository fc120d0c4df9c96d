#include "common/text.h"

#include <cstdio>

namespace hexbench {
namespace {

std::string joinLines(const std::string& heading, const std::vector<std::string>& lines) {
  std::string text = heading + ":";
  for (const std::string& line : lines) text += "\n  " + line;
  return text;
}

}  // namespace

InvalidParameters::InvalidParameters(const std::string& heading, std::vector<std::string> problems)
    : std::invalid_argument(joinLines(heading, problems)), problems_(std::move(problems)) {}

std::string formatNumber(double value, int significant) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", significant, value);
  return buffer;
}

std::string formatQuantity(double value_si, double to_si, const char* symbol, int significant) {
  return formatNumber(value_si / to_si, significant) + " " + symbol;
}

}  // namespace hexbench
