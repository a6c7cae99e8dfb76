// An exact voxel hash grid per block of kScansPerBlock scans, so that a sliding frame costs about
// one scan's points whatever N and nothing is ever rebuilt: the newest scans wait, searched by
// brute force, until a block's worth has arrived, and are then hashed into one grid (a
// vectorised pass, then a counting sort); the oldest block is dropped once its last scan leaves
// the window, and until then a query skips the points of its scans that have left. A query
// looks up, in each block's grid, the cells that the ball reaches.
//
// Why blocks of scans rather than one grid for the window: one shared table must insert and
// remove every point, and with points spread through a volume (tens of thousands of occupied
// cells) each of those is a cache miss; a block's grid is built in one sequential sweep, and
// eviction is free. Why not a grid per scan (as this backend had): at N = 50 a query then
// probes 50 small grids, a cache miss or two each, which cost more than hashing the newest
// scan. Blocks of 10 scans leave 5 grids and a brute-force pass over the 0-9 waiting scans, for
// the same hashing work (each scan is hashed once, in its block; every 10th frame pays for ten).
//
// Each grid hashes cells into a power-of-two number of buckets (half the block's points or more)
// and keeps a copy of the block's points grouped by bucket; the cells of a row (y, z) fall in
// consecutive buckets (cell_bucket), so a query reads one contiguous run of points per row of
// cells that its ball meets. Bucket collisions only add candidates: every candidate is tested
// with in_ball(), so the result is exactly brute force.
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

/// A copy of a point of a block, with its number in the block: the scans' points concatenated.
/// One 16-byte entry, so that the scatter of a counting sort touches one cache line a point.
struct Entry {
  float x = 0, y = 0, z = 0;
  std::uint32_t point = 0;
};

/// A few consecutive scans' points, copied and grouped by the hash bucket of their cell. Scan s
/// holds block points offsets[s] .. offsets[s + 1].
struct Block {
  std::uint64_t first = 0;             // the sequence number of its first scan
  std::vector<std::uint32_t> offsets;  // scans() + 1 entries
  std::vector<std::uint32_t> start;    // bucket b holds entries start[b] .. start[b + 1] (+1 spare)
  std::vector<Entry> entries;          // the points, grouped by bucket
  std::uint32_t mask = 0;
  std::uint32_t scans() const { return static_cast<std::uint32_t>(offsets.size()) - 1; }
  std::uint32_t size() const { return static_cast<std::uint32_t>(entries.size()); }
};

/// Cells x0 .. x1 of the row (y, z) may meet a query's ball.
struct CellRow {
  std::int32_t y = 0, z = 0, x0 = 0, x1 = 0;
};

/// Buckets [begin, end) of a grid.
struct BucketRun {
  std::uint32_t begin = 0, end = 0;
};

class VoxelHashSearch final : public ExactSearch {
 public:
  explicit VoxelHashSearch(const VoxelHashParams& p)
      : cell_m_(p.voxel_cell_m), inv_cell_(static_cast<float>(1.0 / p.voxel_cell_m)) {}

  std::string_view name() const override { return "voxel-hash"; }

  void clear() override {
    ExactSearch::clear();
    while (!blocks_.empty()) recycle_front();
    added_ = 0;
  }

  void add_scan(const ScanView& scan) override {
    ExactSearch::add_scan(scan);
    ++added_;
  }

  void evict_oldest() override {
    ExactSearch::evict_oldest();
    if (!blocks_.empty() && blocks_.front().first + blocks_.front().scans() <= oldest())
      recycle_front();
  }

  void build() override {
    while (window_.size() - waiting_begin() >= kScansPerBlock) index_block(waiting_begin());
  }

