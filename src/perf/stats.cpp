// Order statistics and the Mann-Whitney U test behind `uavtrack perf compare`.
#include "uavtrack/perf/stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "uavtrack/core/stats.hpp"

namespace uavtrack::perf {

double median_absolute_deviation(const std::vector<double>& values) {
  const double centre = median(values);
  std::vector<double> deviations(values.size());
  std::transform(values.begin(), values.end(), deviations.begin(),
                 [centre](double v) { return std::abs(v - centre); });
  return median(std::move(deviations));
}

namespace {

struct Ranking {
  double rank_sum_a = 0;  // ranks of the first sample (1-based, ties averaged)
  double tie_term = 0;    // sum of t^3 - t over groups of t equal values
};

Ranking rank(std::span<const double> a, std::span<const double> b) {
  struct Value {
    double v;
    bool from_a;
  };
  std::vector<Value> all;
  all.reserve(a.size() + b.size());
  for (double v : a) all.push_back({v, true});
  for (double v : b) all.push_back({v, false});
  std::sort(all.begin(), all.end(), [](const Value& l, const Value& r) { return l.v < r.v; });

  Ranking result;
  for (std::size_t first = 0; first < all.size();) {
    std::size_t last = first;
    while (last + 1 < all.size() && all[last + 1].v == all[first].v) ++last;
    const double t = static_cast<double>(last - first + 1);
    const double mean_rank = 0.5 * static_cast<double>(first + last) + 1.0;
    for (std::size_t k = first; k <= last; ++k)
      if (all[k].from_a) result.rank_sum_a += mean_rank;
    result.tie_term += t * t * t - t;
    first = last + 1;
  }
  return result;
}

/// P(U >= u) under the null hypothesis for samples of m and n distinct values. The largest of
/// the m + n values comes from the first sample with probability m / (m + n) and then beats all
/// n values of the second; building the distribution up over n keeps only m + 1 rows alive.
double exact_upper_tail(std::size_t m, std::size_t n, double u) {
  // row[i][k] = P(U = k) for i values of the first sample and j of the second (j so far).
  std::vector<std::vector<double>> row(m + 1);
  for (std::size_t i = 0; i <= m; ++i) row[i] = {1.0};  // j = 0: U = 0 surely
  for (std::size_t j = 1; j <= n; ++j) {
    std::vector<std::vector<double>> next(m + 1);
    next[0] = {1.0};
    for (std::size_t i = 1; i <= m; ++i) {
      next[i].assign(i * j + 1, 0.0);
      const double p_a = static_cast<double>(i) / static_cast<double>(i + j);
      for (std::size_t k = 0; k < next[i - 1].size(); ++k) next[i][k + j] += p_a * next[i - 1][k];
      for (std::size_t k = 0; k < row[i].size(); ++k) next[i][k] += (1.0 - p_a) * row[i][k];
    }
    row = std::move(next);
  }
  const std::vector<double>& pmf = row[m];
  const auto from = static_cast<std::size_t>(std::max(0.0, std::ceil(u)));
  double tail = 0;
  for (std::size_t k = from; k < pmf.size(); ++k) tail += pmf[k];
  return tail;
}

}  // namespace

std::optional<UTest> mann_whitney_u(std::span<const double> a, std::span<const double> b) {
  if (a.empty() || b.empty()) return std::nullopt;
  const double n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
  const Ranking r = rank(a, b);
  const double u1 = r.rank_sum_a - n1 * (n1 + 1) / 2;
  const double u = std::max(u1, n1 * n2 - u1);  // two-sided: the larger tail, doubled

  UTest test;
  test.u = u1;
  test.exact = (a.size() <= 8 || b.size() <= 8) && r.tie_term == 0;
  double p;
  if (test.exact) {
    // The null distribution of U is the same for (m, n) and (n, m): keep the short side as m.
    p = 2 * exact_upper_tail(std::min(a.size(), b.size()), std::max(a.size(), b.size()), u);
  } else {
    const double n = n1 + n2;
    const double sigma = std::sqrt(n1 * n2 / 12 * ((n + 1) - r.tie_term / (n * (n - 1))));
    const double z = (u - n1 * n2 / 2 - 0.5) / sigma;     // continuity correction
    p = sigma > 0 ? std::erfc(z / std::sqrt(2.0)) : 1.0;  // 2 * normal survival function
  }
  test.p_value = std::clamp(p, 0.0, 1.0);
  return test;
}

TimeStat time_stat(std::vector<double> samples_ns) {
  TimeStat stat;
  stat.median_ns = median(samples_ns);
  stat.mad_ns = median_absolute_deviation(samples_ns);
  for (double& s : samples_ns) {
    if (s == 0 || !std::isfinite(s)) continue;
    const double scale = std::pow(10.0, kSampleDigits - 1 - std::floor(std::log10(std::abs(s))));
    s = std::round(s * scale) / scale;
  }
  stat.samples_ns = std::move(samples_ns);
  return stat;
}

}  // namespace uavtrack::perf
