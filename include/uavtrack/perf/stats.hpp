#pragma once
// The statistics of per-repetition benchmark times: a robust summary and the Mann-Whitney U
// test that decides whether two runs differ.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace uavtrack::perf {

/// Median absolute deviation from the median (unscaled: no 1.4826 factor).
double median_absolute_deviation(const std::vector<double>& values);

/// Google Benchmark's tools/compare.py: no U test under 2 repetitions a side, and results are
/// "unreliable" under 9.
inline constexpr std::size_t kUTestMinRepetitions = 2;
inline constexpr std::size_t kUTestOptimalRepetitions = 9;

struct UTest {
  double u = 0;        // U of the first sample (pairs where it is the larger, ties count half)
  double p_value = 1;  // two-sided
  bool exact = false;  // exact null distribution (else normal approximation)
};

/// Two-sided Mann-Whitney U test as scipy.stats.mannwhitneyu(a, b, alternative='two-sided')
/// (scipy >= 1.7, method 'auto', which compare.py calls): exact when one sample has at most 8
/// values and there are no ties, otherwise the normal approximation with tie and continuity
/// corrections. Empty samples give nullopt.
std::optional<UTest> mann_whitney_u(std::span<const double> a, std::span<const double> b);

struct TimeStat {
  double median_ns = 0;
  double mad_ns = 0;
  std::vector<double> samples_ns;  // one per repetition, rounded to kSampleDigits digits
};
inline constexpr int kSampleDigits = 5;

/// Builds a TimeStat from raw per-repetition times.
TimeStat time_stat(std::vector<double> samples_ns);

}  // namespace uavtrack::perf
