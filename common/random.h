// Random numbers whose values do not depend on the C++ standard library.
//
// std::normal_distribution (and every other std distribution) leaves its algorithm to the
// library, so libstdc++ and libc++ draw different numbers from one engine and one seed. hexbench's
// random results (the rig's noise and homing, Monte Carlo samples) come from here instead:
//
//  * SplitMix64 (Steele, Lea and Flood, "Fast splittable pseudorandom number generators",
//    OOPSLA 2014), as in Vigna's reference code: state += 0x9e3779b97f4a7c15, then the output
//    is the state mixed by xor-shifts and two multiplications. Draw k of a stream is a function
//    of the stream's starting state and k alone (counter-based).
//  * A stream is keyed by (seed, stream index): its starting state is mix(seed) xor
//    mix(index + golden ratio), so stream i depends only on (seed, i), whichever streams were
//    drawn before it or on another thread or machine.
//  * Uniform numbers are the top 53 bits over 2^53; normal numbers come from Box–Muller on two
//    uniform numbers, both outputs used (cosine first); truncated normal numbers are the first
//    normal draw inside the interval.
//
// The only library functions in these values are the C library's log, sqrt, cos and sin, which
// are correctly rounded or within an ulp on every platform hexbench builds on; the test pins the
// first draws against values computed from the formulas by tests/common/random_reference.py.
#pragma once

#include <cstdint>

namespace hexbench {

/// SplitMix64's output mix of a state (the finaliser, without the increment).
std::uint64_t splitMix64Mix(std::uint64_t z);

class RandomStream {
 public:
  /// Stream `stream` of generator `seed`.
  RandomStream(std::uint64_t seed, std::uint64_t stream);

  /// The next 64 random bits.
  std::uint64_t bits();
  /// Uniform in [0, 1), a multiple of 2^-53.
  double uniform();
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform(); }
  /// Standard normal (Box–Muller).
  double normal();
  /// Standard normal truncated to [lower, upper] (in standard deviations; lower < upper, and the
  /// interval not so far in a tail that it holds less than 1e-6 of the distribution): normal
  /// draws until one falls inside (rejection), so the stream's later draws depend on how many it
  /// took, the same on every platform.
  double truncatedNormal(double lower, double upper);

 private:
  std::uint64_t state_;
  double spare_ = 0.0;  // Box–Muller's sine output, returned by the next call
  bool has_spare_ = false;
};

}  // namespace hexbench
