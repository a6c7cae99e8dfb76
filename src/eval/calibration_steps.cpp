#include "calibration_steps.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "uavtrack/track/background.hpp"

namespace uavtrack::detail {
namespace {

// The value at `t` of samples (ts, ps) from index `k` on (advanced as t grows); false in a gap.
bool interpolate(std::span<const double> ts, std::span<const Eigen::Vector3d> ps, double t,
                 double max_gap_s, std::size_t& k, Eigen::Vector3d& out) {
  while (k + 1 < ts.size() && ts[k + 1] < t) ++k;
  if (k + 1 >= ts.size() || t < ts[k] || ts[k + 1] - ts[k] > max_gap_s) return false;
  const double a = (t - ts[k]) / (ts[k + 1] - ts[k]);
  out = (1 - a) * ps[k] + a * ps[k + 1];
  return true;
}

constexpr int kHalfBaseline = 2;  // grid steps either side of the central difference

struct Correlation {
  double r = -2;
  std::size_t pairs = 0;
};

Correlation pearson(const SpeedProfile& a, const SpeedProfile& b, long lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  std::size_t n = 0;
  const long first = std::max(0L, -lag);
  const long last = std::min(static_cast<long>(a.speed.size()), static_cast<long>(b.speed.size()) - lag);
  for (long i = first; i < last; ++i) {
    const auto ia = static_cast<std::size_t>(i), ib = static_cast<std::size_t>(i + lag);
    if (!a.valid[ia] || !b.valid[ib]) continue;
    const double x = a.speed[ia], y = b.speed[ib];
    sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
    ++n;
  }
  if (n < 2) return {};
  const double nn = static_cast<double>(n);
  const double va = saa - sa * sa / nn, vb = sbb - sb * sb / nn;
  if (!(va > 1e-12) || !(vb > 1e-12)) return {-2, n};
  return {(sab - sa * sb / nn) / std::sqrt(va * vb), n};
}

}  // namespace

SpeedProfile speed_profile(std::span<const double> t, std::span<const Eigen::Vector3d> p,
                           double dt, double max_gap_s) {
  SpeedProfile out;
  out.dt = dt;
  if (t.size() < 2) return out;
  out.t0 = t.front();
  const auto n = static_cast<std::size_t>(std::floor((t.back() - t.front()) / dt)) + 1;
  std::vector<Eigen::Vector3d> grid(n);
  std::vector<char> have(n, 0);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i)
    have[i] = interpolate(t, p, out.t0 + static_cast<double>(i) * dt, max_gap_s, k, grid[i]);
  out.speed.assign(n, 0.0);
  out.valid.assign(n, 0);
  for (std::size_t i = kHalfBaseline; i + kHalfBaseline < n; ++i) {
    if (!have[i - kHalfBaseline] || !have[i + kHalfBaseline]) continue;
    out.speed[i] = (grid[i + kHalfBaseline] - grid[i - kHalfBaseline]).norm() / (2 * kHalfBaseline * dt);
    out.valid[i] = 1;
  }
  return out;
}

std::vector<double> coarse_offsets(const SpeedProfile& a, const SpeedProfile& b,
                                   std::size_t min_overlap, std::size_t count) {
  const long na = static_cast<long>(a.speed.size()), nb = static_cast<long>(b.speed.size());
  if (na == 0 || nb == 0) return {};
  std::vector<double> r(static_cast<std::size_t>(na + nb - 1), -2);
  for (long lag = -(na - 1); lag < nb; ++lag) {
    const Correlation c = pearson(a, b, lag);
    if (c.pairs >= min_overlap) r[static_cast<std::size_t>(lag + na - 1)] = c.r;
  }
  std::vector<std::size_t> peaks;
  for (std::size_t k = 0; k < r.size(); ++k) {
    if (r[k] <= -1.5) continue;
    if ((k > 0 && r[k - 1] > r[k]) || (k + 1 < r.size() && r[k + 1] > r[k])) continue;
    peaks.push_back(k);
  }
  std::sort(peaks.begin(), peaks.end(), [&](std::size_t x, std::size_t y) { return r[x] > r[y]; });
  const auto apart = static_cast<std::size_t>(std::ceil(1.0 / a.dt));
  std::vector<std::size_t> kept;
  for (const std::size_t k : peaks) {
    if (kept.size() >= count) break;
    if (std::none_of(kept.begin(), kept.end(), [&](std::size_t q) {
          return (k > q ? k - q : q - k) < apart;
        }))
      kept.push_back(k);
  }
  std::vector<double> offsets;
  for (const std::size_t k : kept) {
    const double lag = static_cast<double>(static_cast<long>(k) - (na - 1));
    offsets.push_back((b.t0 - a.t0) + lag * a.dt);
  }
  return offsets;
}

Pairs associate_at(std::span<const TrackSample> track, const Trajectory& ground_truth,
                   double offset_s, double max_gap_s) {
  Pairs pairs;
  const std::span<const double> ts(ground_truth.stamps.data(), ground_truth.size());
  const std::span<const Eigen::Vector3d> ps(ground_truth.positions.data(), ground_truth.size());
  std::size_t k = 0;
  Eigen::Vector3d q;
  for (const TrackSample& s : track) {
    if (!interpolate(ts, ps, s.t + offset_s, max_gap_s, k, q)) continue;
    pairs.sensor.push_back(s.p);
    pairs.world.push_back(q);
  }
  return pairs;
}

TrimmedFit trimmed_fit(const Pairs& pairs, double floor_m, double cap_m) {
  TrimmedFit fit;
  const std::size_t n = pairs.sensor.size();
  fit.inlier.assign(n, 1);
  std::vector<Eigen::Vector3d> from, to;
  std::vector<double> residual(n);
  constexpr int kRounds = 10;
  for (int round = 0; round < kRounds; ++round) {
    from.clear(), to.clear();
    for (std::size_t i = 0; i < n; ++i)
      if (fit.inlier[i]) from.push_back(pairs.sensor[i]), to.push_back(pairs.world[i]);
    if (from.size() < 3) return fit;
    try {
      fit.alignment = umeyama(from, to, false);
    } catch (const std::invalid_argument&) {
      fit.ok = false;
      return fit;
    }
    for (std::size_t i = 0; i < n; ++i)
      residual[i] = (fit.alignment.rotation * pairs.sensor[i] + fit.alignment.translation -
                     pairs.world[i]).norm();
    std::vector<double> sorted = residual;
    const auto mid = sorted.begin() + static_cast<long>(n / 2);
    std::nth_element(sorted.begin(), mid, sorted.end());
    fit.threshold_m = std::clamp(3 * 1.4826 * *mid, floor_m, cap_m);
    std::vector<char> next(n);
    for (std::size_t i = 0; i < n; ++i) next[i] = residual[i] < fit.threshold_m;
    fit.ok = true;
    if (next == fit.inlier && round > 0) break;
    fit.inlier = std::move(next);
  }
  double sse = 0;
  fit.inliers = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (fit.inlier[i]) sse += residual[i] * residual[i], ++fit.inliers;
  fit.rms_m = fit.inliers > 0 ? std::sqrt(sse / static_cast<double>(fit.inliers)) : 0;
  fit.ok = fit.ok && fit.inliers >= 3;
  return fit;
}

Eigen::Vector3d principal_spread(std::span<const Eigen::Vector3d> points) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(point_moments(points).covariance);
  const Eigen::Vector3d ev = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();  // ascending
  return {ev(2), ev(1), ev(0)};
}

}  // namespace uavtrack::detail
