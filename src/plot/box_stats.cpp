#include "uavtrack/plot/box_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "uavtrack/core/stats.hpp"

namespace uavtrack::plot {

BoxStats box_stats(std::vector<double> values) {
  std::erase_if(values, [](double v) { return !std::isfinite(v); });
  BoxStats s;
  s.count = values.size();
  if (values.empty()) return s;
  std::sort(values.begin(), values.end());
  s.q1 = quantile_sorted(values, 0.25);
  s.median = quantile_sorted(values, 0.5);
  s.q3 = quantile_sorted(values, 0.75);
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  const double iqr = s.q3 - s.q1;
  const double lo_fence = s.q1 - 1.5 * iqr, hi_fence = s.q3 + 1.5 * iqr;
  s.whisker_lo = *std::lower_bound(values.begin(), values.end(), lo_fence);
  s.whisker_hi = *(std::upper_bound(values.begin(), values.end(), hi_fence) - 1);
  for (double v : values)
    if (v < lo_fence || v > hi_fence) s.outliers.push_back(v);
  return s;
}

}  // namespace uavtrack::plot
