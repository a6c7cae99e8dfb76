#pragma once
// Order statistics computed the way numpy computes them, in one place, so APE tables, latency
// percentiles, boxplots and performance records agree to the last bit.
#include <span>
#include <vector>

namespace uavtrack {

/// numpy.median: the mean of the two middle values for an even count; NaN when empty.
double median(std::vector<double> values);
/// The same, reordering `values` in place (no copy: for arrays as long as a recording).
double median_in_place(std::span<double> values);

/// numpy.quantile's default (linear interpolation) of ascending values; q in [0, 1], 0 when empty.
double quantile_sorted(std::span<const double> sorted, double q);

}  // namespace uavtrack
