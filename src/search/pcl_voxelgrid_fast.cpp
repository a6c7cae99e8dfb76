// The pcl-voxelgrid backend's fast path (SearchBackendEntry::make_fast): the backend's
// radius_sum(), bit for bit, without computing the centroids no query looks at.
//
// Why it is the same: VoxelGrid (PCL 1.13, filters/impl/voxel_grid.hpp) bins every point by
// floor(x / leaf) on each axis, so a leaf's points do not depend on the rest of the window, but
// the ORDER in which it sums them does: it sorts (leaf index, point) pairs by leaf index with
// boost's integer_sort, which is not stable, and float addition is not associative. So build()
// repeats VoxelGrid's steps up to and including that sort, with the same arithmetic, over the
// same sequence: the window's points in the order WindowCloud copies them, the bounding box,
// the leaf (voxelgrid_leaf), 1 / leaf in float, the box's minimum leaf, the leaf index of each
// point and the same integer_sort call on pairs that compare by leaf index alone. The sort's
// permutation depends only on that sequence of indices, so every leaf's points come out in
// VoxelGrid's order. What it skips is the rest: the copy into a PCL cloud, the centroid of every
// leaf and the backend's second pass recounting the leaves. A query finds the leaves near the
// ball (those with a point within r + 2 leaves + the centroid's rounding bound, see reach()),
// and sums each leaf's points as VoxelGrid's AccumulatorXYZ does (from zero, in sorted order,
// then divided by the count); the same in_ball() test on that centroid and the fixed-point sum,
// which does not depend on the order leaves are visited in, give the backend's answer.
#include <boost/sort/spreadsort/integer_sort.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "exact_search.hpp"
#include "kernel.hpp"
#include "pcl_voxelgrid_common.hpp"
#include "window.hpp"

namespace uavtrack {
namespace {

/// VoxelGrid's cloud_point_index_idx: compared by leaf index only.
struct LeafPoint {
  unsigned int idx;
  unsigned int point;  // in window order
  bool operator<(const LeafPoint& p) const { return idx < p.idx; }
};

/// A frame's leaf indexing, as VoxelGrid::applyFilter computes it.
struct Layout {
  float inv = 0;  // VoxelGrid::setLeafSize: 1 / leaf, in float
  int min_b[3] = {0, 0, 0};
  int mul[3] = {0, 0, 0};

  unsigned index(float x, float y, float z) const {
    const int i = static_cast<int>(std::floor(x * inv) - static_cast<float>(min_b[0]));
    const int j = static_cast<int>(std::floor(y * inv) - static_cast<float>(min_b[1]));
    const int k = static_cast<int>(std::floor(z * inv) - static_cast<float>(min_b[2]));
    return static_cast<unsigned>(i * mul[0] + j * mul[1] + k * mul[2]);
  }
};

class PclVoxelGridFastSearch final : public WindowSearch {
 public:
  explicit PclVoxelGridFastSearch(const PclVoxelgridParams& p)
      : leaf_(static_cast<float>(p.voxelgrid_leaf_m)) {}

  std::string_view name() const override { return "pcl-voxelgrid"; }
  bool exact() const override { return false; }

  void build() override {
    sorted_.clear();
    passthrough_ = false;
    offsets_.assign(1, 0);
    for (const ScanView& s : window_)
      offsets_.push_back(offsets_.back() + static_cast<std::uint32_t>(s.size()));
    if (offsets_.back() == 0) return;
    if (!layout()) {  // VoxelGrid would pass the cloud through: every point its own centroid
      passthrough_ = true;
      return;
    }
    sorted_.reserve(offsets_.back());
    unsigned point = 0;
    for (const ScanView& s : window_)
      for (std::size_t i = 0; i < s.size(); ++i)
        sorted_.push_back({layout_.index(s.x[i], s.y[i], s.z[i]), point++});
    const auto shift = [](const LeafPoint& p, const unsigned offset) { return p.idx >> offset; };
    boost::sort::spreadsort::integer_sort(sorted_.begin(), sorted_.end(), shift);
    largest_leaf_ = 0;
    for (std::size_t i = 0, next = 0; i < sorted_.size(); i = next) {
      while (next < sorted_.size() && sorted_[next].idx == sorted_[i].idx) ++next;
      largest_leaf_ = std::max(largest_leaf_, next - i);
    }
  }

  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    PointSum sum;
    if (offsets_.back() == 0 || std::isnan(radius)) return sum;
    const Ball ball = make_ball(c, radius);
    if (passthrough_) {
      for (const ScanView& s : window_) add_ball_sum(s.x, s.y, s.z, {}, ball, sum);
      return sum;
    }
    for (const unsigned idx : leaves_near(c, radius)) {
      const auto [first, last] = std::equal_range(sorted_.begin(), sorted_.end(), LeafPoint{idx, 0});
      const Eigen::Vector3f p = centroid(first, last);
      if (in_ball(p.x(), p.y(), p.z(), ball.cx, ball.cy, ball.cz, ball.r2))
        sum.add(p.x(), p.y(), p.z(), static_cast<std::uint64_t>(last - first));
    }
    return sum;
  }

