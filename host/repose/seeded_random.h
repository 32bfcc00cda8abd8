#pragma once
/// A small seeded generator (SplitMix64) whose stream is defined by this file alone, unlike the
/// standard distributions, whose output may differ between library versions: a seed gives the same
/// fill on every machine and compiler.

#include <cstdint>

namespace repose {

class SeededRandom {
 public:
  explicit SeededRandom(std::uint64_t seed) : mState(seed) {}

  std::uint64_t NextBits() {
    std::uint64_t z = (mState += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(NextBits() >> 11) * 0x1.0p-53; }

  /// Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }

 private:
  std::uint64_t mState;
};

}  // namespace repose
