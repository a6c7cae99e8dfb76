#pragma once
// Order statistics computed the way numpy computes them, in one place, so APE tables, latency
// percentiles, boxplots and performance records agree to the last bit.
#include <vector>

namespace uavtrack {

/// numpy.median: the mean of the two middle values for an even count; NaN when empty.
double median(std::vector<double> values);

/// numpy.quantile's default (linear interpolation) of ascending values; q in [0, 1], 0 when empty.
double quantile_sorted(const std::vector<double>& sorted, double q);

}  // namespace uavtrack
