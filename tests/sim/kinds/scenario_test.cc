// The scenario file's own keys (seed, solver): their documented ranges are accepted to the end.
#include <gtest/gtest.h>

#include <string>

#include "common/config_error.h"
#include "common/files.h"
#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

// scenarios/resolution.yaml with another seed.
std::string resolution(const std::string& seed) {
  std::string text = readFile(std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/resolution.yaml").value();
  const std::size_t at = text.find("\nseed: 1\n");
  EXPECT_NE(at, std::string::npos);
  text.replace(at, 9, "\nseed: " + seed + "\n");
  return text;
}

// Named as a file beside scenarios/hexapod.yaml, which it includes.
const std::string kName = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/seeded.yaml";

TEST(Scenario, TheLargestDocumentedSeedIsAcceptedAndRecorded) {
  // README: seed 0 to 2147483647.
  for (const std::string seed : {"0", "2147483647"}) {
    const Scenario s = parseScenario(resolution(seed), kName);
    EXPECT_EQ(std::to_string(s.context.seed), seed);
    EXPECT_EQ(s.record()["seed"].get<std::uint64_t>(), std::stoull(seed));
  }
}

TEST(Scenario, ASeedOutsideItsRangeNamesTheRange) {
  for (const std::string seed : {"2147483648", "-1", "1.5"}) {
    try {
      parseScenario(resolution(seed), kName);
      ADD_FAILURE() << "seed " << seed << " was accepted";
    } catch (const ConfigError& e) {
      ASSERT_EQ(e.problems().size(), 1u) << e.what();
      EXPECT_EQ(e.problems()[0].key, "seed");
      EXPECT_EQ(e.problems()[0].value, seed);
      EXPECT_EQ(e.problems()[0].message,
                seed == "1.5" ? "must be a whole number" : "must be at least 0 and at most 2147483647");
    }
  }
}

}  // namespace
}  // namespace hexbench::sim
