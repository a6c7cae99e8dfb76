// Its own translation unit for function multiversioning: target_clones compiles the loop for
// AVX2 and for baseline x86-64 and picks one at load time. No -mavx flags reach code that
// includes PCL, and -ffp-contract=off keeps both versions bit-identical to in_ball().
#include "kernel.hpp"

#include <algorithm>
#include <cstring>

namespace uavtrack {
namespace {

// 64 points per block: long enough for the vector loop to amortise, short enough that a block
// holding a hit costs little to re-test.
constexpr std::size_t kBlock = 64;
// A tumbling frame's points are cold (new scans): the three columns are separate streams, each
// restarting every few kB (one scan), which the hardware prefetcher follows late. Fetching four
// blocks ahead made a cold 50-scan pass 23 % faster here and a hot one (repeated queries) 8 %
// slower; the tracker's first query per frame is the cold one.
constexpr std::size_t kAhead = 4 * kBlock;
constexpr std::size_t kFloatsPerLine = 64 / sizeof(float);

// Branch-free, so GCC vectorises it (compare -> mask -> add).
inline unsigned block_hits(const float* x, const float* y, const float* z, std::size_t n,
                           const Ball& b) {
  unsigned hits = 0;
  for (std::size_t j = 0; j < n; ++j) {
    const float dx = x[j] - b.cx, dy = y[j] - b.cy, dz = z[j] - b.cz;
    hits += (dx * dx + dy * dy + dz * dz <= b.r2) ? 1u : 0u;
  }
  return hits;
}

template <class OnHit>
inline void for_each_hit(std::span<const float> xs, std::span<const float> ys,
                         std::span<const float> zs, const Ball& b, OnHit&& on_hit) {
  const float *x = xs.data(), *y = ys.data(), *z = zs.data();
  const std::size_t n = xs.size();
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t len = n - begin < kBlock ? n - begin : kBlock;
    if (begin + kAhead + kBlock <= n)
      for (std::size_t line = 0; line < kBlock; line += kFloatsPerLine) {
        __builtin_prefetch(x + begin + kAhead + line);
        __builtin_prefetch(y + begin + kAhead + line);
        __builtin_prefetch(z + begin + kAhead + line);
      }
    // A constant trip count for full blocks lets the compiler unroll the vector loop.
    const unsigned found = len == kBlock ? block_hits(x + begin, y + begin, z + begin, kBlock, b)
                                         : block_hits(x + begin, y + begin, z + begin, len, b);
    if (found == 0) continue;
    for (std::size_t i = begin; i < begin + len; ++i)
      if (in_ball(x[i], y[i], z[i], b.cx, b.cy, b.cz, b.r2)) on_hit(i);
  }
}

}  // namespace

__attribute__((target_clones("avx2", "default"))) void append_ball_hits(
    std::span<const float> x, std::span<const float> y, std::span<const float> z, const Ball& ball,
    std::vector<std::uint32_t>& hits) {
  for_each_hit(x, y, z, ball,
               [&](std::size_t i) { hits.push_back(static_cast<std::uint32_t>(i)); });
}

__attribute__((target_clones("avx2", "default"))) void add_ball_sum(
    std::span<const float> x, std::span<const float> y, std::span<const float> z,
    std::span<const std::uint32_t> weights, const Ball& ball, PointSum& sum) {
  for_each_hit(x, y, z, ball,
               [&](std::size_t i) { sum.add(x[i], y[i], z[i], weights.empty() ? 1 : weights[i]); });
}

namespace {

std::uint32_t bits(float v) {
  std::uint32_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

// The largest |v| of the spans, as float bits compared as integers (|v| bits order like |v|,
// NaN above everything): an integer max vectorises where a float one may not.
inline std::uint32_t max_abs_bits(std::span<const float> v) {
  std::uint32_t m = 0;
  for (const float f : v) {
    const std::uint32_t b = bits(f) & 0x7fffffffu;
    m = b > m ? b : m;
  }
  return m;
}

}  // namespace

__attribute__((target_clones("avx2", "default"))) void cell_buckets(
    std::span<const float> x, std::span<const float> y, std::span<const float> z, float inv_cell,
    std::uint32_t mask, std::uint32_t* bucket) {
  const std::size_t n = x.size();
  // The clamps of cell_coord() stop the vectoriser (float compares may trap), so points whose
  // cells are far from the clamp (|v * inv_cell| < 2^29, the case of every recording) take a
  // loop without them; it computes the same cells.
  const float safe = static_cast<float>(1 << 29) / inv_cell;
  const std::uint32_t largest = std::max({max_abs_bits(x), max_abs_bits(y), max_abs_bits(z)});
  if (largest <= bits(safe)) {
    const auto coord = [inv_cell](float v) {
      const float t = v * inv_cell;
      const auto i = static_cast<std::int32_t>(t);
      return i - (static_cast<float>(i) > t ? 1 : 0);
    };
    for (std::size_t i = 0; i < n; ++i)
      bucket[i] = cell_bucket(coord(x[i]), coord(y[i]), coord(z[i]), mask);
    return;
  }
  for (std::size_t i = 0; i < n; ++i)
    bucket[i] = cell_bucket(cell_coord(x[i], inv_cell), cell_coord(y[i], inv_cell),
                            cell_coord(z[i], inv_cell), mask);
}

}  // namespace uavtrack
