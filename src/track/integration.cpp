// Tumbling and sliding windows (see integration.hpp).
#include "uavtrack/track/integration.hpp"

#include <algorithm>
#include <limits>
#include <string>

#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace {

std::int64_t scan_end_ns(const ScanView& scan) {
  if (scan.last_shot_offset_ns) return scan.start_ns + *scan.last_shot_offset_ns;
  const auto last = std::max_element(scan.offset_ns.begin(), scan.offset_ns.end());
  return scan.start_ns + (last == scan.offset_ns.end() ? 0 : static_cast<std::int64_t>(*last));
}

}  // namespace

WindowStream::WindowStream(std::span<const ScanView> scans, const IntegrationConfig& config)
    : scans_(scans), config_(config) {
  if (config.scans < 1)
    throw UsageError("integration: N (scans per frame) must be at least 1, got " +
                     std::to_string(config.scans));
  if (config.extra_scans < 0)
    throw UsageError("integration: extra_scans must not be negative, got " +
                     std::to_string(config.extra_scans));
  const auto n = static_cast<std::size_t>(config.window_scans());
  if (scans.size() < n) return;
  const std::size_t stride = config.sliding ? 1 : static_cast<std::size_t>(config.scans);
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
  return config_.sliding ? frame : frame * static_cast<std::size_t>(config_.scans);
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
