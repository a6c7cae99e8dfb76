// Per-part latency percentiles over the frames (numpy's default linear interpolation).
#include <algorithm>
#include <cmath>

#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

double percentile(const std::vector<double>& sorted, double p) {
  const double rank = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return sorted[below] + (rank - static_cast<double>(below)) * (sorted[above] - sorted[below]);
}

Percentiles percentiles(std::vector<double> values) {
  if (values.empty()) return {};
  std::sort(values.begin(), values.end());
  return {percentile(values, 50), percentile(values, 95), percentile(values, 99), values.back()};
}

template <typename Part>
Percentiles of(const std::vector<FrameResult>& frames, Part part) {
  std::vector<double> values;
  values.reserve(frames.size());
  for (const FrameResult& f : frames) values.push_back(part(f));
  return percentiles(std::move(values));
}

}  // namespace

LatencyStats latency_stats(const std::vector<FrameResult>& frames) {
  return {of(frames, [](const FrameResult& f) { return f.integrate_s; }),
          of(frames, [](const FrameResult& f) { return f.search_s; }),
          of(frames, [](const FrameResult& f) { return f.filter_s; }),
          of(frames, [](const FrameResult& f) { return f.integrate_s + f.search_s + f.filter_s; })};
}

}  // namespace uavtrack
