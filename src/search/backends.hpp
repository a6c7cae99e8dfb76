#pragma once
// Factories of the backends, one per file; neighbor_search.cpp maps names to them.
#include <cmath>
#include <memory>
#include <string>

#include "uavtrack/core/error.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

std::unique_ptr<NeighborSearch> make_brute_search(const SearchParams& params);
std::unique_ptr<NeighborSearch> make_pcl_kdtree_search(const SearchParams& params);
std::unique_ptr<NeighborSearch> make_nanoflann_search(const SearchParams& params);
std::unique_ptr<NeighborSearch> make_pcl_octree_search(const SearchParams& params);
std::unique_ptr<NeighborSearch> make_octomap_search(const SearchParams& params);
std::unique_ptr<NeighborSearch> make_voxel_hash_search(const SearchParams& params);
std::unique_ptr<NeighborSearch> make_pcl_voxelgrid_search(const SearchParams& params);

/// A resolution, cell or leaf size: finite and > 0, else a UsageError naming the parameter.
inline void require_positive(double value, const char* parameter) {
  if (!(std::isfinite(value) && value > 0))
    throw UsageError(std::string("search parameter ") + parameter + " must be > 0 (got " +
                     std::to_string(value) + ")");
}

}  // namespace uavtrack
