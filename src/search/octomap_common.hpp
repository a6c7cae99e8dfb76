#pragma once
// What the octomap backend (octomap.cpp) and its fast path (octomap_fast.cpp) share: the
// parameters (the same struct, so both read it from SearchParams), the packed leaf keys and the
// query's key box.
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>

#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

struct OctomapParams {
  double octomap_resolution_m = 0.1;
};

template <class V, json_io::Either<OctomapParams> S>
void fields(V& v, S& p) {
  v("octomap_resolution_m", p.octomap_resolution_m, json_io::positive);
}

inline std::uint64_t pack(const octomap::OcTreeKey& k) {
  return std::uint64_t(k[0]) << 32 | std::uint64_t(k[1]) << 16 | k[2];
}
inline octomap::OcTreeKey unpack(std::uint64_t p) {
  return {static_cast<octomap::key_type>(p >> 32), static_cast<octomap::key_type>(p >> 16),
          static_cast<octomap::key_type>(p)};
}

/// The key of coordinate v, clamped into OctoMap's range (a query box may reach beyond it).
inline octomap::key_type box_key(const octomap::OcTree& tree, double v) {
  const double scaled = std::floor(v * (1.0 / tree.getResolution())) + 32768.0;
  return static_cast<octomap::key_type>(std::clamp(scaled, 0.0, 65535.0));
}

/// The leaves a query (c, r) visits: keys in [lo, hi] on every axis.
struct KeyBox {
  octomap::OcTreeKey lo, hi;
  KeyBox(const octomap::OcTree& tree, const Eigen::Vector3f& c, double r)
      : lo{box_key(tree, c.x() - r), box_key(tree, c.y() - r), box_key(tree, c.z() - r)},
        hi{box_key(tree, c.x() + r), box_key(tree, c.y() + r), box_key(tree, c.z() + r)} {}
  bool contains(const octomap::OcTreeKey& k) const {
    for (unsigned a = 0; a < 3; ++a)
      if (k[a] < lo[a] || k[a] > hi[a]) return false;
    return true;
  }
};

/// The octomap backend's fast path (octomap_fast.cpp): its radius_sum() from the window's
/// points, no tree.
std::unique_ptr<NeighborSearch> make_octomap_fast(const SearchParams& params);

}  // namespace uavtrack
