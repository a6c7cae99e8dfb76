#pragma once
// The background model's octomap store (BackgroundConfig::store = octomap): the occupancy of the
// scene voxels in an octomap::OcTree, lowered by free-space rays, so that what moves away is
// cleared from the scene.
//
// The background model's voxel set stays the index every return goes through: one hash probe
// per return, where an OcTree descent costs 120-180 ns (measured on a hall-like map), i.e. 2.6-3.9
// s for the 21.6 M returns of a 90 s Horizon recording against a budget of 1 s for all of the
// tracking. The tree holds what the set cannot: how likely a scene voxel still is occupied once
// rays have passed through it (OctoMap's log-odds sensor model, clamped). A scene voxel without
// a leaf is at the clamping maximum, as a voxel just learned is; leaves exist only for the voxels
// free-space rays have reached (and stay, at a free value, once they cleared one).
#include <octomap/OcTree.h>

#include <Eigen/Core>
#include <cstdint>

#include "uavtrack/track/background.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack {

class OctomapScene {
 public:
  OctomapScene(double voxel_m, const OctomapSceneConfig& config);

  const OctomapSceneConfig& config() const { return config_; }

  /// Calls cell(i, j, k) for every voxel (background.hpp's integer cells) the segment crosses,
  /// from `from`'s on, `to`'s excluded. Nothing when an end is outside OctoMap's key range.
  template <class F>
  void for_each_cell(const Eigen::Vector3f& from, const Eigen::Vector3f& to, F&& cell) {
    if (!in_range(from) || !in_range(to)) return;
    tree_.computeRayKeys({from.x(), from.y(), from.z()}, {to.x(), to.y(), to.z()}, ray_);
    for (const octomap::OcTreeKey& key : ray_)
      cell(std::int64_t{key[0]} - kOffset, std::int64_t{key[1]} - kOffset,
           std::int64_t{key[2]} - kOffset);
  }

  /// A free-space ray crossed scene voxel (i, j, k): true when it is now more likely free than
  /// occupied (the voxel leaves the scene).
  bool miss(std::int64_t i, std::int64_t j, std::int64_t k);
  /// A return in scene voxel (i, j, k): its occupancy rises again (up to the clamp).
  void hit(std::int64_t i, std::int64_t j, std::int64_t k);

  std::size_t leaves() const { return tree_.size() == 0 ? 0 : tree_.getNumLeafNodes(); }

 private:
  static constexpr std::int64_t kOffset = 32768;  // OctoMap's key of cell 0 (tree depth 16)

  bool in_range(const Eigen::Vector3f& p) const;
  octomap::OcTreeNode* scene_leaf(const octomap::OcTreeKey& key);
  static bool key_of(std::int64_t i, std::int64_t j, std::int64_t k, octomap::OcTreeKey& key);

  OctomapSceneConfig config_;
  double voxel_m_;
  octomap::OcTree tree_;
  octomap::KeyRay ray_;
};

}  // namespace uavtrack
