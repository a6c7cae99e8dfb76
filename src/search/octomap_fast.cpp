// The octomap backend's fast path (SearchBackendEntry::make_fast): the backend's radius_sum(),
// bit for bit, from the window's points, with no tree to build or update.
//
// Why it is the same: the backend's answer depends on the window's points only. A leaf's count
// is the number of window points whose key (OcTree::coordToKeyChecked) is the leaf's: whole
// numbers added and subtracted in the float log-odds, exact below 2^24 points per leaf. A query
// sums the full-depth leaves with keys inside the box [key(c - r), key(c + r)] (KeyBox) whose
// centre (OcTree::keyToCoord) passes in_ball(), each weighted by its count, in fixed point, so
// the order leaves are visited in cannot change the sum. Every point of such a leaf is within
// h = sqrt(3)/2 * resolution of the leaf's centre, hence within r + h of c: one brute-force pass
// with a radius of r + resolution (plus float slack) finds them all; the same OctoMap functions
// give them the same keys and centres, and the same box and ball tests select the same leaves.
#include <algorithm>
#include <cmath>
#include <vector>

#include "exact_search.hpp"
#include "kernel.hpp"
#include "octomap_common.hpp"
#include "window.hpp"

namespace uavtrack {
namespace {

class OctomapFastSearch final : public WindowSearch {
 public:
  // The tree stays empty: it is OctoMap's key and centre arithmetic for this resolution.
  explicit OctomapFastSearch(const OctomapParams& p) : tree_(p.octomap_resolution_m) {}

  std::string_view name() const override { return "octomap"; }
  bool exact() const override { return false; }
  void build() override {}

  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    PointSum sum;
    if (std::isnan(radius) || !c.allFinite()) return sum;
    const double r = std::abs(static_cast<double>(radius));
    const KeyBox box(tree_, c, r);
    const std::vector<std::uint64_t> keys = leaf_keys(c, r, box);
    const float r2 = radius * radius;
    const unsigned depth = tree_.getTreeDepth();
    for (std::size_t i = 0, next = 0; i < keys.size(); i = next) {
      while (next < keys.size() && keys[next] == keys[i]) ++next;
      const octomap::point3d p = tree_.keyToCoord(unpack(keys[i]), depth);
      if (in_ball(p.x(), p.y(), p.z(), c.x(), c.y(), c.z(), r2))
        sum.add(p.x(), p.y(), p.z(), next - i);
    }
    return sum;
  }

  std::vector<PointRef> radius_points(const Eigen::Vector3f&, float) const override {
    throw std::logic_error("octomap is approximate: it keeps counts per leaf, not points");
  }

  std::size_t memory_bytes() const override { return sizeof(*this) + window_.memory_bytes(); }

 private:
  /// The keys, sorted, of every window point near enough to count in a leaf the query takes
  /// (one entry per point), inside the query's key box.
  std::vector<std::uint64_t> leaf_keys(const Eigen::Vector3f& c, double r,
                                       const KeyBox& box) const {
    const auto reach = static_cast<float>(r + tree_.getResolution());
    const float rc = candidate_radius(reach, magnitude(c));
    std::vector<std::uint64_t> keys;
    std::vector<std::uint32_t> hits;
    octomap::OcTreeKey k;
    for (const ScanView& s : window_) {
      hits.clear();
      append_ball_hits(s.x, s.y, s.z, make_ball(c, rc), hits);
      for (const std::uint32_t i : hits)
        if (tree_.coordToKeyChecked(s.x[i], s.y[i], s.z[i], k) && box.contains(k))
          keys.push_back(pack(k));
    }
    std::sort(keys.begin(), keys.end());
    return keys;
  }

  octomap::OcTree tree_;
};

}  // namespace

std::unique_ptr<NeighborSearch> make_octomap_fast(const SearchParams& params) {
  return std::make_unique<OctomapFastSearch>(params.get<OctomapParams>());
}

}  // namespace uavtrack
