// A PCL VoxelGrid-downsampled window (approximate): the window's points are replaced by one
// centroid per leaf of `voxelgrid_leaf_m`, and a query is a vectorised linear pass over the
// centroids (kernel.cpp). Rebuilt every frame: VoxelGrid has no incremental form.
//
// Each centroid is weighted by the number of points it replaces, so the mean of the centroids
// found is the exact mean of the points of the leaves found. PCL does not return those counts;
// they are recovered from its documented order: output centroids are sorted by leaf index
// i + j*dx + k*dx*dy, i.e. by the grid coordinates (k, j, i) that getGridCoordinates() returns.
//
// Error: a centroid lies in its leaf, so within d = sqrt(3) * leaf of each of its points; all
// points within R - d are found, none beyond R + d, and a target whose points all lie within
// R - d (with nothing else within R + d) gives its exact mean.
#include <pcl/common/common.h>
#include <pcl/filters/voxel_grid.h>

#include <boost/sort/spreadsort/integer_sort.hpp>
#include <cmath>

#include "backend_entry.hpp"
#include "kernel.hpp"
#include "pcl_cloud.hpp"
#include "pcl_voxelgrid_common.hpp"

namespace uavtrack {
namespace {

class PclVoxelGridSearch final : public WindowSearch {
 public:
  explicit PclVoxelGridSearch(const PclVoxelgridParams& p)
      : leaf_(static_cast<float>(p.voxelgrid_leaf_m)) {}

  std::string_view name() const override { return "pcl-voxelgrid"; }
  bool exact() const override { return false; }

  void build() override {
    cloud_.assign(window_);
    x_.clear();
    y_.clear();
    z_.clear();
    weights_.clear();
    if (cloud_.empty()) return;
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    const float leaf = leaf_for(*cloud_.cloud());
    grid.setLeafSize(leaf, leaf, leaf);
    grid.setInputCloud(cloud_.cloud());
    pcl::PointCloud<pcl::PointXYZ> centroids;
    grid.filter(centroids);
    for (const auto& p : centroids.points) {
      x_.push_back(p.x);
      y_.push_back(p.y);
      z_.push_back(p.z);
    }
    weights_ = leaf_counts(grid);
    if (weights_.size() != centroids.size()) {
      // VoxelGrid passes the cloud through unchanged when its leaf index would overflow int32
      // (a tiny leaf over a large window): then every point is its own centroid.
      if (centroids.size() != cloud_.cloud()->size())
        throw std::logic_error("pcl-voxelgrid: VoxelGrid output does not match its leaves");
      weights_.assign(centroids.size(), 1);
    }
  }

  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    PointSum sum;
    add_ball_sum(x_, y_, z_, weights_, make_ball(c, radius), sum);
    return sum;
  }

  std::vector<PointRef> radius_points(const Eigen::Vector3f&, float) const override {
    throw std::logic_error("pcl-voxelgrid is approximate: it keeps leaf centroids, not points");
  }

  std::size_t memory_bytes() const override {
    return sizeof(*this) + window_.memory_bytes() + cloud_.memory_bytes() +
           (x_.capacity() + y_.capacity() + z_.capacity()) * sizeof(float) +
           weights_.capacity() * sizeof(std::uint32_t);
  }

 private:
  /// The leaf for this window (voxelgrid_leaf).
  float leaf_for(const pcl::PointCloud<pcl::PointXYZ>& cloud) const {
    pcl::PointXYZ lo, hi;
    pcl::getMinMax3D(cloud, lo, hi);
    const float l[3] = {lo.x, lo.y, lo.z}, h[3] = {hi.x, hi.y, hi.z};
    return voxelgrid_leaf(leaf_, l, h);
  }

  /// Points per occupied leaf, in VoxelGrid's output order: the leaf indices computed as
  /// VoxelGrid computes them (grid coordinates minus the box's minimum, dotted with the
  /// division multipliers), radix-sorted as VoxelGrid sorts them, counted per run.
  std::vector<std::uint32_t> leaf_counts(const pcl::VoxelGrid<pcl::PointXYZ>& grid) const {
    const Eigen::Vector3i lo = grid.getMinBoxCoordinates();
    const Eigen::Vector3i mul = grid.getDivisionMultiplier();
    std::vector<std::uint32_t> leaves;
    leaves.reserve(cloud_.cloud()->size());
    for (const auto& p : cloud_.cloud()->points)
      leaves.push_back(
          static_cast<std::uint32_t>((grid.getGridCoordinates(p.x, p.y, p.z) - lo).dot(mul)));
    boost::sort::spreadsort::integer_sort(leaves.begin(), leaves.end());
    std::vector<std::uint32_t> counts;
    for (std::size_t i = 0; i < leaves.size(); ++i) {
      if (i == 0 || leaves[i] != leaves[i - 1])
        counts.push_back(1);
      else
        ++counts.back();
    }
    return counts;
  }

  float leaf_;
  WindowCloud cloud_;
  std::vector<float> x_, y_, z_;  // centroids (SoA, for the kernel)
  std::vector<std::uint32_t> weights_;
};

}  // namespace

extern constinit const SearchBackendEntry kPclVoxelgridBackend =
    backend_entry<PclVoxelGridSearch, PclVoxelgridParams>("pcl-voxelgrid", false,
                                                          &make_pcl_voxelgrid_fast);

}  // namespace uavtrack
