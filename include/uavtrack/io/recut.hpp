#pragma once
// Re-cutting a stream of frames into scans of a fixed period by per-point time: a Livox driver
// publishing 10 Hz frames becomes the 100 Hz scans the paper integrates.
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "uavtrack/io/scan.hpp"

namespace uavtrack {

class ScanCutter {
 public:
  /// Scans cover [origin + k * period, origin + (k + 1) * period), origin being the first
  /// frame's start. Scans without points are not emitted.
  ScanCutter(std::int64_t period_ns, std::function<void(const ScanBuffer&)> emit);

  /// Frames must come with non-decreasing start times (std::invalid_argument otherwise).
  /// Every scan that ends before this frame's start is emitted first, points in time order.
  void push(const ScanBuffer& frame);
  void finish();  // emits what is left

 private:
  struct TimedPoint {
    std::int64_t t_ns;
    PointRecord p;
  };
  void emit_before(std::int64_t bin);

  std::int64_t period_ns_;
  std::function<void(const ScanBuffer&)> emit_;
  bool started_ = false;
  std::int64_t origin_ns_ = 0;
  std::int64_t last_start_ns_ = 0;
  std::map<std::int64_t, std::vector<TimedPoint>> bins_;
  ScanBuffer out_;
};

}  // namespace uavtrack
