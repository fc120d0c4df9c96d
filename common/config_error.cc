// Tests: tests/sim/config/yaml_reader_test.cc (a ConfigError is made by the reader it reports for).
#include "common/config_error.h"

#include "common/text.h"

namespace hexbench {
namespace {

std::string joinProblems(const std::vector<ConfigProblem>& problems) {
  std::string text;
  for (const ConfigProblem& p : problems) {
    if (!text.empty()) text += '\n';
    text += p.format();
  }
  return text;
}

}  // namespace

std::string ConfigProblem::format() const {
  // The file, key, value and the names a message quotes come from the user: a problem is one
  // line, whatever they hold.
  std::string text = terminalEscaped(file);
  if (line > 0) text += ":" + std::to_string(line) + (column > 0 ? ":" + std::to_string(column) : std::string());
  text += ": ";
  if (!key.empty()) {
    text += terminalEscaped(key);
    if (!value.empty()) text += " = " + terminalEscaped(value);
    text += ": ";
  }
  return text + terminalEscaped(message, false, false);  // names inside it stay on this line too
}

ConfigError::ConfigError(std::vector<ConfigProblem> problems)
    : std::runtime_error(joinProblems(problems)), problems_(std::move(problems)) {}

}  // namespace hexbench
