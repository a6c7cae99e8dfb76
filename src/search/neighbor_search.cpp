#include <array>

#include "backends.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace {

struct Backend {
  const char* name;
  std::unique_ptr<NeighborSearch> (*make)(const SearchParams&);
};

constexpr std::array kBackends{
    Backend{"brute", &make_brute_search},
    Backend{"pcl-kdtree", &make_pcl_kdtree_search},
    Backend{"nanoflann", &make_nanoflann_search},
    Backend{"pcl-octree", &make_pcl_octree_search},
    Backend{"octomap", &make_octomap_search},
    Backend{"voxel-hash", &make_voxel_hash_search},
    Backend{"pcl-voxelgrid", &make_pcl_voxelgrid_search},
};

}  // namespace

std::vector<std::string> search_backend_names() {
  std::vector<std::string> names;
  for (const Backend& b : kBackends) names.emplace_back(b.name);
  return names;
}

std::unique_ptr<NeighborSearch> make_search(std::string_view name, const SearchParams& params) {
  for (const Backend& b : kBackends)
    if (name == b.name) return b.make(params);
  std::string known;
  for (const Backend& b : kBackends) known += std::string(known.empty() ? "" : ", ") + b.name;
  throw UsageError("unknown search backend '" + std::string(name) + "' (known: " + known + ")");
}

}  // namespace uavtrack
