#pragma once
// What the pcl-voxelgrid backend (pcl_voxelgrid.cpp) and its fast path
// (pcl_voxelgrid_fast.cpp) share: the parameters (the same struct, so both read it from
// SearchParams) and the leaf a frame uses.
#include <cmath>
#include <memory>

#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

struct PclVoxelgridParams {
  double voxelgrid_leaf_m = 0.05;
};

template <class V, json_io::Either<PclVoxelgridParams> S>
void fields(V& v, S& p) {
  v("voxelgrid_leaf_m", p.voxelgrid_leaf_m, json_io::positive);
}

/// VoxelGrid indexes leaves with int32 and passes the cloud through unfiltered (with a
/// console warning) when the window's bounding box [lo, hi] holds more leaves than that — e.g.
/// a 5 cm leaf over a 260 m field with no-return points at the origin. Such a frame gets the
/// smallest leaf that fits instead, so the backend always downsamples (its error bound grows
/// with it).
inline float voxelgrid_leaf(float leaf, const float lo[3], const float hi[3]) {
  const double cells = (double(hi[0] - lo[0]) / leaf + 1) * (double(hi[1] - lo[1]) / leaf + 1) *
                       (double(hi[2] - lo[2]) / leaf + 1);
  constexpr double kMaxCells = 1 << 30;  // half of int32's range: margin for rounding
  if (cells <= kMaxCells) return leaf;
  return static_cast<float>(leaf * std::cbrt(cells / kMaxCells) * 1.01);
}

/// The backend's fast path (pcl_voxelgrid_fast.cpp): VoxelGrid's sort, centroids only where a
/// query looks.
std::unique_ptr<NeighborSearch> make_pcl_voxelgrid_fast(const SearchParams& params);

}  // namespace uavtrack
