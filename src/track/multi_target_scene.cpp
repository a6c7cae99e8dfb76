#include "multi_target_scene.hpp"

#include <algorithm>
#include <cmath>

namespace uavtrack::detail {
namespace {

constexpr int kSurfaceVoxels = 3;
constexpr double kSurfaceMarginM = 0.3;
constexpr double kSurfaceMarginPerM = 0.03;  // sparser with range: the margin grows with it
constexpr double kWithinRatio = 0.5;         // the scene's mean offset, of the reach, for "within"

}  // namespace

void learn_around_tracks(BackgroundModel& scene, const ScanView& scan, double t,
                         std::span<const TrackGuard> guards, double guard_m, double own_radius_m,
                         bool at_once) {
  const double guard2 = guard_m * guard_m, own2 = own_radius_m * own_radius_m;
  const double at_start2 = std::pow(own_radius_m + kAtStartMarginM, 2);
  const auto tf = static_cast<float>(t);
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const Eigen::Vector3d p(scan.x[i], scan.y[i], scan.z[i]);
    // A target taking off before it is first seen must not be scene at once.
    bool now = at_once, guarded = false, beside_start = false;
    for (const TrackGuard& g : guards) {
      const double d2 = (p - g.centre).squaredNorm();
      if (d2 >= guard2) continue;
      if (g.at_start) {
        if (d2 < at_start2) guarded = true;
        beside_start = true;
        continue;
      }
      if (!g.resting || d2 < own2) guarded = true;
      now = false;
    }
    if (guarded) continue;
    if (beside_start) now = true;
    if (now) {
      scene.mark_scene(scan.x[i], scan.y[i], scan.z[i], tf);
    } else {
      scene.observe(scan.x[i], scan.y[i], scan.z[i], tf);
    }
  }
}

SurfaceContact surface_contact(const Candidate& c, const BackgroundModel& scene, double voxel_m) {
  const double reach =
      c.radius_m + std::max(kSurfaceMarginM, kSurfaceMarginPerM * c.centroid.norm());
  const int cells = static_cast<int>(std::ceil(reach / voxel_m));
  int found = 0;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = -cells; i <= cells; ++i)
    for (int j = -cells; j <= cells; ++j)
      for (int k = -cells; k <= cells; ++k) {
        const Eigen::Vector3d offset = Eigen::Vector3d(i, j, k) * voxel_m;
        if (offset.norm() > reach) continue;
        const Eigen::Vector3f p = (c.centroid + offset).cast<float>();
        if (scene.is_scene_voxel(p.x(), p.y(), p.z())) {
          ++found;
          sum += offset;
        }
      }
  if (found < kSurfaceVoxels) return SurfaceContact::none;
  // Scene all round it (the mean offset small) is the surface's own; scene on one side is a
  // surface the cluster is beside.
  return (sum / found).norm() < kWithinRatio * reach ? SurfaceContact::within
                                                     : SurfaceContact::beside;
}

bool in_scene_surface(const Candidate& c, const BackgroundModel& scene, double voxel_m) {
  return surface_contact(c, scene, voxel_m) != SurfaceContact::none;
}

}  // namespace uavtrack::detail
