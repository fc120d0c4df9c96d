// libFuzzer target for the scenario loader: any bytes as a scenario file beside the default
// scenarios (so that `hexapod: hexapod.yaml` and includes resolve). A ConfigError is the
// expected answer to bad input; any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/kinds/scenario.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hexbench::sim::Scenario scenario =
        hexbench::sim::parseScenario(text, std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/fuzz_input.yaml");
    (void)scenario;
  } catch (const hexbench::ConfigError&) {
  }
  return 0;
}
