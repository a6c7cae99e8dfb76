#pragma once
// Adaptive integration: tumbling frames whose length N is chosen per frame from the tracker's
// state, after the authors' method (Qingqing et al. 2021; their ROS code scales N linearly with
// the target's distance between a minimum and a maximum). Here N is
//   distance  N_d = min + (max - min) * min(distance / max_distance, 1)   far: more scans;
//   points    at least N_p = min_points / (points per scan found over the last frames), when the
//             last frames found fewer: a sparse target gets a longer window;
//   speed     at most N_v = max_smear / (speed * scan period): a fast target smears the window;
//   N = clamp(round(min(max(N_d, N_p), N_v)), min, max)   (the speed limit wins over the points).
// With grow_on_miss a frame without points keeps its scans: the next window starts at the same
// scan and adds N new ones (the oldest dropped beyond max), so a target missed for a while is
// looked for in everything since its last detection.
// Because the frame boundaries depend on the tracker's state, an adaptive configuration has its
// own window stream (track_group runs it alone).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "uavtrack/track/config.hpp"

namespace uavtrack {

/// Scans [first, end) of a recording.
struct ScanWindow {
  std::size_t first = 0, end = 0;
  std::size_t size() const { return end - first; }
  bool operator==(const ScanWindow&) const = default;
};

class AdaptiveScans {
 public:
  /// `scan_period_s`: the recording's time between scans (the speed limit's unit).
  AdaptiveScans(const AdaptiveIntegration& params, double scan_period_s);

  /// N for a target predicted `distance_m` from the sensor moving at `speed_mps`.
  int choose(double distance_m, double speed_mps) const;
  /// The frame just tracked: its window's length and the points found in it.
  void record(std::size_t scan_count, std::uint64_t points);
  /// The window after `last` (empty before the first frame); `detected`: `last` found points.
  ScanWindow next(const ScanWindow& last, bool detected, double distance_m, double speed_mps) const;

 private:
  AdaptiveIntegration p_;
  double scan_period_s_;
  struct Seen {
    std::size_t scan_count = 0;
    std::uint64_t points = 0;
  };
  std::vector<Seen> history_;  // the last history_frames frames, a ring
  std::size_t recorded_ = 0;
};

}  // namespace uavtrack
