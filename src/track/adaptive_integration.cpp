// N per frame from the tracker's state (see adaptive_integration.hpp).
#include "uavtrack/track/adaptive_integration.hpp"

#include <algorithm>
#include <cmath>

namespace uavtrack {

AdaptiveScans::AdaptiveScans(const AdaptiveIntegration& params, double scan_period_s)
    : p_(params),
      scan_period_s_(scan_period_s),
      history_(static_cast<std::size_t>(std::max(params.history_frames, 1))) {}

int AdaptiveScans::choose(double distance_m, double speed_mps) const {
  const double lo = p_.min_scans, hi = p_.max_scans;
  double n = lo + (hi - lo) * std::clamp(distance_m / p_.max_distance_m, 0.0, 1.0);
  std::size_t seen_scans = 0;
  std::uint64_t points = 0;
  for (std::size_t k = 0; k < std::min(recorded_, history_.size()); ++k) {
    seen_scans += history_[k].scan_count;
    points += history_[k].points;
  }
  if (seen_scans > 0 && p_.min_points > 0) {
    const double per_scan = static_cast<double>(points) / static_cast<double>(seen_scans);
    n = std::max(n, per_scan > 0 ? p_.min_points / per_scan : hi);
  }
  if (speed_mps > 0 && scan_period_s_ > 0)
    n = std::min(n, p_.max_smear_m / (speed_mps * scan_period_s_));
  return static_cast<int>(std::lround(std::clamp(n, lo, hi)));
}

void AdaptiveScans::record(std::size_t scan_count, std::uint64_t points) {
  history_[recorded_ % history_.size()] = {scan_count, points};
  ++recorded_;
}

ScanWindow AdaptiveScans::next(const ScanWindow& last, bool detected, double distance_m,
                               double speed_mps) const {
  const auto n = static_cast<std::size_t>(choose(distance_m, speed_mps));
  if (detected || !p_.grow_on_miss || last.end == 0) return {last.end, last.end + n};
  ScanWindow grown{last.first, last.end + n};
  const auto max = static_cast<std::size_t>(p_.max_scans);
  if (grown.size() > max) grown.first = grown.end - max;
  return grown;
}

}  // namespace uavtrack
