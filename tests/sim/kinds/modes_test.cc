// The modes kind (sim/kinds/modes.cc): the hinges' damping as each hinge gives it. The modes
// themselves are checked in tests/sim/model/modal_test.cc.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "sim/kinds/scenario.h"

namespace hexbench::sim {
namespace {

using ::testing::HasSubstr;

const std::string kScenarios = std::string(HEXBENCH_SOURCE_DIR) + "/scenarios/";

// The modes scenario on the default hexapod with `legs` (a hexapod `legs:` list) added.
ResultSet modesWith(const std::string& legs) {
  const std::string text = "schema_version: 1\nkind: modes\nhexapod:\n  include: " + kScenarios + "hexapod.yaml\n" + legs +
                           "parameters:\n  elevation_deg: 90\n  payload: on\n  modes: 12\n  damping: modal\n"
                           "  response: {force_point_mm: [0, 0, 300], min_frequency_Hz: 5, max_frequency_Hz: 1000, points: 200}\n";
  return parseScenario(text, kScenarios + "probe.yaml").job->run();
}

// Largest compliance magnitude along x over the frequencies: the first resonance's height, which
// the damping sets.
double peak(const ResultSet& r) {
  const ResultTable& t = r.table("frequency_response");
  double largest = 0.0;
  for (std::size_t i = 0; i < t.rows.size(); ++i) largest = std::max(largest, t.cell(i, "compliance_x_um_per_N").number);
  return largest;
}

// A leg's own damping_ratio is used: more damping in some hinges lowers the resonance, and the
// notes say how the modes' ratios were made.
TEST(ModesKind, ALegsOwnDampingRatioChangesTheResponse) {
  const ResultSet shared = modesWith("");
  const double shared_peak = peak(shared);
  ASSERT_TRUE(std::isfinite(shared_peak));
  const ResultSet damped = modesWith("  legs:\n    - {leg: 1, hinge_base: {damping_ratio: 0.3}, hinge_platform: {damping_ratio: 0.3}}\n"
                                     "    - {leg: 4, hinge_base: {damping_ratio: 0.3}, hinge_platform: {damping_ratio: 0.3}}\n");
  EXPECT_LT(peak(damped), 0.9 * shared_peak);
  EXPECT_THAT(damped.table("frequency_response").notes, HasSubstr("weighed by its share of the mode's hinge strain energy"));
  EXPECT_THAT(shared.table("frequency_response").notes, HasSubstr("every mode damped at the hinges' damping_ratio"));
  // The modes themselves (stiffness and mass) do not depend on the damping.
  const ResultTable& a = shared.table("modes");
  const ResultTable& b = damped.table("modes");
  for (std::size_t i = 0; i < a.rows.size(); ++i) EXPECT_EQ(a.cell(i, "frequency_Hz").number, b.cell(i, "frequency_Hz").number);
}

}  // namespace
}  // namespace hexbench::sim