  std::vector<PointRef> radius_points(const Eigen::Vector3f&, float) const override {
    throw std::logic_error("pcl-voxelgrid is approximate: it keeps leaf centroids, not points");
  }

  std::size_t memory_bytes() const override {
    return sizeof(*this) + window_.memory_bytes() + sorted_.capacity() * sizeof(LeafPoint) +
           offsets_.capacity() * sizeof(std::uint32_t);
  }

 private:
  using Iter = std::vector<LeafPoint>::const_iterator;

  /// VoxelGrid's layout for this window; false where it would pass the cloud through.
  bool layout() {
    float lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::numeric_limits<float>::max();
      hi[a] = -std::numeric_limits<float>::max();
    }
    scale_ = 0;
    for (const ScanView& s : window_)
      for (std::size_t i = 0; i < s.size(); ++i) {
        const float p[3] = {s.x[i], s.y[i], s.z[i]};
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], p[a]);
          hi[a] = std::max(hi[a], p[a]);
          scale_ = std::max(scale_, std::abs(p[a]));
        }
      }
    leaf_used_ = voxelgrid_leaf(leaf_, lo, hi);
    layout_.inv = 1.0f / leaf_used_;
    std::int64_t cells = 1;
    for (int a = 0; a < 3; ++a) cells *= static_cast<std::int64_t>((hi[a] - lo[a]) * layout_.inv) + 1;
    if (cells > static_cast<std::int64_t>(std::numeric_limits<std::int32_t>::max())) return false;
    int div[3];
    for (int a = 0; a < 3; ++a) {
      layout_.min_b[a] = static_cast<int>(std::floor(lo[a] * layout_.inv));
      div[a] = static_cast<int>(std::floor(hi[a] * layout_.inv)) - layout_.min_b[a] + 1;
    }
    layout_.mul[0] = 1;
    layout_.mul[1] = div[0];
    layout_.mul[2] = div[0] * div[1];
    return true;
  }

  /// Far enough that every leaf whose centroid can pass in_ball(c, r) has a point within it:
  /// a leaf's points lie within sqrt(3) leaves of their exact mean, and the float centroid of n
  /// points is within (n + 1) * scale * 2^-24 of it on each axis (n additions and a division,
  /// each off by at most 2^-24 of a partial sum, itself at most n * scale).
  float reach(const Eigen::Vector3f& c, float radius) const {
    const double rounding = (static_cast<double>(largest_leaf_) + 1) * scale_ * 0x1p-22;
    const double r = std::abs(static_cast<double>(radius)) + 2.0 * leaf_used_ + rounding;
    return candidate_radius(static_cast<float>(r), std::max(scale_, magnitude(c)));
  }

  /// The leaf indices (sorted, each once) of the window points within reach(); every leaf when
  /// the centre is not finite (in_ball() then decides over every centroid, as in the backend).
  std::vector<unsigned> leaves_near(const Eigen::Vector3f& c, float radius) const {
    std::vector<unsigned> leaves;
    if (!c.allFinite()) {
      for (const LeafPoint& p : sorted_)
        if (leaves.empty() || leaves.back() != p.idx) leaves.push_back(p.idx);
      return leaves;
    }
    const Ball near = make_ball(c, reach(c, radius));
    std::vector<std::uint32_t> hits;
    for (const ScanView& s : window_) {
      hits.clear();
      append_ball_hits(s.x, s.y, s.z, near, hits);
      for (const std::uint32_t i : hits) leaves.push_back(layout_.index(s.x[i], s.y[i], s.z[i]));
    }
    std::sort(leaves.begin(), leaves.end());
    leaves.erase(std::unique(leaves.begin(), leaves.end()), leaves.end());
    return leaves;
  }

  /// VoxelGrid's centroid of a leaf (AccumulatorXYZ): summed from zero in sorted order, then
  /// divided by the count, in float.
  Eigen::Vector3f centroid(Iter first, Iter last) const {
    Eigen::Vector3f xyz = Eigen::Vector3f::Zero();
    for (Iter it = first; it != last; ++it) xyz += point(it->point);
    const auto n = static_cast<std::size_t>(last - first);
    return xyz / n;
  }

  Eigen::Vector3f point(std::uint32_t i) const {
    const auto scan = std::upper_bound(offsets_.begin(), offsets_.end(), i) - offsets_.begin() - 1;
    const ScanView& s = window_[static_cast<std::size_t>(scan)];
    const std::uint32_t k = i - offsets_[static_cast<std::size_t>(scan)];
    return {s.x[k], s.y[k], s.z[k]};
  }

  float leaf_;
  std::vector<std::uint32_t> offsets_{0};  // first point of each window scan, then the total
  std::vector<LeafPoint> sorted_;          // VoxelGrid's sorted index vector
  Layout layout_;
  float leaf_used_ = 0, scale_ = 0;
  std::size_t largest_leaf_ = 0;  // points in the fullest leaf
  bool passthrough_ = false;
};

}  // namespace

std::unique_ptr<NeighborSearch> make_pcl_voxelgrid_fast(const SearchParams& params) {
  return std::make_unique<PclVoxelGridFastSearch>(params.get<PclVoxelgridParams>());
}

}  // namespace uavtrack
