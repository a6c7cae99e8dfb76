#pragma once
// The one interface the tracker calls per frame. A backend holds a window of scans (views into
// the recording, which outlives it): a tumbling frame is clear() + N add_scan(); a sliding frame
// is add_scan(newest) + evict_oldest(), which incremental backends exploit. After changing the
// window the caller calls build() (timed as "integration"), then any number of const queries.
//
// Boundary rule shared by every exact backend: a point p is within radius r of centre c when,
// in float arithmetic without contraction (-ffp-contract=off),
//     float dx = p.x - c.x, dy = p.y - c.y, dz = p.z - c.z;
//     dx * dx + dy * dy + dz * dz <= r * r
// (in_ball() below). Trees are used only to collect candidates with a slightly larger radius;
// the final test is always in_ball(), so every exact backend returns the brute-force set.
#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/search/search_params.hpp"

namespace uavtrack {

inline bool in_ball(float px, float py, float pz, float cx, float cy, float cz, float r2) {
  const float dx = px - cx, dy = py - cy, dz = pz - cz;
  return dx * dx + dy * dy + dz * dz <= r2;
}

/// Sum of the points found, in fixed point (2^-24 m, 0.06 um): integer addition is associative,
/// so the mean is bit-identical whatever order a backend visits the points in. Recordings hold
/// coordinates within +-1e4 m (the reader rejects others), so 1e7 points cannot overflow.
struct PointSum {
  static constexpr double kScale = 16777216.0;  // 2^24
  std::int64_t sx = 0, sy = 0, sz = 0;
  std::uint64_t count = 0;   // points (or weight, for approximate backends: hits)
  std::uint64_t points = 0;  // distinct items visited that matched (points, or leaves)

  void add(float x, float y, float z, std::uint64_t weight = 1) {
    const auto w = static_cast<std::int64_t>(weight);
    sx += fixed(x) * w;
    sy += fixed(y) * w;
    sz += fixed(z) * w;
    count += weight;
    ++points;
  }
  void merge(const PointSum& o) {
    sx += o.sx;
    sy += o.sy;
    sz += o.sz;
    count += o.count;
    points += o.points;
  }
  bool empty() const { return count == 0; }
  Eigen::Vector3d mean() const {
    const double n = static_cast<double>(count) * kScale;
    return {static_cast<double>(sx) / n, static_cast<double>(sy) / n, static_cast<double>(sz) / n};
  }
  static std::int64_t fixed(float v) {
    return static_cast<std::int64_t>(static_cast<double>(v) * kScale);
  }
  friend bool operator==(const PointSum&, const PointSum&) = default;
};

/// A point of the window: which scan (0 = oldest in the window) and which point of it.
struct PointRef {
  std::uint32_t scan = 0;
  std::uint32_t index = 0;
  friend bool operator==(const PointRef&, const PointRef&) = default;
  friend auto operator<=>(const PointRef&, const PointRef&) = default;
};

class NeighborSearch {
 public:
  virtual ~NeighborSearch() = default;

  virtual std::string_view name() const = 0;
  /// Exact backends return exactly the in_ball() set of the window's points.
  virtual bool exact() const = 0;

  virtual void clear() = 0;
  virtual void add_scan(const ScanView& scan) = 0;  // becomes the newest
  virtual void evict_oldest() = 0;
  virtual std::size_t window_scans() const = 0;
  virtual void build() = 0;  // make queries valid after the window changed

  virtual PointSum radius_sum(const Eigen::Vector3f& centre, float radius) const = 0;
  /// Exact backends only (others throw std::logic_error): the matching points, sorted.
  virtual std::vector<PointRef> radius_points(const Eigen::Vector3f& centre,
                                              float radius) const = 0;

  /// Bytes held by the backend's own structures (not the scans it views).
  virtual std::size_t memory_bytes() const = 0;
};

/// Brute force: the reference every exact backend equals (their results are checked against
/// it, and the sweep gives them its results), and the tracker's default.
inline constexpr std::string_view kReferenceBackend = "brute";

/// What the registry knows of a backend without building one. Each backend defines its entry in
/// its own file; the registry (neighbor_search.cpp) lists them, so adding a backend touches its
/// file and the registry.
struct SearchBackendEntry {
  std::string_view name;
  bool exact;  // what NeighborSearch::exact() of what `make` builds says
  std::unique_ptr<NeighborSearch> (*make)(const SearchParams& params);
  /// Its own parameters' defaults (default_params<P>, search_params.hpp); nullptr: none.
  std::unique_ptr<detail::BackendParams> (*params)();
  /// Its fast path, or nullptr: another computation of exactly the same radius_sum() results,
  /// bit for bit, at a lower cost for bulk replays (the sweep's accuracy pass), where nothing is
  /// timed. Never a stand-in for the backend's cost: latency is always measured on `make`'s.
  /// What each fast path relies on: docs/search.md, "Fast paths".
  std::unique_ptr<NeighborSearch> (*make_fast)(const SearchParams& params) = nullptr;
};

/// Which implementation make_search builds: the backend itself, or its fast path when it has
/// one (the same results; see SearchBackendEntry::make_fast).
enum class SearchPath { backend, fast };

/// The backends built into this binary, in this order: "brute", "pcl-kdtree", "nanoflann",
/// "pcl-octree", "octomap", "voxel-hash", "pcl-voxelgrid".
std::span<const SearchBackendEntry* const> search_backends();
std::vector<std::string> search_backend_names();
/// nullptr for a name this binary does not have (e.g. in results of another build).
const SearchBackendEntry* find_search_backend(std::string_view name);
/// Throws UsageError for an unknown name, listing the known ones.
const SearchBackendEntry& search_backend(std::string_view name);
std::unique_ptr<NeighborSearch> make_search(std::string_view name, const SearchParams& params = {},
                                            SearchPath path = SearchPath::backend);

}  // namespace uavtrack
