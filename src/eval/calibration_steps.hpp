#pragma once
// The steps of calibrate() (calibration.hpp), apart so each can be checked on hand-made data:
// the frame-free speed profiles and their cross-correlation (the coarse clock offset), the
// association at an offset, and the trimmed rigid fit.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "uavtrack/eval/ape.hpp"
#include "uavtrack/eval/calibration.hpp"

namespace uavtrack::detail {

/// Speed sampled every `dt` seconds from `t0`; valid[i] false where the positions have a gap.
struct SpeedProfile {
  double t0 = 0, dt = 0.05;
  std::vector<double> speed;
  std::vector<char> valid;
};

/// The speed of positions at times `t` (increasing) every `dt` from the first: at each grid
/// time the velocity of a straight line fitted (least squares) to the positions within
/// +-half_window_s, a window covered without a gap longer than max_gap_s. A fit, not a
/// difference of two samples, because the track's samples are single measurements (their
/// noise, differenced, would swamp a slow UAV's speed), and symmetric, so it does not shift
/// the profile in time.
SpeedProfile speed_profile(std::span<const double> t, std::span<const Eigen::Vector3d> p,
                           double dt, double half_window_s, double max_gap_s);

/// The offsets (b's clock minus a's) at which the profiles correlate best, best first: local
/// maxima of the Pearson correlation over lags with at least `min_overlap` valid pairs, at least
/// one second apart, `count` at most.
std::vector<double> coarse_offsets(const SpeedProfile& a, const SpeedProfile& b,
                                   std::size_t min_overlap, std::size_t count);

/// Track samples paired with the ground truth at t + offset (interpolated, not across a gap
/// longer than max_gap_s).
struct Pairs {
  std::vector<Eigen::Vector3d> sensor, world;
};
Pairs associate_at(std::span<const TrackSample> track, const Trajectory& ground_truth,
                   double offset_s, double max_gap_s);

/// Umeyama (SE(3)) refitted on the samples within a threshold of the previous fit: 3 robust
/// sigmas (1.4826 MAD) of the residuals, clamped to [floor, cap]. Fails (ok false) when the
/// inliers leave the alignment degenerate.
struct TrimmedFit {
  bool ok = false;
  Alignment alignment;
  std::vector<char> inlier;
  std::size_t inliers = 0;
  double threshold_m = 0;
  double rms_m = 0;  // over the inliers
};
TrimmedFit trimmed_fit(const Pairs& pairs, double floor_m, double cap_m);

/// Every pair's squared residual under `a`, capped at threshold^2, per pair (outliers count
/// alike however far off they are), averaged.
double truncated_loss(const Pairs& pairs, const Alignment& a, double threshold);

/// The offset minimising the truncated loss within centre +- half_width: at each offset the
/// pairs within `threshold` of `alignment` refitted (Umeyama), on a grid of `steps`, then a
/// parabola through the best point and its neighbours. `alignment` becomes the fit there.
double refine_offset(std::span<const TrackSample> track, const Trajectory& gt, double centre,
                     double half_width, int steps, Alignment& alignment, double threshold,
                     double max_gap_s);

/// One standard error of `offset` and `alignment` (found on all of `track`): the fine offset
/// refinement and the trimmed fit rerun with each of `blocks` contiguous stretches of the track
/// left out, a delete-a-block jackknife. Blocks, not samples, because the measurement errors are
/// correlated over the tracker's window; a refit, not a formula, because what the flight barely
/// observes (on a circle flown at constant speed an offset is a rotation about its axis) then
/// shows as the estimates' spread.
CalibrationUncertainty jackknife(std::span<const TrackSample> track, const Trajectory& gt,
                                 double offset, const Alignment& alignment, double threshold,
                                 std::size_t blocks, const CalibrationOptions& o);

/// Where and when the UAV is first seen moving in `scans`: returns outside the static scene
/// (0.2 m voxels hit in at least 40 % of the recording's 2 s bins, and their neighbours),
/// clustered per window of 10 scans; the largest cluster of the first 5 windows in a row whose
/// largest clusters move coherently (under 1 m apart, not standing still). None when never.
std::optional<TrackSample> first_moving_target(std::span<const ScanView> scans,
                                               double target_radius_m);

/// Standard deviations of `points` along their principal axes, largest first.
Eigen::Vector3d principal_spread(std::span<const Eigen::Vector3d> points);

}  // namespace uavtrack::detail
