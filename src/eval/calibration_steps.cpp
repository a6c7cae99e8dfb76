#include "calibration_steps.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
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

struct Correlation {
  double r = -2;
  std::size_t pairs = 0;
};

Correlation pearson(const SpeedProfile& a, const SpeedProfile& b, long lag) {
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  std::size_t n = 0;
  const long first = std::max(0L, -lag);
  const long last =
      std::min(static_cast<long>(a.speed.size()), static_cast<long>(b.speed.size()) - lag);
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

// The truncated quadratic loss at `offset`: pairs within `threshold` of `start` refitted, then
// truncated_loss.
double loss_at(std::span<const TrackSample> track, const Trajectory& gt, double offset,
               const Alignment& start, double threshold, double max_gap_s,
               Alignment* refitted = nullptr) {
  const Pairs pairs = detail::associate_at(track, gt, offset, max_gap_s);
  std::vector<Eigen::Vector3d> from, to;
  for (std::size_t i = 0; i < pairs.sensor.size(); ++i)
    if ((start.rotation * pairs.sensor[i] + start.translation - pairs.world[i]).norm() < threshold)
      from.push_back(pairs.sensor[i]), to.push_back(pairs.world[i]);
  if (from.size() < 3) return std::numeric_limits<double>::infinity();
  Alignment a;
  try {
    a = umeyama(from, to, false);
  } catch (const std::invalid_argument&) {
    return std::numeric_limits<double>::infinity();
  }
  if (refitted) *refitted = a;
  return truncated_loss(pairs, a, threshold);
}

}  // namespace

SpeedProfile speed_profile(std::span<const double> t, std::span<const Eigen::Vector3d> p, double dt,
                           double half_window_s, double max_gap_s) {
  SpeedProfile out;
  out.dt = dt;
  if (t.size() < 2) return out;
  out.t0 = t.front();
  const std::size_t m = t.size();
  // Prefix sums of u = t - t0, u^2, p and u p: each window's least-squares slope in O(1). The
  // shift keeps u small (a Unix-time clock's 1.7e9 squared would lose the window's digits).
  std::vector<double> su(m + 1, 0), suu(m + 1, 0);
  std::vector<Eigen::Vector3d> sp(m + 1, Eigen::Vector3d::Zero()), sup = sp;
  std::vector<std::size_t> gaps(m, 0);  // gaps[i]: spacings over max_gap_s among the first i
  for (std::size_t i = 0; i < m; ++i) {
    const double u = t[i] - out.t0;
    su[i + 1] = su[i] + u, suu[i + 1] = suu[i] + u * u;
    sp[i + 1] = sp[i] + p[i], sup[i + 1] = sup[i] + u * p[i];
    if (i + 1 < m) gaps[i + 1] = gaps[i] + (t[i + 1] - t[i] > max_gap_s ? 1 : 0);
  }
  const auto n = static_cast<std::size_t>(std::floor((t.back() - t.front()) / dt)) + 1;
  out.speed.assign(n, 0.0);
  out.valid.assign(n, 0);
  std::size_t lo = 0, hi = 0;  // the window's samples: [lo, hi)
  for (std::size_t i = 0; i < n; ++i) {
    const double centre = out.t0 + static_cast<double>(i) * dt;
    while (lo < m && t[lo] < centre - half_window_s) ++lo;
    while (hi < m && t[hi] <= centre + half_window_s) ++hi;
    if (hi < lo + 3) continue;
    // Covered end to end: no gap inside, none at either edge.
    if (gaps[hi - 1] != gaps[lo] || t[lo] - (centre - half_window_s) > max_gap_s ||
        (centre + half_window_s) - t[hi - 1] > max_gap_s)
      continue;
    const double k = static_cast<double>(hi - lo);
    const double mean_u = (su[hi] - su[lo]) / k;
    const double var_u = (suu[hi] - suu[lo]) / k - mean_u * mean_u;
    if (!(var_u > 0)) continue;
    const Eigen::Vector3d mean_p = (sp[hi] - sp[lo]) / k;
    const Eigen::Vector3d cov_up = (sup[hi] - sup[lo]) / k - mean_u * mean_p;
    out.speed[i] = (cov_up / var_u).norm();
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
    if (std::none_of(kept.begin(), kept.end(),
                     [&](std::size_t q) { return (k > q ? k - q : q - k) < apart; }))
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
      residual[i] =
          (fit.alignment.rotation * pairs.sensor[i] + fit.alignment.translation - pairs.world[i])
              .norm();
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

double truncated_loss(const Pairs& pairs, const Alignment& a, double threshold) {
  double loss = 0;
  for (std::size_t i = 0; i < pairs.sensor.size(); ++i) {
    const double r = (a.rotation * pairs.sensor[i] + a.translation - pairs.world[i]).norm();
    loss += std::min(r * r, threshold * threshold);
  }
  return loss / static_cast<double>(pairs.sensor.size());
}

double refine_offset(std::span<const TrackSample> track, const Trajectory& gt, double centre,
                     double half_width, int steps, Alignment& alignment, double threshold,
                     double max_gap_s) {
  const double h = 2 * half_width / steps;
  std::vector<double> loss(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k)
    loss[static_cast<std::size_t>(k)] =
        loss_at(track, gt, centre - half_width + k * h, alignment, threshold, max_gap_s);
  const auto best =
      static_cast<std::size_t>(std::min_element(loss.begin(), loss.end()) - loss.begin());
  double offset = centre - half_width + static_cast<double>(best) * h;
  if (best > 0 && best < loss.size() - 1) {
    const double l = loss[best - 1], m = loss[best], r = loss[best + 1];
    const double curvature = l - 2 * m + r;
    if (curvature > 0) offset += 0.5 * h * (l - r) / curvature;
  }
  loss_at(track, gt, offset, alignment, threshold, max_gap_s, &alignment);
  return offset;
}

}  // namespace uavtrack::detail
