#pragma once
// Summary statistics for plots and tables (no OpenCV).
#include <cstddef>
#include <vector>

namespace uavtrack::report {

/// Linear-interpolation quantile (numpy's default) of sorted values; q in [0, 1].
double quantile_sorted(const std::vector<double>& sorted, double q);

/// Tukey's boxplot: quartiles, median, whiskers at the most extreme data within 1.5 IQR of the
/// box, everything beyond as outliers.
struct BoxStats {
  double q1 = 0, median = 0, q3 = 0, mean = 0;
  double whisker_lo = 0, whisker_hi = 0;
  std::vector<double> outliers;
  std::size_t count = 0;
};
BoxStats box_stats(std::vector<double> values);

}  // namespace uavtrack::report
