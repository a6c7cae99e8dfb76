// Per-part latency percentiles over the frames (numpy's default linear interpolation).
#include <algorithm>

#include "uavtrack/core/stats.hpp"
#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

Percentiles percentiles(ScratchVector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  return {quantile_sorted(values, 0.50), quantile_sorted(values, 0.95),
          quantile_sorted(values, 0.99), values.back()};
}

template <typename Part>
Percentiles of(const FrameResults& frames, Part part) {
  ScratchVector<double> values;
  values.reserve(frames.size());
  for (const FrameResult& f : frames)
    if (!f.predicted) values.push_back(part(f));  // a prediction between frames costs nothing
  return percentiles(std::move(values));
}

}  // namespace

LatencyStats latency_stats(const FrameResults& frames) {
  return {of(frames, [](const FrameResult& f) { return f.integrate_s; }),
          of(frames, [](const FrameResult& f) { return f.search_s; }),
          of(frames, [](const FrameResult& f) { return f.filter_s; }),
          of(frames, [](const FrameResult& f) { return f.integrate_s + f.search_s + f.filter_s; })};
}

}  // namespace uavtrack
