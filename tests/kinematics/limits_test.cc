#include "kinematics/limits.h"

#include <gtest/gtest.h>

#include "tests/kinematics/reference_geometry.h"

namespace hexbench::kinematics {
namespace {

using testing::referenceGeometry;
using units::kDeg;

TEST(Limits, HomeIsInsideEveryLimit) {
  const HexapodGeometry g = referenceGeometry();
  const LimitReport report = checkLimits(g, g.homePose());
  EXPECT_TRUE(report.withinLimits());
  EXPECT_EQ(report.checks.size(), 30u);
}

TEST(Limits, StrokeViolationNamesLegQuantityValueAndLimit) {
  const HexapodGeometry g = referenceGeometry();
  Pose pose = g.homePose();
  pose[2] += 12e-3;  // every leg lengthens by 10.12 mm, beyond the 10 mm stroke
  const LimitReport report = checkLimits(g, pose);
  ASSERT_EQ(report.violations.size(), 6u);
  const LimitCheck& first = report.violations[0];
  EXPECT_EQ(first.leg, 1);
  EXPECT_EQ(first.quantity, LimitQuantity::kStroke);
  EXPECT_DOUBLE_EQ(first.upper, 10e-3);
  EXPECT_LT(first.margin(), 0.0);
  EXPECT_EQ(first.describe(), "leg 1: stroke 10.1209 mm is outside [-10, 10] mm");
}

TEST(Limits, HingeStopIsChecked) {
  const HexapodGeometry g = referenceGeometry();
  Pose pose = g.homePose();
  pose[0] += 30e-3;  // about 2.6° of bending over a 0.65 m leg
  const LimitReport report = checkLimits(g, pose);
  ASSERT_FALSE(report.withinLimits());
  bool hinge = false;
  for (const LimitCheck& c : report.violations) {
    if (c.quantity != LimitQuantity::kStroke) {
      hinge = true;
      EXPECT_DOUBLE_EQ(c.upper, 2.5 * kDeg);
      EXPECT_NE(c.describe().find("hinge bending about"), std::string::npos);
      EXPECT_NE(c.describe().find("is outside [-2.5, 2.5] deg"), std::string::npos);
    }
  }
  EXPECT_TRUE(hinge);
}

TEST(Limits, MarginIsDistanceToTheNearerLimit) {
  const LimitCheck c{2, LimitQuantity::kStroke, 4e-3, -10e-3, 10e-3};
  EXPECT_DOUBLE_EQ(c.margin(), 6e-3);
  EXPECT_TRUE(c.withinLimits());
  EXPECT_EQ(c.describe(), "leg 2: stroke 4 mm is inside [-10, 10] mm");
}

TEST(Limits, TheTightestCheckIsTheSmallestMarginRelativeToItsRangeAndNoneWhenNothingWasChecked) {
  LimitReport report;
  EXPECT_EQ(report.tightest(), nullptr);
  report.checks.push_back({1, LimitQuantity::kStroke, 8e-3, -10e-3, 10e-3});                 // 2 mm of 20 mm
  report.checks.push_back({2, LimitQuantity::kBaseHingeFirstAxis, 0.04, -0.0436, 0.0436});  // 0.0036 of 0.0873
  ASSERT_NE(report.tightest(), nullptr);
  EXPECT_EQ(report.tightest()->leg, 2);
}

}  // namespace
}  // namespace hexbench::kinematics
