#pragma once
// Counter-based randomness: every draw is a pure function of (seed, point index, draw number),
// so a point's noise does not depend on which thread cast it or in which order. This is what
// makes a recording byte-identical for any thread count.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace uavtrack::sim {

/// SplitMix64's finaliser: a bijective 64-bit mix with full avalanche.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// The draws of one point: `PointRandom(seed, index).uniform(k)` is the k-th.
class PointRandom {
 public:
  constexpr PointRandom(std::uint64_t seed, std::uint64_t index)
      : key_(mix64(mix64(seed) ^ (index * 0xD1B54A32D192ED03ull))) {}

  constexpr std::uint64_t bits(std::uint32_t draw) const {
    return mix64(key_ + 0x9E3779B97F4A7C15ull * (static_cast<std::uint64_t>(draw) + 1));
  }
  /// Uniform in [0, 1), 53 bits.
  constexpr double uniform(std::uint32_t draw) const {
    return static_cast<double>(bits(draw) >> 11) * 0x1.0p-53;
  }
  /// Standard normal (Box-Muller over draws 2k and 2k+1 of a reserved range).
  double normal(std::uint32_t draw) const {
    const double u1 = 1.0 - uniform(1000 + 2 * draw);  // (0, 1]: the log stays finite
    const double u2 = uniform(1001 + 2 * draw);
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t key_;
};

}  // namespace uavtrack::sim
