// A configuration value marked as an assumption rather than a figure from the paper.
#pragma once

#include <string>

namespace hexbench::sim {

/// A key whose value is marked as an assumption, with the reason given in the file.
struct Assumption {
  std::string key;
  std::string reason;
};

}  // namespace hexbench::sim
