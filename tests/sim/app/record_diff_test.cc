#include "sim/app/record_diff.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/config_error.h"

namespace hexbench::sim {
namespace {

Json record(const std::string& document, const std::string& revision) {
  return {{"input", {{"format", "yaml"}, {"document", document}}},
          {"versions", {{"hexbench", "0.1.0"}, {"git_revision", revision}, {"dirty", false}, {"gnuplot", "5.4"}}}};
}

const char* kDocument = R"(kind: table3
hexapod:
  hinge:
    bending_stiffness_Nm_per_rad: 1170
  geometry:
    height_mm: {value: 541.3, assumption: calibrated}
  poses: [[1, 2], [3, 4]]
)";

TEST(RecordDiff, TheSameRecordsDifferInNothing) {
  EXPECT_TRUE(inputDifferences(record(kDocument, "abc"), record(kDocument, "abc")).empty());
}

// Scalars by key path; a value with its assumption is that value, and its reason a key of its
// own; a list's items by index; then the build, never gnuplot.
TEST(RecordDiff, EveryChangedScalarByItsKeyPathThenTheBuild) {
  std::string changed = kDocument;
  changed.replace(changed.find("1170"), 4, "1181.7");
  changed.replace(changed.find("541.3"), 5, "541.0");
  changed.replace(changed.find("[3, 4]"), 6, "[3, 5]");
  Json mine = record(changed, "def");
  mine["versions"]["gnuplot"] = "6.0";
  const std::vector<InputDifference> d = inputDifferences(mine, record(kDocument, "abc"));
  ASSERT_EQ(d.size(), 4u);
  EXPECT_EQ(d[0].text(), "hexapod.hinge.bending_stiffness_Nm_per_rad 1170 \u2192 1181.7");
  EXPECT_EQ(d[1].text(), "hexapod.geometry.height_mm 541.3 \u2192 541.0");
  EXPECT_EQ(d[2].text(), "hexapod.poses[1][1] 4 \u2192 5");
  EXPECT_FALSE(d[2].build);
  EXPECT_EQ(d[3].text(), "hexbench build abc \u2192 def");
  EXPECT_TRUE(d[3].build);
}

TEST(RecordDiff, KeysOnOneSideOnlyAreDifferencesToo) {
  const std::string more = std::string(kDocument) + "seed: 7\n";
  const std::vector<InputDifference> d = inputDifferences(record(kDocument, "abc"), record(more, "abc"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(), "seed 7 \u2192 (none)");
}

TEST(RecordDiff, ADocumentThatIsNotYamlIsABadRecord) {
  EXPECT_THROW(inputDifferences(record("a: [1, 2", "abc"), record(kDocument, "abc")), ConfigError);
}

}  // namespace
}  // namespace hexbench::sim
