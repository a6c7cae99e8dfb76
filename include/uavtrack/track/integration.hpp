#pragma once
// Multi-scan integration: which scans form each frame, and the window updates that get a
// neighbour-search backend from one frame to the next.
//   tumbling: frame k = scans [kN, kN + N); frames do not overlap (output rate = scan rate / N);
//             an incomplete last group is dropped.
//   sliding:  frame k = scans [k, k + N); a frame at every scan once N scans are there.
// The frame's stamp is the window's end: the time of the newest point in it (scan start +
// largest offset; an empty scan counts as its start). That is when a real-time tracker could
// first output the frame, so the evaluation charges the integration's lag to the method.
// With extra_scans > 0 a frame's window is N + extra_scans scans long, still starting every N
// (or every) scan: consecutive windows share extra_scans scans more.
// Stamps are made strictly increasing (at least 1 ns apart) so they form a valid trajectory.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/io/scratch_vector.hpp"
#include "uavtrack/search/neighbor_search.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack {

class WindowStream {
 public:
  /// Throws UsageError when N < 1. `scans` must outlive the stream.
  WindowStream(std::span<const ScanView> scans, const IntegrationConfig& config);

  std::size_t frame_count() const { return stamps_ns_.size(); }
  std::int64_t stamp_ns(std::size_t frame) const { return stamps_ns_[frame]; }
  double stamp_s(std::size_t frame) const { return static_cast<double>(stamps_ns_[frame]) * 1e-9; }
  /// The scans of frame k: [first_scan(k), first_scan(k) + N + extra_scans).
  std::size_t first_scan(std::size_t frame) const;

  /// Moves `search`'s window to frame k and builds it. Frames go in order 0, 1, 2, ... on the
  /// same backend (sliding frames only add the newest scan and evict the oldest); a jump or a
  /// fresh backend reloads the whole window.
  void load(std::size_t frame, NeighborSearch& search) const;

 private:
  std::span<const ScanView> scans_;
  IntegrationConfig config_;
  ScratchVector<std::int64_t> stamps_ns_;  // one per frame: file-backed when long
};

/// Windows chosen one at a time (adaptive integration): each window's first and end scans are
/// at or after the previous window's. Stamps as WindowStream's (the window's end, strictly
/// increasing).
class WindowCursor {
 public:
  explicit WindowCursor(std::span<const ScanView> scans) : scans_(scans) {}

  /// Moves `search`'s window to scans [first, end) and builds it: an overlapping window evicts
  /// its oldest scans and adds the new ones, any other reloads. Throws std::logic_error when the
  /// window goes back or past the scans.
  void load(std::size_t first, std::size_t end, NeighborSearch& search);
  double stamp_s() const { return static_cast<double>(stamp_ns_) * 1e-9; }
  std::int64_t stamp_ns() const { return stamp_ns_; }

 private:
  std::span<const ScanView> scans_;
  std::size_t first_ = 0, end_ = 0;  // the window loaded
  std::int64_t newest_ns_ = 0, stamp_ns_ = 0;
};

/// When a scan ends: its last shot's time (a frame's stamp is the latest of its scans' ends).
std::int64_t scan_end_ns(const ScanView& scan);

/// The recording's mean time between scans (0.01 s for fewer than two scans).
double mean_scan_period_s(std::span<const ScanView> scans);

}  // namespace uavtrack
