// nanoflann kd-trees, one per scan of the window, each built over the scan's own spans (no
// copy). A sliding frame builds one tree of a scan's points and drops the oldest; a query visits
// every tree. (nanoflann's KDTreeSingleIndexDynamicAdaptor would also slide, but its deletion is
// lazy: removed points stay in the merged trees and its index grows with every point ever
// added, so over a recording it degrades into a search of the whole history.)
//
// Boundary: nanoflann compares squared distances with dist < worstDist() (strict), summed in
// float in the same order as in_ball() (L2_Simple). Our result set reports
// worstDist() = candidate_radius()^2, a relative 2e-4 above r^2, which also covers the float
// rounding of the pruning bounds; it then receives each candidate and ExactSearch applies
// in_ball().
#include <deque>
#include <nanoflann.hpp>

#include "backend_entry.hpp"
#include "exact_search.hpp"

namespace uavtrack {
namespace {

struct NanoflannParams {
  int kdtree_leaf_size = 10;
};

template <class V, json_io::Either<NanoflannParams> S>
void fields(V& v, S& p) {
  v("kdtree_leaf_size", p.kdtree_leaf_size, json_io::at_least(1));
}

/// nanoflann's dataset interface over one scan's SoA spans.
struct ScanPoints {
  ScanView scan;
  std::size_t kdtree_get_point_count() const { return scan.size(); }
  float kdtree_get_pt(std::uint32_t i, std::size_t axis) const {
    return axis == 0 ? scan.x[i] : axis == 1 ? scan.y[i] : scan.z[i];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<float, ScanPoints, float>,
                                        ScanPoints, 3, std::uint32_t>;

/// A nanoflann result set that keeps every candidate of one scan.
struct Candidates {
  using DistanceType = float;
  using IndexType = std::uint32_t;
  float limit;
  std::uint32_t scan;
  std::vector<PointRef>& out;

  std::size_t size() const { return out.size(); }
  bool full() const { return true; }
  bool addPoint(float, std::uint32_t i) {
    out.push_back({scan, i});
    return true;
  }
  float worstDist() const { return limit; }
};

struct ScanTree {
  explicit ScanTree(const ScanView& scan, int leaf_size)
      : points{scan},
        tree(3, points, nanoflann::KDTreeSingleIndexAdaptorParams(leaf_size)),
        bytes(tree.usedMemory(tree)) {}
  ScanPoints points;  // the tree refers to it: ScanTree never moves (held by unique_ptr)
  Tree tree;
  std::size_t bytes;
};

class NanoflannSearch final : public ExactSearch {
 public:
  explicit NanoflannSearch(const NanoflannParams& p) : leaf_size_(p.kdtree_leaf_size) {}

  std::string_view name() const override { return "nanoflann"; }
  void clear() override {
    ExactSearch::clear();
    trees_.clear();
  }
  void evict_oldest() override {
    ExactSearch::evict_oldest();
    if (!trees_.empty()) trees_.pop_front();  // trees_ covers a prefix of the window
  }

  void build() override {
    // Trees of the scans added since the last build (an empty scan gets none).
    for (std::size_t k = trees_.size(); k < window_.size(); ++k)
      trees_.push_back(window_[k].empty() ? nullptr
                                          : std::make_unique<ScanTree>(window_[k], leaf_size_));
  }

  std::size_t memory_bytes() const override {
    std::size_t bytes = sizeof(*this) + window_.memory_bytes();
    for (const auto& t : trees_)
      if (t) bytes += sizeof(ScanTree) + t->bytes;
    return bytes;
  }

 protected:
  std::vector<PointRef> candidates(const Eigen::Vector3f& c, float radius) const override {
    std::vector<PointRef> out;
    const float r = candidate_radius(radius, 0);  // float tree, no rounded centres: relative
    const float query[3] = {c.x(), c.y(), c.z()};
    for (std::uint32_t k = 0; k < trees_.size(); ++k) {
      if (!trees_[k]) continue;
      Candidates found{r * r, k, out};
      trees_[k]->tree.findNeighbors(found, query, nanoflann::SearchParams());
    }
    return out;
  }

 private:
  int leaf_size_;
  std::deque<std::unique_ptr<ScanTree>> trees_;  // trees_[k] indexes window_[k]
};

}  // namespace

extern constinit const SearchBackendEntry kNanoflannBackend =
    backend_entry<NanoflannSearch, NanoflannParams>("nanoflann", true);

}  // namespace uavtrack
