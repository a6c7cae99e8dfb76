#pragma once
// The boxplot's summary of a sample (no OpenCV).
#include <cstddef>
#include <vector>

namespace uavtrack::plot {

/// Tukey's boxplot: quartiles, median, whiskers at the most extreme data within 1.5 IQR of the
/// box, everything beyond as outliers.
struct BoxStats {
  double q1 = 0, median = 0, q3 = 0, mean = 0;
  double whisker_lo = 0, whisker_hi = 0;
  std::vector<double> outliers;
  std::size_t count = 0;
};
BoxStats box_stats(std::vector<double> values);

}  // namespace uavtrack::plot
