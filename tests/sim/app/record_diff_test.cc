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
  EXPECT_EQ(d[2].kind, InputDifference::Kind::kValue);
  EXPECT_EQ(d[3].text(), "hexbench build abc \u2192 def");
  EXPECT_EQ(d[3].kind, InputDifference::Kind::kBuild);
}

TEST(RecordDiff, KeysOnOneSideOnlyAreDifferencesToo) {
  const std::string more = std::string(kDocument) + "seed: 7\n";
  const std::vector<InputDifference> d = inputDifferences(record(kDocument, "abc"), record(more, "abc"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(), "seed 7 \u2192 (none)");
}

// The same number written another way is no difference; an assumption's reason is a text; a
// data file the inputs name differs by its SHA-256; a dirty build is said to be one.
TEST(RecordDiff, NumbersAsNumbersTextsAsTextsFilesByTheirSha256) {
  std::string other = kDocument;
  other.replace(other.find("1170"), 4, "1.17e3");
  other.replace(other.find("calibrated"), 10, "measured");
  Json mine = record(other, "abc"), theirs = record(kDocument, "abc");
  mine["input"]["files"] = Json::array({{{"path", "/a/poses.csv"}, {"sha256", std::string(64, '1')}}});
  theirs["input"]["files"] = Json::array({{{"path", "/b/poses.csv"}, {"sha256", std::string(64, '2')}}});
  mine["versions"]["dirty"] = true;
  const std::vector<InputDifference> d = inputDifferences(mine, theirs);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].key, "hexapod.geometry.height_mm.assumption");
  EXPECT_EQ(d[0].kind, InputDifference::Kind::kText);
  EXPECT_EQ(d[1].text(), "data file poses.csv sha256 222222222222 \u2192 sha256 111111111111");
  EXPECT_EQ(d[1].kind, InputDifference::Kind::kFile);
  EXPECT_EQ(d[2].text(), "hexbench build abc \u2192 abc-dirty");
}

TEST(RecordDiff, ADocumentThatIsNotYamlIsABadRecord) {
  EXPECT_THROW(inputDifferences(record("a: [1, 2", "abc"), record(kDocument, "abc")), ConfigError);
}

}  // namespace
}  // namespace hexbench::sim
