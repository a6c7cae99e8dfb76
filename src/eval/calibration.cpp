// calibrate(): the coarse clock offset from the speed profiles, the trimmed rigid fit at the best
// candidates, then offset and transform refined together on a truncated quadratic loss.
#include "uavtrack/eval/calibration.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "calibration_steps.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace {

using detail::Pairs;
using detail::TrimmedFit;

std::string metres(double v) {
  char s[32];
  std::snprintf(s, sizeof s, "%.2f m", v);
  return s;
}

[[noreturn]] void refuse(const std::filesystem::path& source, const std::string& why) {
  throw InputError(source, "calibration", why);
}

// Hover and straight lines leave the offset or a rotation undetermined.
void check_spread(const Eigen::Vector3d& spread, const CalibrationOptions& o,
                  const std::filesystem::path& source, const char* whose) {
  if (spread(0) < o.min_extent_m)
    refuse(source, std::string(whose) + " spread " + metres(spread(0)) +
                       " at most: the UAV hovers, so the clock offset and the rotation are "
                       "unobservable (fly it around)");
  if (spread(1) < o.min_spread_m)
    refuse(source, std::string(whose) + " lie along a line (" + metres(spread(0)) + " along it, " +
                       metres(spread(1)) +
                       " across): the rotation about it is unobservable (fly a curve)");
}

// The 90th percentile of the ground truth's speed between consecutive poses within [t0, t1].
double speed_p90(const Trajectory& gt, double t0, double t1) {
  std::vector<double> speeds;
  for (std::size_t i = 1; i < gt.size(); ++i) {
    const double dt = gt.stamps[i] - gt.stamps[i - 1];
    if (gt.stamps[i - 1] >= t0 && gt.stamps[i] <= t1 && dt > 0)
      speeds.push_back((gt.positions[i] - gt.positions[i - 1]).norm() / dt);
  }
  if (speeds.empty()) return 0;
  const auto at = speeds.begin() + static_cast<long>(0.9 * static_cast<double>(speeds.size() - 1));
  std::nth_element(speeds.begin(), at, speeds.end());
  return *at;
}

std::string offset_caveat(double sigma_s, double speed_mps) {
  char s[360];
  std::snprintf(s, sizeof s,
                "the clock offset is determined to +-%.1f ms only (95 %%, two standard errors): "
                "the flight constrains it no better (a speed that barely changes lets an offset "
                "trade against a rotation); at its 90th-percentile speed of %.2f m/s that moves "
                "a position by %.1f mm",
                2e3 * sigma_s, speed_mps, 2e3 * sigma_s * speed_mps);
  return s;
}

struct OffsetCandidate {
  double offset = 0;
  TrimmedFit fit;
};

// Which of the candidates fits best, judged at one threshold (the tightest fit's): each fit's
// own (3 robust sigmas of its residuals) is wide at a wrong offset, where it then counts every
// sample an inlier, more than the right offset keeps of a noisy track. A track sample the
// ground truth does not cover at an offset counts as an outlier there: a periodic flight's
// speeds also match at a lag that overlaps a part of the track only.
std::size_t least_loss(const std::vector<OffsetCandidate>& fitted, const std::vector<Pairs>& pairs,
                       double threshold, std::size_t track_size) {
  std::size_t best = 0;
  double best_loss = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < fitted.size(); ++k) {
    const auto covered = static_cast<double>(pairs[k].sensor.size());
    const double uncovered = static_cast<double>(track_size) - covered;
    const double loss = covered * truncated_loss(pairs[k], fitted[k].fit.alignment, threshold) +
                        uncovered * threshold * threshold;
    if (loss < best_loss) best = k, best_loss = loss;
  }
  return best;
}

OffsetCandidate best_coarse(std::span<const TrackSample> track, const Trajectory& gt,
                            const std::filesystem::path& source, const CalibrationOptions& o) {
  std::vector<double> tt, gt_t;
  std::vector<Eigen::Vector3d> tp, gt_p;
  for (const TrackSample& s : track) tt.push_back(s.t), tp.push_back(s.p);
  for (std::size_t i = 0; i < gt.size(); ++i)
    gt_t.push_back(gt.stamps[i]), gt_p.push_back(gt.positions[i]);
  const detail::SpeedProfile a =
      detail::speed_profile(tt, tp, o.grid_s, o.speed_window_s, o.max_gap_s);
  const detail::SpeedProfile b =
      detail::speed_profile(gt_t, gt_p, o.grid_s, o.speed_window_s, o.max_gap_s);
  const auto valid = static_cast<std::size_t>(std::count(a.valid.begin(), a.valid.end(), 1));
  const auto overlap = std::max<std::size_t>(
      20, static_cast<std::size_t>(o.min_overlap_share * static_cast<double>(valid)));
  std::vector<OffsetCandidate> fitted;
  std::vector<Pairs> pairs;
  double threshold = std::numeric_limits<double>::infinity();
  for (const double offset : detail::coarse_offsets(a, b, overlap, o.candidates)) {
    Pairs p = detail::associate_at(track, gt, offset, o.max_gap_s);
    TrimmedFit fit = detail::trimmed_fit(p, o.inlier_floor_m, o.inlier_cap_m);
    if (!fit.ok) continue;
    threshold = std::min(threshold, fit.threshold_m);
    fitted.push_back({offset, std::move(fit)});
    pairs.push_back(std::move(p));
  }
  if (fitted.empty())
    refuse(source,
           "the track's speed and the ground truth's match at no clock offset overlapping " +
               std::to_string(static_cast<int>(o.min_overlap_share * 100)) +
               " % of the track: is it the same flight?");
  return std::move(fitted[least_loss(fitted, pairs, threshold, track.size())]);
}

}  // namespace

