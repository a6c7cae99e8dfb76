// An exact voxel hash grid per scan: a sliding frame hashes the newest scan's points into its
// own grid (a vectorised pass, then a counting sort) and drops the oldest scan's grid, so its
// cost is one scan's points whatever N, and nothing is ever rebuilt. A query looks up, in each
// scan's grid, the cells that the ball reaches.
//
// Why per scan rather than one grid for the window: one shared table must insert and remove
// every point, and with points spread through a volume (tens of thousands of occupied cells)
// each of those is a cache miss; a scan's grid is small, built in one sequential sweep, and
// eviction is free.
//
// Each grid hashes cells into a power-of-two number of buckets (at least the scan's points) and
// stores the scan's point indices grouped by bucket. Bucket collisions only add candidates:
// every candidate is tested with in_ball(), so the result is exactly brute force.
#include <algorithm>
#include <bit>
#include <cmath>
#include <deque>
#include <numeric>

#include "backend_entry.hpp"
#include "exact_search.hpp"
#include "kernel.hpp"

namespace uavtrack {
namespace {

struct VoxelHashParams {
  double voxel_cell_m = 1.0;  // about 2R: fewest lookups per query
};

template <class V, json_io::Either<VoxelHashParams> S>
void fields(V& v, S& p) {
  v("voxel_cell_m", p.voxel_cell_m, json_io::positive);
}

struct CellKey {
  std::int32_t x = 0, y = 0, z = 0;
};

/// One scan's points grouped by the hash bucket of their cell.
struct ScanGrid {
  std::vector<std::uint32_t> start;   // bucket b holds order[start[b] .. start[b + 1]) (+1 spare)
  std::vector<std::uint32_t> order;   // point indices, grouped by bucket
  std::vector<std::uint32_t> bucket;  // scratch: each point's bucket
  std::uint32_t mask = 0;
};

class VoxelHashSearch final : public ExactSearch {
 public:
  explicit VoxelHashSearch(const VoxelHashParams& p)
      : cell_m_(p.voxel_cell_m), inv_cell_(static_cast<float>(1.0 / p.voxel_cell_m)) {}

  std::string_view name() const override { return "voxel-hash"; }

  void clear() override {
    ExactSearch::clear();
    while (!grids_.empty()) recycle_front();
  }

  void add_scan(const ScanView& scan) override {
    ExactSearch::add_scan(scan);
    ScanGrid grid = take_spare();
    const auto n = static_cast<std::uint32_t>(scan.size());
    grid.mask = std::bit_ceil(std::max<std::uint32_t>(n, 16)) - 1;
    // A counting sort in two sweeps: counts land two slots up, so that after the prefix sum
    // start[b + 1] is where bucket b begins, and after the scatter it is where b ends, which is
    // where b + 1 begins: start[b] .. start[b + 1] is bucket b without a shifting pass.
    grid.start.assign(grid.mask + 3, 0);
    grid.bucket.resize(n);
    grid.order.resize(n);
    cell_buckets(scan.x, scan.y, scan.z, inv_cell_, grid.mask, grid.bucket.data());
    for (std::uint32_t i = 0; i < n; ++i) ++grid.start[grid.bucket[i] + 2];
    std::partial_sum(grid.start.begin(), grid.start.end(), grid.start.begin());
    for (std::uint32_t i = 0; i < n; ++i) grid.order[grid.start[grid.bucket[i] + 1]++] = i;
    grids_.push_back(std::move(grid));
  }

  void evict_oldest() override {
    ExactSearch::evict_oldest();
    recycle_front();
  }

  void build() override {}  // add_scan builds the newest scan's grid

  // radius_sum tests the candidates in place, with the scan at hand, instead of listing them
  // first: the hot path of a sliding frame.
  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    if (std::isnan(radius) || !c.allFinite()) return ExactSearch::radius_sum(c, radius);
    // Branch-free: a third of the candidates match, in no order a predictor could learn.
    PointSum sum;
    const float r2 = radius * radius;
    for_each_candidate(c, radius, [&](std::uint32_t, const ScanView& s, std::uint32_t i) {
      const float x = s.x[i], y = s.y[i], z = s.z[i];
      const std::int64_t match = in_ball(x, y, z, c.x(), c.y(), c.z(), r2);
      sum.sx += PointSum::fixed(x) * match;
      sum.sy += PointSum::fixed(y) * match;
      sum.sz += PointSum::fixed(z) * match;
      sum.count += static_cast<std::uint64_t>(match);
    });
    sum.points = sum.count;
    return sum;
  }

  std::size_t memory_bytes() const override {
    std::size_t bytes = sizeof(*this) + window_.memory_bytes();
    for (const auto* list : {&grids_, &spare_})
      for (const ScanGrid& g : *list)
        bytes +=
            (g.start.capacity() + g.order.capacity() + g.bucket.capacity()) * sizeof(std::uint32_t);
    return bytes;
  }

