#pragma once
// The one seeded generator: SplitMix64 (Steele, Lea & Flood 2014). The same seed gives the
// same numbers on every platform and library, unlike the std distributions, so output files
// stay byte-identical (docs/design.md, "Determinism").
#include <cstdint>

namespace inkline {

class SplitMix64 {
 public:
  explicit constexpr SplitMix64(uint64_t seed) : state_(seed) {}

  constexpr uint64_t next() {
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 random bits.
  double uniform01() { return double(next() >> 11) * 0x1.0p-53; }
  /// Uniform in [−1, 1).
  double uniform_pm1() { return uniform01() * 2.0 - 1.0; }

 private:
  uint64_t state_;
};

/// A 64-bit hash of x: the first number of SplitMix64 seeded with x.
constexpr uint64_t mix64(uint64_t x) { return SplitMix64(x).next(); }

}  // namespace inkline
