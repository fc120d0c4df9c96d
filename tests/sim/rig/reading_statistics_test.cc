#include "sim/rig/reading_statistics.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace hexbench::sim {
namespace {

TEST(Statistics, SmallSegmentByHand) {
  // 1..5: mean 3, Σv² = 10, σ = √(10/4) = 1.58114; nothing beyond 3σ.
  const SegmentStatistics s = analyzeSegment({1, 2, 3, 4, 5});
  EXPECT_EQ(s.count, 5);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.sigma, std::sqrt(2.5));
  EXPECT_EQ(s.rejected, 0);
  EXPECT_DOUBLE_EQ(s.cleaned_mean, 3.0);
  EXPECT_DOUBLE_EQ(s.cleaned_sigma, std::sqrt(2.5));
}

TEST(Statistics, ShortcutEqualsBessel) {
  // eq. 24 against eq. 23: rounding only, amplified by the cancellation in Σx² − (Σx)²/n for
  // readings near 0.3 um with a spread of 0.02 um (measured relative 2e-13).
  std::mt19937 rng(3);
  std::normal_distribution<double> reading(0.3e-6, 0.02e-6);
  std::vector<double> x;
  for (int i = 0; i < 500; ++i) x.push_back(reading(rng));
  const SegmentStatistics s = analyzeSegment(x);
  EXPECT_NEAR(shortcutSigma(s.cleaned) / s.cleaned_sigma, 1.0, 2e-12);  // measured 2.0e-13 (rounding)
  EXPECT_DOUBLE_EQ(shortcutSigma({1, 2, 3, 4, 5}), std::sqrt(2.5));
}

TEST(Statistics, GrossErrorIsRemovedAndDoesNotMoveTheEstimate) {
  // Twenty readings of 10 ± 0.1 and one shock at 20: the shock's residual (9.5) exceeds 3σ
  // (6.5 with it included) and it is removed; the cleaned mean is the mean of the twenty.
  std::vector<double> x;
  for (int i = 0; i < 20; ++i) x.push_back(10.0 + ((i % 2 == 0) ? 0.1 : -0.1));
  x.push_back(20.0);
  const SegmentStatistics s = analyzeSegment(x);
  EXPECT_EQ(s.rejected, 1);
  EXPECT_DOUBLE_EQ(s.cleaned_mean, 10.0);
  EXPECT_NEAR(s.cleaned_sigma, 0.1 * std::sqrt(20.0 / 19.0), 1e-15);  // measured 3.6e-16 (rounding)
}

TEST(Statistics, ThreeSigmaCannotRejectInTinySegments) {
  // With n readings, no residual can exceed (n − 1)/√n standard deviations: for n = 10 that is
  // 2.85σ, so one enormous outlier among ten survives the rule. A property of the paper's
  // method worth knowing when segments are short.
  std::vector<double> x(9, 0.0);
  x.push_back(1e6);
  EXPECT_EQ(analyzeSegment(x).rejected, 0);
}

TEST(Statistics, StepEstimateOfSevenSegments) {
  // Seven segments at 0, 0.3, ..., 1.8 um, each read as theoretical + 0.01 um ± 0.02 um, with a
  // gross error injected in segment 4: the estimate is st + 0.01, σ pooled ≈ 0.02.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<std::vector<double>> segments;
  std::vector<double> theoretical;
  for (int j = 0; j < 7; ++j) {
    theoretical.push_back(0.3 * j);
    std::vector<double> readings;
    for (int i = 0; i < 200; ++i) readings.push_back(0.3 * j + 0.01 + noise(rng));
    segments.push_back(readings);
  }
  segments[4][17] += 5.0;  // a shock
  const StepEstimate e = estimateStep(segments, theoretical, 0.3);
  EXPECT_GE(e.rejected, 1);
  EXPECT_EQ(e.readings + e.rejected, 1400);
  // 1400 readings of σ 0.02: the mean deviation is within 3·0.02/√1400 = 0.0016 of 0.01.
  EXPECT_NEAR(e.step, 0.31, 0.0016);  // seeded draw; measured 9.8e-4
  EXPECT_NEAR(e.sigma, 0.02, 0.002);  // seeded draw; measured 2.9e-4
  EXPECT_DOUBLE_EQ(e.upper() - e.lower(), 6.0 * e.sigma);
  // Without the shock the estimate is the same to the noise of one reading.
  segments[4][17] -= 5.0;
  // seeded draw; measured 2.1e-5
  EXPECT_NEAR(estimateStep(segments, theoretical, 0.3).step, e.step, 0.02 / std::sqrt(1400.0) * 3);
}

TEST(Statistics, BadInputIsRejected) {
  EXPECT_THAT([] { (void)analyzeSegment({1.0}); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("a segment needs at least two readings (got 1)")));
  EXPECT_THAT([] { (void)estimateStep({{1, 2}}, {0, 1}, 0.3); },
              ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("1 segments but 2 theoretical values")));
}

}  // namespace
}  // namespace hexbench::sim
