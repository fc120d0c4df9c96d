// Errors in a user's configuration (YAML files, command-line arguments), collected so that one
// run reports every problem of a file together.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace hexbench {

/// One problem at one place: "file:line:column: key = value: what is wrong".
struct ConfigProblem {
  std::string file;
  int line = 0;    // 1-based; 0 when the problem has no place in a file
  int column = 0;  // 1-based
  std::string key;    // dotted path, e.g. "geometry.base_radius_mm"; empty for the whole file
  std::string value;  // the value as written; empty when there is none (missing key)
  std::string message;
  std::string format() const;
};

/// Thrown with every problem found; what() holds them one per line.
class ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(std::vector<ConfigProblem> problems);
  const std::vector<ConfigProblem>& problems() const { return problems_; }

 private:
  std::vector<ConfigProblem> problems_;
};

}  // namespace hexbench
