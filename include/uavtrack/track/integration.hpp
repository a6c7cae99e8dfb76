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
  std::vector<std::int64_t> stamps_ns_;
};

}  // namespace uavtrack
