// What the paper's authors do: copy the window into a PCL cloud and rebuild KdTreeFLANN every
// frame, sliding or not.
//
// Boundary: PCL hands FLANN the squared radius as float and FLANN keeps points with
// dist < radius^2 (strict), distances summed in float. Asking for candidate_radius() (a relative
// 1e-4 more) keeps every point with in_ball() <= r^2, whatever FLANN's rounding or its strict
// comparison; ExactSearch then applies in_ball() itself.
#include <pcl/kdtree/kdtree_flann.h>

#include "backend_entry.hpp"
#include "exact_search.hpp"
#include "pcl_cloud.hpp"

namespace uavtrack {
namespace {

class PclKdTreeSearch final : public ExactSearch {
 public:
  PclKdTreeSearch() { tree_.setSortedResults(false); }  // ExactSearch sorts by point instead

  std::string_view name() const override { return "pcl-kdtree"; }

  void build() override {
    cloud_.assign(window_);
    if (!cloud_.empty()) tree_.setInputCloud(cloud_.cloud());  // FLANN rejects empty clouds
  }

  std::size_t memory_bytes() const override {
    // KdTreeFLANN keeps a float copy of the cloud and an index map; FLANN its permutation and
    // about 2n/leaf nodes of ~40 bytes (PCL's leaf size is 15).
    const std::size_t n = cloud_.cloud()->size();
    return sizeof(*this) + cloud_.memory_bytes() + n * (3 * sizeof(float) + 2 * sizeof(int)) +
           (2 * n / 15 + 1) * 40;
  }

 protected:
  std::vector<PointRef> candidates(const Eigen::Vector3f& c, float radius) const override {
    std::vector<PointRef> out;
    if (cloud_.empty()) return out;
    pcl::Indices indices;
    std::vector<float> sqr_distances;
    const double r = candidate_radius(radius, std::max(cloud_.scale(), magnitude(c)));
    tree_.radiusSearch(pcl::PointXYZ(c.x(), c.y(), c.z()), r, indices, sqr_distances);
    out.reserve(indices.size());
    for (const auto i : indices) out.push_back(cloud_.ref(static_cast<std::uint32_t>(i)));
    return out;
  }

 private:
  WindowCloud cloud_;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
};

}  // namespace

extern constinit const SearchBackendEntry kPclKdtreeBackend =
    backend_entry<PclKdTreeSearch>("pcl-kdtree", true);

}  // namespace uavtrack