 protected:
  std::vector<PointRef> candidates(const Eigen::Vector3f& c, float radius) const override {
    std::vector<PointRef> out;
    for_each_candidate(c, radius, [&](std::uint32_t k, const ScanView&, std::uint32_t i) {
      out.push_back({k, i});
    });
    return out;
  }

 private:
  static constexpr double kMaxCellsPerQuery = 1 << 16;

  template <class Visit>
  void for_each_candidate(const Eigen::Vector3f& c, float radius, Visit&& visit) const {
    const double r = candidate_radius(radius, 0);
    const CellKey lo{coord(c.x() - r), coord(c.y() - r), coord(c.z() - r)};
    const CellKey hi{coord(c.x() + r), coord(c.y() + r), coord(c.z() + r)};
    const auto span = [](std::int32_t a, std::int32_t b) { return double(b) - double(a) + 1; };
    const double box_cells = span(lo.x, hi.x) * span(lo.y, hi.y) * span(lo.z, hi.z);
    const bool every_point = box_cells > kMaxCellsPerQuery;
    const std::vector<CellKey> cells =
        every_point ? std::vector<CellKey>{} : cells_meeting_ball(c, r, lo, hi);
    std::vector<std::uint32_t> buckets;
    std::uint32_t buckets_mask = 0;
    for (std::uint32_t k = 0; k < grids_.size(); ++k) {
      const ScanGrid& g = grids_[k];
      const ScanView& scan = window_[k];
      if (every_point || box_cells >= static_cast<double>(g.order.size())) {
        // More cells than the scan has points: every point is a candidate.
        for (std::uint32_t i = 0; i < g.order.size(); ++i) visit(k, scan, i);
        continue;
      }
      if (buckets.empty() || g.mask != buckets_mask) {  // scans of one size share their buckets
        buckets.clear();
        for (const CellKey& cell : cells)
          buckets.push_back(cell_bucket(cell.x, cell.y, cell.z, g.mask));
        std::sort(buckets.begin(), buckets.end());  // two cells may share a bucket: once each
        buckets.erase(std::unique(buckets.begin(), buckets.end()), buckets.end());
        buckets_mask = g.mask;
      }
      for (const std::uint32_t b : buckets)
        for (std::uint32_t j = g.start[b]; j < g.start[b + 1]; ++j) visit(k, scan, g.order[j]);
    }
  }

  /// The cells of the box [lo, hi] that the ball (c, r) may reach (the box's corners often lie
  /// outside it).
  std::vector<CellKey> cells_meeting_ball(const Eigen::Vector3f& c, double r, const CellKey& lo,
                                          const CellKey& hi) const {
    std::vector<CellKey> cells;
    // Points are binned in float, so a cell's true extent may differ from [k, k + 1) * cell by
    // a few float ulps of the coordinate: the slack covers that with room to spare.
    const double slack = 1e-3 * cell_m_ + 1e-6 * (magnitude(c) + r);
    const auto gap = [&](std::int32_t k, double v) {  // from v to the cell's extent on one axis
      const double a = k * cell_m_, b = a + cell_m_;
      return std::max(v < a ? a - v : v > b ? v - b : 0.0, slack) - slack;
    };
    for (std::int32_t z = lo.z; z <= hi.z; ++z) {
      const double gz = gap(z, c.z());
      for (std::int32_t y = lo.y; y <= hi.y; ++y) {
        const double gy = gap(y, c.y());
        for (std::int32_t x = lo.x; x <= hi.x; ++x)
          if (std::hypot(gap(x, c.x()), gy, gz) <= r) cells.push_back({x, y, z});
      }
    }
    return cells;
  }

  /// The cell of a query bound: cell_coord() of the bound rounded to float, which keeps the
  /// order of bound and point (rounding is monotone and points are floats), so the ball's box
  /// holds the cell of every point inside it. cell_coord() clamps: huge radii cannot overflow.
  std::int32_t coord(double v) const { return cell_coord(static_cast<float>(v), inv_cell_); }

  // Evicted grids' arrays are reused, so a sliding window stops allocating after its first lap.
  ScanGrid take_spare() {
    if (spare_.empty()) return {};
    ScanGrid g = std::move(spare_.back());
    spare_.pop_back();
    return g;
  }
  void recycle_front() {
    spare_.push_back(std::move(grids_.front()));
    grids_.pop_front();
    if (spare_.size() > 4) spare_.pop_front();  // a window that shrank keeps only a few
  }

  double cell_m_;
  float inv_cell_;
  std::deque<ScanGrid> grids_;  // grids_[k] belongs to window_[k]
  std::deque<ScanGrid> spare_;
};

}  // namespace

extern constinit const SearchBackendEntry kVoxelHashBackend =
    backend_entry<VoxelHashSearch, VoxelHashParams>("voxel-hash", true);

}  // namespace uavtrack
