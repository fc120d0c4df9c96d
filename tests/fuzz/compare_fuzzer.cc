// libFuzzer target for compare's readers: any bytes as a result table, its reference and its
// tolerance file. A ConfigError is the expected answer to a malformed file; any other exception,
// a crash or a sanitizer report is a bug. A table compared with itself has no difference.
#include <fuzzer/FuzzedDataProvider.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "common/config_error.h"
#include "sim/report/golden.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider input(data, size);
  const std::string result = input.ConsumeRandomLengthString(1 << 16);
  const std::string golden = input.ConsumeRandomLengthString(1 << 16);
  const std::string tolerances = input.ConsumeRemainingBytesAsString();
  try {
    (void)hexbench::sim::compareTable(result, golden, tolerances, "fuzz");
  } catch (const hexbench::ConfigError&) {
  }
  try {
    // Without a tolerance file, and against itself: a well-formed table equals itself.
    if (!hexbench::sim::compareTable(result, result, std::nullopt, "fuzz").empty()) std::abort();
  } catch (const hexbench::ConfigError&) {
  }
  return 0;
}
