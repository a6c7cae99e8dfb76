#include "uavtrack/io/recut.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace uavtrack {

ScanCutter::ScanCutter(std::int64_t period_ns, std::function<void(const ScanBuffer&)> emit)
    : period_ns_(period_ns), emit_(std::move(emit)) {
  if (period_ns_ <= 0) throw std::invalid_argument("ScanCutter: the period must be positive");
}

void ScanCutter::push(const ScanBuffer& frame) {
  if (!started_) {
    origin_ns_ = frame.start_ns;
    started_ = true;
  } else if (frame.start_ns < last_start_ns_) {
    throw std::invalid_argument("ScanCutter: frame at " + std::to_string(frame.start_ns) +
                                " ns comes after one at " + std::to_string(last_start_ns_) + " ns");
  }
  last_start_ns_ = frame.start_ns;
  // No later point can be earlier than this frame's start (offsets are unsigned).
  emit_before((frame.start_ns - origin_ns_) / period_ns_);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const std::int64_t t = frame.start_ns + frame.offset_ns[i];
    PointRecord p{frame.x[i],   frame.y[i],    frame.z[i], frame.reflectivity[i],
                  frame.tag[i], frame.line[i], 0};
    bins_[(t - origin_ns_) / period_ns_].push_back({t, p});
  }
}

void ScanCutter::finish() {
  emit_before(INT64_MAX);
}

void ScanCutter::emit_before(std::int64_t bin) {
  while (!bins_.empty() && bins_.begin()->first < bin) {
    auto& [k, points] = *bins_.begin();
    std::stable_sort(points.begin(), points.end(),
                     [](const TimedPoint& a, const TimedPoint& b) { return a.t_ns < b.t_ns; });
    out_.clear();
    out_.start_ns = origin_ns_ + k * period_ns_;
    out_.reserve(points.size());
    for (TimedPoint& tp : points) {
      tp.p.offset_ns = static_cast<std::uint32_t>(tp.t_ns - out_.start_ns);
      out_.push_back(tp.p);
    }
    bins_.erase(bins_.begin());
    emit_(out_);
  }
}

}  // namespace uavtrack
