#include "common/random.h"

#include <cmath>
#include <stdexcept>

namespace hexbench {
namespace {

constexpr std::uint64_t kGolden = 0x9e3779b97f4a7c15ULL;  // 2^64 / golden ratio, odd
constexpr double kTwoPi = 6.283185307179586476925286766559;

}  // namespace

std::uint64_t splitMix64Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

RandomStream::RandomStream(std::uint64_t seed, std::uint64_t stream)
    : state_(splitMix64Mix(seed) ^ splitMix64Mix(stream + kGolden)) {}

std::uint64_t RandomStream::bits() {
  state_ += kGolden;
  return splitMix64Mix(state_);
}

double RandomStream::uniform() { return double(bits() >> 11) * 0x1.0p-53; }

double RandomStream::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // u1 in (0, 1] so that the logarithm is finite; u2 in [0, 1).
  const double u1 = double((bits() >> 11) + 1) * 0x1.0p-53;
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  spare_ = r * std::sin(kTwoPi * u2);
  has_spare_ = true;
  return r * std::cos(kTwoPi * u2);
}

double RandomStream::truncatedNormal(double lower, double upper) {
  if (!(lower < upper) || std::erfc(-upper / std::sqrt(2.0)) - std::erfc(-lower / std::sqrt(2.0)) < 2e-6)
    throw std::invalid_argument("a truncated normal needs an interval that holds at least 1e-6 of the distribution");
  for (;;) {
    const double z = normal();
    if (z >= lower && z <= upper) return z;
  }
}

}  // namespace hexbench
