// Tumbling and sliding windows (see integration.hpp).
#include "uavtrack/track/integration.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>

#include "uavtrack/core/error.hpp"

namespace uavtrack {
std::int64_t scan_end_ns(const ScanView& scan) {
  if (scan.last_shot_offset_ns) return scan.start_ns + *scan.last_shot_offset_ns;
  const auto last = std::max_element(scan.offset_ns.begin(), scan.offset_ns.end());
  return scan.start_ns + (last == scan.offset_ns.end() ? 0 : static_cast<std::int64_t>(*last));
}

WindowStream::WindowStream(std::span<const ScanView> scans, const IntegrationConfig& config)
    : scans_(scans), config_(config) {
  if (config.scans_per_frame < 1)
    throw UsageError("integration: N (scans per frame) must be at least 1, got " +
                     std::to_string(config.scans_per_frame));
  if (config.extra_scans < 0)
    throw UsageError("integration: extra_scans must not be negative, got " +
                     std::to_string(config.extra_scans));
  const auto n = static_cast<std::size_t>(config.window_scans());
  if (scans.size() < n) return;
  const std::size_t stride = config.sliding ? 1 : static_cast<std::size_t>(config.scans_per_frame);
  const std::size_t frames = (scans.size() - n) / stride + 1;
  stamps_ns_.reserve(frames);
  std::int64_t newest =
      std::numeric_limits<std::int64_t>::min();  // the running maximum over every scan so far
  std::size_t seen = 0;
  for (std::size_t k = 0; k < frames; ++k) {
    const std::size_t end = first_scan(k) + n;
    for (; seen < end; ++seen) newest = std::max(newest, scan_end_ns(scans[seen]));
    const std::int64_t stamp =
        stamps_ns_.empty() ? newest : std::max(newest, stamps_ns_.back() + 1);
    stamps_ns_.push_back(stamp);
  }
}

std::size_t WindowStream::first_scan(std::size_t frame) const {
  return config_.sliding ? frame : frame * static_cast<std::size_t>(config_.scans_per_frame);
}

void WindowStream::load(std::size_t frame, NeighborSearch& search) const {
  const auto n = static_cast<std::size_t>(config_.window_scans());
  const std::size_t first = first_scan(frame);
  const bool slide_by_one = config_.sliding && frame > 0 && search.window_scans() == n;
  if (slide_by_one) {
    search.add_scan(scans_[first + n - 1]);
    search.evict_oldest();
  } else {
    search.clear();
    for (std::size_t i = first; i < first + n; ++i) search.add_scan(scans_[i]);
  }
  search.build();
}

}  // namespace uavtrack

namespace uavtrack {

void WindowCursor::load(std::size_t first, std::size_t end, NeighborSearch& search) {
  if (first < first_ || end < end_ || first >= end || end > scans_.size())
    throw std::logic_error("WindowCursor::load: windows must move forward within the scans");
  const bool first_window = end_ == 0;
  if (first < end_ && !first_window) {
    for (std::size_t k = first_; k < first; ++k) search.evict_oldest();
    for (std::size_t k = end_; k < end; ++k) search.add_scan(scans_[k]);
  } else {
    search.clear();
    for (std::size_t k = first; k < end; ++k) search.add_scan(scans_[k]);
  }
  search.build();
  // The running maximum over every scan so far (skipped ones too), as WindowStream's.
  for (std::size_t k = end_; k < end; ++k)
    newest_ns_ = k == 0 ? scan_end_ns(scans_[k]) : std::max(newest_ns_, scan_end_ns(scans_[k]));
  stamp_ns_ = first_window ? newest_ns_ : std::max(newest_ns_, stamp_ns_ + 1);
  first_ = first;
  end_ = end;
}

double mean_scan_period_s(std::span<const ScanView> scans) {
  if (scans.size() < 2) return 0.01;
  return (scans.back().start_s() - scans.front().start_s()) / static_cast<double>(scans.size() - 1);
}

}  // namespace uavtrack
