// OctoMap as a hit-count map (approximate): each leaf of resolution `octomap_resolution_m`
// holds the number of window points in it, and a query returns the centres of the occupied
// leaves within R of the centre, weighted by their counts.
//
// The counts live in the log-odds value of an octomap::OcTree (set directly, never clamped or
// pruned): unlike CountingOcTree, OcTree can delete nodes, so a sliding frame adds the newest
// scan's counts and subtracts the oldest's, deleting leaves that reach zero, and never rebuilds.
//
// Error: every point moves to its leaf centre (at most h = sqrt(3)/2 * resolution away), and a
// point is found when its leaf centre is within R: all points within R - h are found, none
// beyond R + h. Points outside OctoMap's key range (+-32768 leaves) are dropped.
#include <algorithm>
#include <cmath>
#include <deque>

#include "backend_entry.hpp"
#include "octomap_common.hpp"
#include "window.hpp"

namespace uavtrack {
namespace {

/// One scan as (leaf key, points in it, the leaf), so a scan leaves exactly as it entered. The
/// leaf pointer stays valid while the scan is in the window: a leaf is deleted only when its
/// count reaches zero, and OcTree never moves nodes.
struct LeafCount {
  std::uint64_t key;
  std::uint32_t points;
  octomap::OcTreeNode* leaf = nullptr;
};
using KeyCounts = std::vector<LeafCount>;


class OctomapSearch final : public NeighborSearch {
 public:
  explicit OctomapSearch(const OctomapParams& p) : tree_(p.octomap_resolution_m) {}

  std::string_view name() const override { return "octomap"; }
  bool exact() const override { return false; }
  std::size_t window_scans() const override { return window_.size(); }

  void clear() override {
    window_.clear();
    for (KeyCounts& s : scans_) spare_.push_back(std::move(s));
    scans_.clear();
    tree_.clear();
    leaves_ = 0;
  }

  void add_scan(const ScanView& scan) override {
    window_.add(scan);
    scans_.push_back(key_counts(scan));
    for (LeafCount& entry : scans_.back()) {
      const octomap::OcTreeKey key = unpack(entry.key);
      octomap::OcTreeNode* leaf = tree_.search(key);
      if (!leaf) {
        leaf = tree_.updateNode(key, 0.0f, /*lazy_eval=*/true);  // creates it, value 0
        ++leaves_;
      }
      leaf->setLogOdds(leaf->getLogOdds() + static_cast<float>(entry.points));
      entry.leaf = leaf;
    }
  }

  void evict_oldest() override {
    window_.evict_oldest();
    for (const LeafCount& entry : scans_.front()) {
      const float left = entry.leaf->getLogOdds() - static_cast<float>(entry.points);
      if (left > 0.5f) {
        entry.leaf->setLogOdds(left);
      } else {
        remove_leaf(unpack(entry.key));
        --leaves_;
      }
    }
    spare_.push_back(std::move(scans_.front()));
    scans_.pop_front();
    // An emptied root would stay as a childless node that OcTree later "expands" into eight
    // spurious leaves: drop it (clear() frees child arrays properly).
    if (leaves_ == 0) tree_.clear();
  }

  void build() override {}  // add_scan and evict_oldest keep the counts current

  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    PointSum sum;
    if (leaves_ == 0 || std::isnan(radius) || !c.allFinite()) return sum;
    const float r2 = radius * radius;
    const double r = std::abs(static_cast<double>(radius));
    const KeyBox box(tree_, c, r);
    const unsigned depth = tree_.getTreeDepth();
    for (auto it = tree_.begin_leafs_bbx(box.lo, box.hi), end = tree_.end_leafs_bbx(); it != end;
         ++it) {
      if (it.getDepth() != depth) continue;
      const octomap::point3d p = it.getCoordinate();
      if (in_ball(p.x(), p.y(), p.z(), c.x(), c.y(), c.z(), r2))
        sum.add(p.x(), p.y(), p.z(), static_cast<std::uint64_t>(it->getLogOdds()));
    }
    return sum;
  }

  std::vector<PointRef> radius_points(const Eigen::Vector3f&, float) const override {
    throw std::logic_error("octomap is approximate: it keeps counts per leaf, not points");
  }

  std::size_t memory_bytes() const override {
    std::size_t bytes = sizeof(*this) + window_.memory_bytes() + tree_.memoryUsage();
    for (const KeyCounts& s : scans_) bytes += s.capacity() * sizeof(LeafCount);
    for (const KeyCounts& s : spare_) bytes += s.capacity() * sizeof(LeafCount);
    return bytes + keys_.capacity() * sizeof(std::uint64_t);
  }

 private:
  /// OcTree::deleteNode, minus its assertion failure: OctoMap 1.9 deletes an inner node that
  /// lost its last child without freeing its (empty) child array, and asserts on exactly that.
  /// Expanding and re-pruning such a node frees the array first.
  void remove_leaf(const octomap::OcTreeKey& key) {
    const unsigned depth = tree_.getTreeDepth();
    std::vector<octomap::OcTreeNode*> path{tree_.getRoot()};
    std::vector<unsigned> child;
    for (unsigned d = 0; d < depth; ++d) {
      child.push_back(octomap::computeChildIdx(key, static_cast<int>(depth - 1 - d)));
      path.push_back(tree_.getNodeChild(path.back(), child.back()));
    }
    for (unsigned d = depth; d >= 1 && !tree_.nodeHasChildren(path[d]); --d) {
      if (d < depth) {
        tree_.expandNode(path[d]);
        tree_.pruneNode(path[d]);
      }
      tree_.deleteNodeChild(path[d - 1], child[d - 1]);
    }
  }

  // The buffers are reused (keys_, and the lists of evicted scans): a large allocation per scan
  // makes glibc consolidate the many small chunks OcTree frees, which cost more than the tree.
  KeyCounts key_counts(const ScanView& scan) {
    keys_.clear();
    octomap::OcTreeKey k;
    for (std::size_t i = 0; i < scan.size(); ++i)
      if (tree_.coordToKeyChecked(scan.x[i], scan.y[i], scan.z[i], k)) keys_.push_back(pack(k));
    std::sort(keys_.begin(), keys_.end());
    KeyCounts counts;
    if (!spare_.empty()) {
      counts = std::move(spare_.back());
      spare_.pop_back();
      counts.clear();
    }
    for (const std::uint64_t k : keys_) {
      if (counts.empty() || counts.back().key != k)
        counts.push_back({k, 1});
      else
        ++counts.back().points;
    }
    return counts;
  }

  ScanWindow window_;
  std::deque<KeyCounts> scans_;  // scans_[k] belongs to window_[k]
  std::vector<KeyCounts> spare_;
  std::vector<std::uint64_t> keys_;
  octomap::OcTree tree_;
  std::size_t leaves_ = 0;  // occupied leaves
};

}  // namespace

extern constinit const SearchBackendEntry kOctomapBackend =
    backend_entry<OctomapSearch, OctomapParams>("octomap", false, &make_octomap_fast);

}  // namespace uavtrack
