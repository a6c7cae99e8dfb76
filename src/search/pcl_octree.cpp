// PCL's OctreePointCloudSearch over a copy of the window, rebuilt every frame (PCL's octree
// holds point indices into one cloud, so it cannot follow a window that slides).
//
// Boundary: PCL keeps points with squared_dist <= radius^2 (float distance, double radius) and
// prunes voxels by the distance of their centre, rounded to float. candidate_radius() covers
// both: its relative term the float distances, its absolute term (1e-5 of the largest
// coordinate, ~100x half a float ulp) the rounded voxel centres. ExactSearch applies in_ball().
#include <pcl/octree/octree_search.h>

#include "backend_entry.hpp"
#include "exact_search.hpp"
#include "pcl_cloud.hpp"

namespace uavtrack {
namespace {

struct PclOctreeParams {
  double octree_resolution_m = 0.1;
};

template <class V, json_io::Either<PclOctreeParams> S>
void fields(V& v, S& p) {
  v("octree_resolution_m", p.octree_resolution_m, json_io::positive);
}

using Octree = pcl::octree::OctreePointCloudSearch<pcl::PointXYZ>;

class PclOctreeSearch final : public ExactSearch {
 public:
  explicit PclOctreeSearch(const PclOctreeParams& p) : resolution_(p.octree_resolution_m) {}

  std::string_view name() const override { return "pcl-octree"; }

  void build() override {
    cloud_.assign(window_);
    // A fresh octree each frame: an old one keeps (and only ever grows) its bounding box.
    octree_.reset();
    if (cloud_.empty()) return;
    octree_ = std::make_unique<Octree>(resolution_);
    octree_->setInputCloud(cloud_.cloud());
    octree_->addPointsFromInputCloud();
  }

  std::size_t memory_bytes() const override {
    std::size_t bytes = sizeof(*this) + cloud_.memory_bytes();
    if (octree_) {
      // Each leaf holds a std::vector of indices; branches have 8 child pointers.
      bytes += octree_->getLeafCount() * (sizeof(void*) + 3 * sizeof(void*) + 2 * sizeof(int)) +
               octree_->getBranchCount() * (8 * sizeof(void*) + sizeof(void*)) +
               cloud_.cloud()->size() * sizeof(int);
    }
    return bytes;
  }

 protected:
  std::vector<PointRef> candidates(const Eigen::Vector3f& c, float radius) const override {
    std::vector<PointRef> out;
    if (!octree_) return out;
    pcl::Indices indices;
    std::vector<float> sqr_distances;
    const double r = candidate_radius(radius, std::max(cloud_.scale(), magnitude(c)));
    octree_->radiusSearch(pcl::PointXYZ(c.x(), c.y(), c.z()), r, indices, sqr_distances);
    out.reserve(indices.size());
    for (const auto i : indices) out.push_back(cloud_.ref(static_cast<std::uint32_t>(i)));
    return out;
  }

 private:
  double resolution_;
  WindowCloud cloud_;
  std::unique_ptr<Octree> octree_;
};

}  // namespace

extern constinit const SearchBackendEntry kPclOctreeBackend =
    backend_entry<PclOctreeSearch, PclOctreeParams>("pcl-octree", true);

}  // namespace uavtrack
