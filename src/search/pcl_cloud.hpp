#pragma once
// The window copied into a PCL cloud: PCL's searches need their own pcl::PointCloud. Private to
// the PCL backends' .cpp files, so PCL headers never reach the public interface.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "uavtrack/search/neighbor_search.hpp"
#include "window.hpp"

namespace uavtrack {

class WindowCloud {
 public:
  WindowCloud() : cloud_(new pcl::PointCloud<pcl::PointXYZ>) {}

  void assign(const ScanWindow& window) {
    auto& points = cloud_->points;
    points.clear();
    points.reserve(window.point_count());
    offsets_.assign(1, 0);
    scale_ = 0;
    for (const ScanView& s : window) {
      for (std::size_t i = 0; i < s.size(); ++i) {
        points.emplace_back(s.x[i], s.y[i], s.z[i]);
        scale_ = std::max({scale_, std::abs(s.x[i]), std::abs(s.y[i]), std::abs(s.z[i])});
      }
      offsets_.push_back(static_cast<std::uint32_t>(points.size()));
    }
    cloud_->width = static_cast<std::uint32_t>(points.size());
    cloud_->height = 1;
    cloud_->is_dense = true;  // recordings hold finite coordinates only
  }

  const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud() const { return cloud_; }
  bool empty() const { return cloud_->empty(); }
  /// Largest coordinate magnitude, for candidate_radius().
  float scale() const { return scale_; }

  /// The window point behind cloud index `i`.
  PointRef ref(std::uint32_t i) const {
    const auto scan = std::upper_bound(offsets_.begin(), offsets_.end(), i) - offsets_.begin() - 1;
    return {static_cast<std::uint32_t>(scan), i - offsets_[scan]};
  }

  std::size_t memory_bytes() const {
    return cloud_->points.capacity() * sizeof(pcl::PointXYZ) +
           offsets_.capacity() * sizeof(std::uint32_t);
  }

 private:
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud_;
  std::vector<std::uint32_t> offsets_;  // first cloud index of each scan, then the total
  float scale_ = 0;
};

}  // namespace uavtrack
