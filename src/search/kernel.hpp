#pragma once
// The brute-force inner loop, shared by every backend that scans a span of SoA floats (brute,
// and pcl-voxelgrid over its centroids). A first SIMD pass tests blocks of points with the exact
// in_ball() arithmetic and skips blocks without a hit; the few blocks with hits are re-tested
// point by point. Hits are rare (a UAV among a whole scene), so the second pass costs nothing.
#include <cstdint>
#include <span>
#include <vector>

#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

struct Ball {
  float cx = 0, cy = 0, cz = 0, r2 = 0;
};

inline Ball make_ball(const Eigen::Vector3f& centre, float radius) {
  return {centre.x(), centre.y(), centre.z(), radius * radius};
}

/// Appends to `hits` the indices i of the points (x[i], y[i], z[i]) inside `ball`, ascending.
void append_ball_hits(std::span<const float> x, std::span<const float> y, std::span<const float> z,
                      const Ball& ball, std::vector<std::uint32_t>& hits);

/// Adds the points inside `ball` to `sum`, each with weight 1 (or weights[i] when not empty).
void add_ball_sum(std::span<const float> x, std::span<const float> y, std::span<const float> z,
                  std::span<const std::uint32_t> weights, const Ball& ball, PointSum& sum);

/// The voxel-hash grid's cell coordinate: floor(v * inv_cell), clamped to +-2^30 (so tiny cells
/// cannot overflow; clamping only merges far cells). Monotone in v, in float.
inline std::int32_t cell_coord(float v, float inv_cell) {
  constexpr float kLimit = 1 << 30;
  float t = v * inv_cell;
  t = t < -kLimit ? -kLimit : t;
  t = t > kLimit ? kLimit : t;
  const auto i = static_cast<std::int32_t>(t);
  return i - (static_cast<float>(i) > t);  // floor, branch-free
}

/// The hash of a row of cells (y, z): the spatial hash of Teschner et al. (2003) with a
/// multiplicative mix.
inline std::uint32_t row_hash(std::int32_t y, std::int32_t z) {
  const std::uint32_t h = (std::uint32_t(y) * 19349663u) ^ (std::uint32_t(z) * 83492791u);
  return (h * 0x9E3779B1u) >> 7 ^ h;
}

/// A cell's bucket: its row's hash plus x, so that the cells of a row that a query ball meets
/// are consecutive buckets, one run of points in a grid grouped by bucket.
inline std::uint32_t cell_bucket(std::int32_t x, std::int32_t y, std::int32_t z,
                                 std::uint32_t mask) {
  return (row_hash(y, z) + std::uint32_t(x)) & mask;
}

/// bucket[i] = the hash bucket of point i's cell, for every point (vectorised).
void cell_buckets(std::span<const float> x, std::span<const float> y, std::span<const float> z,
                  float inv_cell, std::uint32_t mask, std::uint32_t* bucket);

}  // namespace uavtrack
