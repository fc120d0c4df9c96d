#include "common/sample_statistics.h"

#include <gtest/gtest.h>

#include <cmath>

namespace hexbench {
namespace {

TEST(Statistics, MeanAndSampleStandardDeviation) {
  const std::vector<double> v = {2, 4, 4, 4, 5, 5, 7, 9};
  EXPECT_DOUBLE_EQ(mean(v), 5.0);
  EXPECT_DOUBLE_EQ(standardDeviation(v), std::sqrt(32.0 / 7.0));  // Σ(x − 5)² = 32, n − 1 = 7
  EXPECT_TRUE(std::isnan(mean({})));
  EXPECT_TRUE(std::isnan(standardDeviation({1.0})));
}

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics) {
  // Definition 7 (NumPy's default): h = (n − 1)·p on the sorted values 1..5 (given unsorted).
  const std::vector<double> v = {5, 1, 4, 2, 3};
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(quantile(v, 0.95), 4.8);  // h = 3.8: 4 + 0.8·(5 − 4)
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 5.0);
  EXPECT_DOUBLE_EQ(quantile({7.0}, 0.99), 7.0);
  // numpy.percentile([10, 20, 30, 40], 5) = 11.5
  EXPECT_DOUBLE_EQ(quantile({40, 10, 30, 20}, 0.05), 11.5);
}

TEST(Statistics, TiesShareTheMeanOfTheirRanks) {
  const std::vector<double> r = ranks({10, 20, 20, 5, 20});
  EXPECT_EQ(r, (std::vector<double>{2, 4, 4, 1, 4}));
}

TEST(Statistics, SpearmanIsPearsonOfTheRanks) {
  // Any increasing function gives 1, any decreasing one −1.
  const std::vector<double> x = {0.1, 0.5, 0.2, 0.9, 0.3};
  std::vector<double> cube, negative;
  for (const double v : x) cube.push_back(v * v * v), negative.push_back(-std::exp(v));
  EXPECT_DOUBLE_EQ(spearman(x, cube), 1.0);
  EXPECT_DOUBLE_EQ(spearman(x, negative), -1.0);
  // By hand: ranks x 1 2 3 4 5, y 2 1 4 3 5: Σd² = 4, ρ = 1 − 6·4/(5·24) = 0.8.
  EXPECT_NEAR(spearman({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}), 0.8, 1e-15);
  EXPECT_TRUE(std::isnan(spearman({1, 2, 3}, {4, 4, 4})));  // a constant side has no ranking
  EXPECT_TRUE(std::isnan(spearman({1, 2}, {1, 2})));
}

}  // namespace
}  // namespace hexbench
