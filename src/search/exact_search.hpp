#pragma once
// The common half of every tree- or grid-based exact backend. A backend only collects candidate
// points with candidate_radius() (a slightly larger ball, so the library's own rounding and
// boundary convention cannot lose a point); the final test is always the canonical in_ball(),
// here, so every exact backend returns exactly the brute-force set.
#include <algorithm>
#include <cmath>
#include <vector>

#include "uavtrack/search/neighbor_search.hpp"
#include "window.hpp"

namespace uavtrack {

/// A radius at least as large as any library needs to report every point with
/// in_ball(p, c, radius * radius). The relative term covers float rounding of distances in
/// float kd-trees (a few ulp, well under 1e-4); the absolute term covers voxel centres that a
/// library rounds to float (PCL's octree): half an ulp of the largest coordinate involved.
/// `scale` is that largest coordinate magnitude (window and centre).
inline float candidate_radius(float radius, float scale) {
  const float r = std::abs(radius);  // in_ball squares the radius: -r is r
  return r * (1.0f + 1e-4f) + 1e-5f * (1.0f + scale);
}

/// Largest coordinate magnitude of a centre, for candidate_radius().
inline float magnitude(const Eigen::Vector3f& v) {
  return v.cwiseAbs().maxCoeff();
}

class ExactSearch : public NeighborSearch {
 public:
  bool exact() const final { return true; }
  std::size_t window_scans() const final { return window_.size(); }
  // Backends that mirror the window in their own structures extend these.
  void clear() override { window_.clear(); }
  void add_scan(const ScanView& scan) override { window_.add(scan); }
  void evict_oldest() override { window_.evict_oldest(); }

  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    PointSum sum;
    const float r2 = radius * radius;
    const ScanView* s = nullptr;
    std::uint32_t scan = 0;
    for (const PointRef& p : collect(c, radius)) {
      if (!s || p.scan != scan) s = &window_[scan = p.scan];  // candidates come scan by scan
      const float x = s->x[p.index], y = s->y[p.index], z = s->z[p.index];
      if (in_ball(x, y, z, c.x(), c.y(), c.z(), r2)) sum.add(x, y, z);
    }
    return sum;
  }

  std::vector<PointRef> radius_points(const Eigen::Vector3f& c, float radius) const final {
    std::vector<PointRef> found = collect(c, radius);
    const float r2 = radius * radius;
    std::erase_if(found, [&](const PointRef& p) {
      const ScanView& s = window_[p.scan];
      return !in_ball(s.x[p.index], s.y[p.index], s.z[p.index], c.x(), c.y(), c.z(), r2);
    });
    std::sort(found.begin(), found.end());
    return found;
  }

 protected:
  /// Every window point within `radius` of `c` by in_ball(), and possibly a few more; each once.
  virtual std::vector<PointRef> candidates(const Eigen::Vector3f& c, float radius) const = 0;

  ScanWindow window_;

 private:
  // Cases no library need see: a NaN radius matches nothing under in_ball(), and a centre that
  // is not finite is decided by in_ball() over every point, as brute force does.
  std::vector<PointRef> collect(const Eigen::Vector3f& c, float radius) const {
    std::vector<PointRef> all;
    if (std::isnan(radius)) return all;
    if (c.allFinite()) return candidates(c, radius);
    for (std::uint32_t k = 0; k < window_.size(); ++k)
      for (std::uint32_t i = 0; i < window_[k].size(); ++i) all.push_back({k, i});
    return all;
  }
};

}  // namespace uavtrack
