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
#include "uavtrack/track/kf.hpp"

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
    refuse(source, std::string(whose) + " lie along a line (" + metres(spread(0)) +
                       " along it, " + metres(spread(1)) +
                       " across): the rotation about it is unobservable (fly a curve)");
}

// The truncated quadratic loss at `offset`: pairs within `threshold` of `start` refitted, then
// every pair's squared residual capped at threshold^2, per pair.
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
  double loss = 0;
  for (std::size_t i = 0; i < pairs.sensor.size(); ++i) {
    const double r = (a.rotation * pairs.sensor[i] + a.translation - pairs.world[i]).norm();
    loss += std::min(r * r, threshold * threshold);
  }
  if (refitted) *refitted = a;
  return loss / static_cast<double>(pairs.sensor.size());
}

// The offset minimising the loss within centre +- half_width, by a grid of `steps` then a
// parabola through the best point and its neighbours.
double refine_offset(std::span<const TrackSample> track, const Trajectory& gt, double centre,
                     double half_width, int steps, Alignment& alignment, double threshold,
                     double max_gap_s) {
  const double h = 2 * half_width / steps;
  std::vector<double> loss(static_cast<std::size_t>(steps) + 1);
  for (int k = 0; k <= steps; ++k)
    loss[static_cast<std::size_t>(k)] =
        loss_at(track, gt, centre - half_width + k * h, alignment, threshold, max_gap_s);
  const auto best = static_cast<std::size_t>(std::min_element(loss.begin(), loss.end()) - loss.begin());
  double offset = centre - half_width + static_cast<double>(best) * h;
  if (best > 0 && best < loss.size() - 1) {
    const double l = loss[best - 1], m = loss[best], r = loss[best + 1];
    const double curvature = l - 2 * m + r;
    if (curvature > 0) offset += 0.5 * h * (l - r) / curvature;
  }
  loss_at(track, gt, offset, alignment, threshold, max_gap_s, &alignment);
  return offset;
}

struct OffsetCandidate {
  double offset = 0;
  TrimmedFit fit;
};

OffsetCandidate best_coarse(std::span<const TrackSample> track, const Trajectory& gt,
                      const std::filesystem::path& source, const CalibrationOptions& o) {
  std::vector<double> tt, gt_t;
  std::vector<Eigen::Vector3d> tp, gt_p;
  for (const TrackSample& s : track) tt.push_back(s.t), tp.push_back(s.p);
  for (std::size_t i = 0; i < gt.size(); ++i)
    gt_t.push_back(gt.stamps[i]), gt_p.push_back(gt.positions[i]);
  const detail::SpeedProfile a = detail::speed_profile(tt, tp, o.grid_s, o.max_gap_s);
  const detail::SpeedProfile b = detail::speed_profile(gt_t, gt_p, o.grid_s, o.max_gap_s);
  const auto valid = static_cast<std::size_t>(std::count(a.valid.begin(), a.valid.end(), 1));
  const auto overlap = std::max<std::size_t>(
      20, static_cast<std::size_t>(o.min_overlap_share * static_cast<double>(valid)));
  OffsetCandidate best;
  for (const double offset : detail::coarse_offsets(a, b, overlap, o.candidates)) {
    const Pairs pairs = detail::associate_at(track, gt, offset, o.max_gap_s);
    TrimmedFit fit = detail::trimmed_fit(pairs, o.inlier_floor_m, o.inlier_cap_m);
    if (!fit.ok) continue;
    if (!best.fit.ok || fit.inliers > best.fit.inliers ||
        (fit.inliers == best.fit.inliers && fit.rms_m < best.fit.rms_m))
      best = {offset, std::move(fit)};
  }
  if (!best.fit.ok)
    refuse(source,
           "the track's speed and the ground truth's match at no clock offset overlapping " +
               std::to_string(static_cast<int>(o.min_overlap_share * 100)) +
               " % of the track: is it the same flight?");
  return best;
}

}  // namespace

CalibrationInfo Calibration::info() const {
  CalibrationInfo c;
  c.method = "robust-track, speed-profile cross-correlation, trimmed Umeyama, joint offset refinement";
  c.clock_offset_s = clock_offset_s;
  c.residual_rms_m = residual_rms_m;
  c.inlier_share = samples > 0 ? static_cast<double>(inliers) / static_cast<double>(samples) : 0;
  c.samples = samples;
  c.inliers = inliers;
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
    if (f.tracked && f.detected && !f.predicted && f.stamp_s >= start.stamp_s)
      samples.push_back({f.stamp_s, f.estimate});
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
  // Coarse: within a grid step or two; then to a fraction of a millisecond.
  double offset = refine_offset(track, ground_truth, coarse.offset, 2 * o.grid_s, 40, alignment,
                                threshold, o.max_gap_s);
  offset = refine_offset(track, ground_truth, offset, 0.005, 20, alignment, threshold, o.max_gap_s);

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
  return c;
}

Calibration calibrate(const TrackableRecording& recording, const TrackerConfig& config,
                      const CalibrationOptions& options) {
  TrackerConfig stiff = config;
  stiff.filter_params.get<KfParams>().sigma_a = options.tracker_sigma_a;
  return calibrate(track_samples(recording, stiff), recording.recording().ground_truth(),
                   recording.recording().path(), options);
}

}  // namespace uavtrack