CalibrationInfo Calibration::info() const {
  CalibrationInfo c;
  c.method =
      "robust-track measurements at their returns' time, speed-profile cross-correlation, "
      "trimmed Umeyama, joint offset refinement";
  c.clock_offset_s = clock_offset_s;
  c.residual_rms_m = residual_rms_m;
  c.inlier_share = samples > 0 ? static_cast<double>(inliers) / static_cast<double>(samples) : 0;
  c.samples = samples;
  c.inliers = inliers;
  c.standard_error = standard_error;
  return c;
}

std::vector<TrackSample> track_samples(const TrackableRecording& recording,
                                       const TrackerConfig& config) {
  std::span<const ScanView> scans = recording.scans();
  TrackStart start = recording.start();
  start.position_known = false;
  // The start time is the ground truth's, maybe on another clock: the scans' own instead.
  if (!scans.empty()) start.stamp_s = scans.front().start_s();
  // Started where the UAV is first seen moving, the tracker follows it as with a known start
  // (its own acquisition may lock onto clutter); 2 s before, to learn the scene around it.
  if (const auto seen = detail::first_moving_target(scans, start.target_radius_m)) {
    start.position_known = true;
    start.position_sensor = seen->p;
    start.stamp_s = seen->t;
    std::size_t first = 0;
    while (first + 1 < scans.size() && scans[first + 1].start_s() < seen->t - 2.0) ++first;
    scans = scans.subspan(first);
  }
  std::vector<TrackSample> samples;
  for (const FrameResult& f : track(scans, start, config))
    if (f.tracked && f.measured && f.measured_s >= start.stamp_s)
      samples.push_back({f.measured_s, f.measurement});
  return samples;
}

Calibration calibrate(std::span<const TrackSample> track, const Trajectory& ground_truth,
                      const std::filesystem::path& source, const CalibrationOptions& o) {
  if (ground_truth.size() < 2) refuse(source, "the recording has no ground truth to calibrate on");
  if (track.size() < o.min_samples)
    refuse(source, "the tracker found the UAV in only " + std::to_string(track.size()) +
                       " frames (at least " + std::to_string(o.min_samples) + " needed)");
  std::vector<Eigen::Vector3d> tracked;
  for (const TrackSample& s : track) tracked.push_back(s.p);
  check_spread(detail::principal_spread(tracked), o, source, "the tracked positions");

  OffsetCandidate coarse = best_coarse(track, ground_truth, source, o);
  Alignment alignment = coarse.fit.alignment;
  const double threshold = coarse.fit.threshold_m;
  // Coarse: within coarse_tolerance_s, searched at 5 ms; then to a fraction of a millisecond.
  const int steps = std::max(2, static_cast<int>(std::lround(2 * o.coarse_tolerance_s / 0.005)));
  double offset = detail::refine_offset(track, ground_truth, coarse.offset, o.coarse_tolerance_s,
                                        steps, alignment, threshold, o.max_gap_s);
  offset = detail::refine_offset(track, ground_truth, offset, 0.005, 20, alignment, threshold,
                                 o.max_gap_s);

  const Pairs pairs = detail::associate_at(track, ground_truth, offset, o.max_gap_s);
  const TrimmedFit fit = detail::trimmed_fit(pairs, o.inlier_floor_m, o.inlier_cap_m);
  if (!fit.ok) refuse(source, "no rigid transform fits the track at the refined clock offset");
  std::vector<Eigen::Vector3d> inliers;
  for (std::size_t i = 0; i < pairs.sensor.size(); ++i)
    if (fit.inlier[i]) inliers.push_back(pairs.sensor[i]);
  Calibration c;
  c.clock_offset_s = offset;
  c.samples = pairs.sensor.size();
  c.inliers = fit.inliers;
  c.residual_rms_m = fit.rms_m;
  c.spread_m = detail::principal_spread(inliers);
  check_spread(c.spread_m, o, source, "the positions that fit");
  if (c.samples < o.min_samples)
    refuse(source, "only " + std::to_string(c.samples) +
                       " tracked frames fall within the ground truth (at least " +
                       std::to_string(o.min_samples) + " needed)");
  if (c.info().inlier_share < o.min_inlier_share)
    refuse(source, "only " + std::to_string(static_cast<int>(100 * c.info().inlier_share)) +
                       " % of the tracked positions fit one rigid transform (within " +
                       metres(fit.threshold_m) + "): the track followed something else");
  Eigen::Affine3d t = Eigen::Translation3d(fit.alignment.translation) * fit.alignment.rotation;
  c.sensor_to_world = t.matrix();
  c.standard_error = detail::jackknife(track, ground_truth, offset, fit.alignment, threshold,
                                       o.jackknife_blocks, o);
  if (2 * c.standard_error.clock_offset_s > o.offset_error_caveat_s)
    c.caveat =
        offset_caveat(c.standard_error.clock_offset_s,
                      speed_p90(ground_truth, track.front().t + offset, track.back().t + offset));
  return c;
}

Calibration calibrate(const TrackableRecording& recording, const TrackerConfig& config,
                      const CalibrationOptions& options) {
  return calibrate(track_samples(recording, config), recording.recording().ground_truth(),
                   recording.recording().path(), options);
}

}  // namespace uavtrack
