#include "common/random.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <sstream>
#include <string>

namespace hexbench {
namespace {

// SplitMix64 itself against Vigna's reference splitmix64.c, state 1234567 (published outputs).
TEST(RandomTest, SplitMix64MatchesTheReferenceImplementation) {
  std::uint64_t state = 1234567;
  const std::uint64_t expected[] = {6457827717110365317ULL, 3203168211198807973ULL, 9817491932198370423ULL};
  for (const std::uint64_t e : expected) {
    state += 0x9e3779b97f4a7c15ULL;
    EXPECT_EQ(splitMix64Mix(state), e);
  }
}

// The first draws of four streams against tests/common/random_reference.py's output (committed
// beside this test as random_reference.txt), computed from the formulas with Python's integers
// and math module. Bits and uniform numbers are integer arithmetic and must match exactly. Normal
// numbers go through the C library's log, sqrt, cos and sin; measured difference from Python's
// here: 0 (Python calls the same libm, so this pins the formulas, not the libm). They are allowed
// 1e-15 relative (several ulp, what a libm within an ulp per call can add over Box–Muller's four
// calls), so a different libm passes but another transform or generator (differences of order
// 1) cannot.
TEST(RandomTest, FirstDrawsMatchTheIndependentReference) {
  std::ifstream file(std::string(HEXBENCH_SOURCE_DIR) + "/tests/common/random_reference.txt");
  ASSERT_TRUE(file) << "tests/common/random_reference.txt is missing";
  int lines = 0;
  std::uint64_t last_seed = 1, last_stream = 1;
  std::string last_kind;
  RandomStream stream(0, 0);
  for (std::string line; std::getline(file, line); ++lines) {
    std::istringstream in(line);
    std::uint64_t seed = 0, index = 0;
    std::string kind, value;
    int k = 0;
    in >> seed >> index >> kind >> k >> value;
    ASSERT_FALSE(in.fail()) << line;
    if (k == 0) stream = RandomStream(seed, index);
    ASSERT_TRUE(seed != last_seed || index != last_stream || kind == last_kind || k == 0) << line;
    last_seed = seed, last_stream = index, last_kind = kind;
    if (kind == "bits") {
      EXPECT_EQ(stream.bits(), std::stoull(value, nullptr, 16)) << line;
    } else if (kind == "uniform") {
      EXPECT_EQ(stream.uniform(), std::strtod(value.c_str(), nullptr)) << line;
    } else {
      ASSERT_TRUE(kind == "normal" || kind == "truncated") << line;
      const double want = std::strtod(value.c_str(), nullptr);
      const double got = kind == "normal" ? stream.normal() : stream.truncatedNormal(-0.5, 1.0);
      EXPECT_NEAR(got, want, 1e-15 * std::abs(want) + 1e-300) << line;
    }
  }
  EXPECT_EQ(lines, 72);
}

// Stream i depends on (seed, i) alone: drawing other streams first, or many of them, changes
// nothing, and neighbouring streams and seeds differ.
TEST(RandomTest, StreamsDependOnlyOnSeedAndIndex) {
  RandomStream alone(42, 1000);
  const double first = alone.normal();
  for (std::uint64_t i = 0; i < 1000; ++i) RandomStream(42, i).normal();
  EXPECT_EQ(RandomStream(42, 1000).normal(), first);
  EXPECT_NE(RandomStream(42, 1001).bits(), RandomStream(42, 1000).bits());
  EXPECT_NE(RandomStream(43, 1000).bits(), RandomStream(42, 1000).bits());
  EXPECT_NE(RandomStream(1000, 42).bits(), RandomStream(42, 1000).bits());
}

// The moments of 400,000 draws. Standard errors: uniform mean 4.6e-4, normal mean 1.6e-3,
// normal variance 2.2e-3, kurtosis 7.7e-3 (×3 for the fourth moment); asserted at about 5 of
// them, which a wrong transform (e.g. a missing factor 2 in the logarithm: variance 0.5)
// fails by far.
TEST(RandomTest, MomentsAreThoseOfTheDistributions) {
  RandomStream s(7, 3);
  const int n = 400000;
  double su = 0, sn = 0, sn2 = 0, sn4 = 0, lo = 1, hi = 0;
  for (int k = 0; k < n; ++k) {
    const double u = s.uniform();
    lo = std::min(lo, u), hi = std::max(hi, u);
    su += u;
    const double z = s.normal();
    sn += z, sn2 += z * z, sn4 += z * z * z * z;
  }
  EXPECT_GE(lo, 0.0);
  EXPECT_LT(hi, 1.0);
  EXPECT_NEAR(su / n, 0.5, 2.5e-3);
  EXPECT_NEAR(sn / n, 0.0, 8e-3);
  EXPECT_NEAR(sn2 / n, 1.0, 1.1e-2);
  EXPECT_NEAR(sn4 / n, 3.0, 0.12);
}

// The truncated normal: every draw inside its interval, with the truncated distribution's mean
// (for [-0.5, 1]: (phi(-0.5) - phi(1)) / (Phi(1) - Phi(-0.5)) = 0.1950...; standard error of
// 100,000 draws 1.4e-3, asserted at 7e-3), and an interval too far in a tail is refused.
TEST(RandomTest, TruncatedNormalStaysInsideWithTheRightMean) {
  RandomStream s(5, 9);
  const double pi = 3.141592653589793;
  const auto phi = [&](double x) { return std::exp(-0.5 * x * x) / std::sqrt(2 * pi); };
  const auto Phi = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  const double mean = (phi(-0.5) - phi(1.0)) / (Phi(1.0) - Phi(-0.5));
  double sum = 0;
  const int n = 100000;
  for (int k = 0; k < n; ++k) {
    const double z = s.truncatedNormal(-0.5, 1.0);
    ASSERT_GE(z, -0.5);
    ASSERT_LE(z, 1.0);
    sum += z;
  }
  EXPECT_NEAR(sum / n, mean, 7e-3);
  const auto refusal = ::testing::HasSubstr("a truncated normal needs an interval that holds at least 1e-6 of the distribution");
  EXPECT_THAT([&] { (void)s.truncatedNormal(8.0, 9.0); }, ::testing::ThrowsMessage<std::invalid_argument>(refusal));
  EXPECT_THAT([&] { (void)s.truncatedNormal(1.0, 1.0); }, ::testing::ThrowsMessage<std::invalid_argument>(refusal));
}

}  // namespace
}  // namespace hexbench