  // radius_sum tests the candidate runs in place instead of listing them first: the hot path
  // of a sliding frame.
  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    if (std::isnan(radius) || !c.allFinite()) return ExactSearch::radius_sum(c, radius);
    // Runs are short (a few points: a cell's share of a block), so a plain loop, branch-free
    // (half the candidates match, in no order a predictor could learn), beats the kernel's call.
    PointSum sum;
    const float r2 = radius * radius;
    for_each_run(
        c, radius, [&](const Block& b, std::uint32_t begin, std::uint32_t end, std::uint32_t live) {
          for (std::uint32_t j = begin; j < end; ++j) {
            const auto [x, y, z, point] = b.entries[j];
            const std::int64_t match = in_ball(x, y, z, c.x(), c.y(), c.z(), r2) & (point >= live);
            sum.sx += PointSum::fixed(x) * match;
            sum.sy += PointSum::fixed(y) * match;
            sum.sz += PointSum::fixed(z) * match;
            sum.count += static_cast<std::uint64_t>(match);
          }
        });
    sum.points = sum.count;
    const Ball ball = make_ball(c, radius);
    for (std::size_t k = waiting_begin(); k < window_.size(); ++k)
      add_ball_sum(window_[k].x, window_[k].y, window_[k].z, {}, ball, sum);
    return sum;
  }

  std::size_t memory_bytes() const override {
    std::size_t bytes =
        sizeof(*this) + window_.memory_bytes() + bucket_.capacity() * sizeof(std::uint32_t);
    for (const auto* list : {&blocks_, &spare_})
      for (const Block& b : *list)
        bytes += (b.offsets.capacity() + b.start.capacity()) * sizeof(std::uint32_t) +
                 b.entries.capacity() * sizeof(Entry);
    return bytes;
  }

 protected:
  std::vector<PointRef> candidates(const Eigen::Vector3f& c, float radius) const override {
    std::vector<PointRef> out;
    for_each_run(
        c, radius, [&](const Block& b, std::uint32_t begin, std::uint32_t end, std::uint32_t live) {
          for (std::uint32_t j = begin; j < end; ++j) {
            const std::uint32_t p = b.entries[j].point;
            if (p < live) continue;
            const auto s = static_cast<std::uint32_t>(
                std::upper_bound(b.offsets.begin(), b.offsets.end(), p) - b.offsets.begin() - 1);
            out.push_back({static_cast<std::uint32_t>(b.first + s - oldest()), p - b.offsets[s]});
          }
        });
    for (auto k = static_cast<std::uint32_t>(waiting_begin()); k < window_.size(); ++k)
      for (std::uint32_t i = 0; i < window_[k].size(); ++i) out.push_back({k, i});
    return out;
  }

 private:
  static constexpr std::size_t kScansPerBlock = 10;
  static constexpr double kMaxCellsPerQuery = 1 << 16;

  /// The sequence number of the window's oldest scan (scans are numbered from clear()).
  std::uint64_t oldest() const { return added_ - window_.size(); }
  /// The window position of the first scan no block holds yet.
  std::size_t waiting_begin() const {
    return blocks_.empty() ? 0 : blocks_.back().first + blocks_.back().scans() - oldest();
  }

  /// Hashes window scans from .. from + kScansPerBlock - 1 into a new block.
  void index_block(std::size_t from) {
    Block b = take_spare();
    b.first = oldest() + from;
    b.offsets.assign(1, 0);
    for (std::size_t s = from; s < from + kScansPerBlock; ++s)
      b.offsets.push_back(b.offsets.back() + static_cast<std::uint32_t>(window_[s].size()));
    const std::uint32_t n = b.offsets.back();
    // Half a bucket a point or more: a block's points share cells (a scan's neighbours, and
    // the scene again in each scan), and a larger table costs more to count than it saves.
    b.mask = std::bit_ceil(std::max<std::uint32_t>(n, 16)) / 2 - 1;
    // The entries' array was last written a full window ago: fetch it for writing now, while
    // the points are hashed and counted, instead of a cache miss per entry in the scatter.
    b.entries.resize(n);
    for (std::uint32_t i = 0; i < n; i += 64 / sizeof(Entry)) __builtin_prefetch(&b.entries[i], 1);
    bucket_.resize(n);
    for (std::uint32_t s = 0; s < b.scans(); ++s) {
      const ScanView& scan = window_[from + s];
      cell_buckets(scan.x, scan.y, scan.z, inv_cell_, b.mask, bucket_.data() + b.offsets[s]);
    }
    // A counting sort in two sweeps: counts land two slots up, so that after the prefix sum
    // start[b + 1] is where bucket b begins, and after the scatter it is where b ends, which is
    // where b + 1 begins: start[b] .. start[b + 1] is bucket b without a shifting pass.
    b.start.assign(b.mask + 3, 0);
    for (std::uint32_t p = 0; p < n; ++p) ++b.start[bucket_[p] + 2];
    std::partial_sum(b.start.begin(), b.start.end(), b.start.begin());
    for (std::uint32_t s = 0; s < b.scans(); ++s) {
      const ScanView& scan = window_[from + s];
      for (std::uint32_t i = 0, p = b.offsets[s]; p < b.offsets[s + 1]; ++i, ++p)
        b.entries[b.start[bucket_[p] + 1]++] = {scan.x[i], scan.y[i], scan.z[i], p};
    }
    blocks_.push_back(std::move(b));
  }

  /// Calls visit(block, begin, end, live) for runs of block entries [begin, end) that together
  /// hold every point of the blocks within `radius` of `c`, each once; entries whose point is
  /// below `live` belong to scans that have left the window.
  template <class Visit>
  void for_each_run(const Eigen::Vector3f& c, float radius, Visit&& visit) const {
    const double r = candidate_radius(radius, 0);
    const CellKey lo{coord(c.x() - r), coord(c.y() - r), coord(c.z() - r)};
    const CellKey hi{coord(c.x() + r), coord(c.y() + r), coord(c.z() + r)};
    const auto span = [](std::int32_t a, std::int32_t b) { return double(b) - double(a) + 1; };
    const double box_cells = span(lo.x, hi.x) * span(lo.y, hi.y) * span(lo.z, hi.z);
    const bool every_point = box_cells > kMaxCellsPerQuery;
    const std::vector<CellRow> rows =
        every_point ? std::vector<CellRow>{} : rows_meeting_ball(c, r, lo, hi);
    // The runs for each table size in the window (blocks of one size share their buckets).
    std::vector<std::pair<std::uint32_t, std::vector<BucketRun>>> runs_by_mask;
    const auto runs_for = [&](std::uint32_t mask) -> const std::vector<BucketRun>& {
      for (const auto& [m, runs] : runs_by_mask)
        if (m == mask) return runs;
      return runs_by_mask.emplace_back(mask, bucket_runs(rows, mask)).second;
    };
    for (const Block& b : blocks_) {
      const std::uint32_t live = b.offsets[oldest() - std::min(oldest(), b.first)];
      if (every_point || box_cells >= static_cast<double>(b.size())) {
        // More cells than the block has points: every point is a candidate.
        visit(b, 0, b.size(), live);
        continue;
      }
      for (const BucketRun& run : runs_for(b.mask))
        if (b.start[run.begin] < b.start[run.end])
          visit(b, b.start[run.begin], b.start[run.end], live);
    }
  }

  /// The rows of cells of the box [lo, hi], and their cells, that the ball (c, r) may reach
  /// (the box's corners often lie outside it).
  std::vector<CellRow> rows_meeting_ball(const Eigen::Vector3f& c, double r, const CellKey& lo,
                                         const CellKey& hi) const {
    std::vector<CellRow> rows;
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
        CellRow row{y, z, hi.x, lo.x};  // empty until a cell meets the ball
        for (std::int32_t x = lo.x; x <= hi.x; ++x)
          if (std::hypot(gap(x, c.x()), gy, gz) <= r) {
            row.x0 = std::min(row.x0, x);
            row.x1 = x;
          }
        if (row.x0 <= row.x1) rows.push_back(row);
      }
    }
    return rows;
  }

  /// The buckets of a grid of mask + 1 buckets that hold the rows' cells, as disjoint runs: two
  /// rows may share buckets, whose points must be visited once.
  static std::vector<BucketRun> bucket_runs(const std::vector<CellRow>& rows, std::uint32_t mask) {
    const std::uint64_t buckets = std::uint64_t{mask} + 1;
    std::vector<BucketRun> runs;
    for (const CellRow& row : rows) {
      const auto cells = static_cast<std::uint64_t>(std::int64_t{row.x1} - row.x0 + 1);
      if (cells >= buckets) return {{0, mask + 1}};
      const std::uint32_t begin = cell_bucket(row.x0, row.y, row.z, mask);
      const std::uint64_t end = begin + cells;
      if (end <= buckets) {
        runs.push_back({begin, static_cast<std::uint32_t>(end)});
      } else {  // the row wraps round the table's end
        runs.push_back({begin, mask + 1});
        runs.push_back({0, static_cast<std::uint32_t>(end - buckets)});
      }
    }
    std::sort(runs.begin(), runs.end(),
              [](const BucketRun& a, const BucketRun& b) { return a.begin < b.begin; });
    std::size_t kept = 0;  // merged in place: runs[0, kept) are disjoint
    for (const BucketRun& run : runs) {
      if (kept > 0 && run.begin <= runs[kept - 1].end)
        runs[kept - 1].end = std::max(runs[kept - 1].end, run.end);
      else
        runs[kept++] = run;
    }
    runs.resize(kept);
    return runs;
  }

  /// The cell of a query bound: cell_coord() of the bound rounded to float, which keeps the
  /// order of bound and point (rounding is monotone and points are floats), so the ball's box
  /// holds the cell of every point inside it. cell_coord() clamps: huge radii cannot overflow.
  std::int32_t coord(double v) const { return cell_coord(static_cast<float>(v), inv_cell_); }

  // Evicted blocks' arrays are reused, so a sliding window stops allocating after its first lap.
  Block take_spare() {
    if (spare_.empty()) return {};
    Block b = std::move(spare_.back());
    spare_.pop_back();
    return b;
  }
  void recycle_front() {
    spare_.push_back(std::move(blocks_.front()));
    blocks_.pop_front();
    if (spare_.size() > 2) spare_.pop_front();  // a window that shrank keeps only a few
  }

  double cell_m_;
  float inv_cell_;
  std::uint64_t added_ = 0;   // scans added since clear(): the next one's sequence number
  std::deque<Block> blocks_;  // oldest first: window_[0, waiting_begin()), and evicted scans
  std::deque<Block> spare_;
  std::vector<std::uint32_t> bucket_;  // scratch: each point of the block being built, its bucket
};

}  // namespace

extern constinit const SearchBackendEntry kVoxelHashBackend =
    backend_entry<VoxelHashSearch, VoxelHashParams>("voxel-hash", true);

}  // namespace uavtrack
