#pragma once
// Calibration from the data (`uavtrack calibrate`): a recording whose points are in the sensor
// frame and whose ground truth is in the world frame, possibly on another clock (device time
// against Unix time), gives up the clock offset and the rigid sensor_to_world. The UAV is
// acquired and tracked in the sensor frame without a start position (the robust tracker), the
// offset is found coarsely by cross-correlating the speed profiles of the track and of the
// ground truth (speed does not depend on the frame), the transform by Umeyama on the associated
// positions with trimmed inliers, and both are refined together. Data that cannot determine
// them (too few tracked samples, hover only, motion along a line) is an InputError naming why.
#include <Eigen/Core>
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/eval/trackable_recording.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/io/trajectory.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack {

struct CalibrationOptions {
  std::size_t min_samples = 100;  // tracked positions associated with the ground truth
  /// Spread (standard deviation) of the tracked positions along their first and second
  /// principal axes: below min_extent_m the UAV hovers, below min_spread_m it moves along a line
  /// (the rotation about it is unobservable). Planar motion is enough.
  double min_extent_m = 0.5;
  double min_spread_m = 0.3;
  double grid_s = 0.05;           // speed profiles' sample spacing for the coarse search
  double speed_window_s = 0.5;    // each speed is a line fitted over +- this
  /// The coarse offset is trusted to within this (the speed profiles' peaks wander by a grid
  /// step or two on a slow, noisy track): the refinement searches it on a 5 ms grid.
  double coarse_tolerance_s = 0.25;
  double max_gap_s = 0.25;        // a track or ground-truth gap longer than this is not bridged
  double min_overlap_share = 0.3; // of the track's profile, for an offset to be considered
  std::size_t candidates = 5;     // best coarse offsets tried with the rigid fit
  double inlier_floor_m = 0.1;    // the inlier threshold: 3 robust sigmas, at least this,
  double inlier_cap_m = 1.0;      // at most this
  double min_inlier_share = 0.5;  // else the track and the ground truth disagree: refused
  std::size_t jackknife_blocks = 20;  // stretches of the track left out in turn: the errors
  /// A clock offset whose 95 % interval (two standard errors) is wider than +- this is
  /// reported with a caveat (how far it moves a position at the flight's speeds), not refused:
  /// a UAV circling at constant speed leaves the offset weakly determined, and its effect on
  /// positions small alike.
  double offset_error_caveat_s = 0.005;
};

/// A tracked position in the sensor frame at a time on the LiDAR's clock.
struct TrackSample {
  double t = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
};

struct Calibration {
  double clock_offset_s = 0;  // ground-truth stamp = LiDAR stamp + offset
  Eigen::Matrix4d sensor_to_world = Eigen::Matrix4d::Identity();
  double residual_rms_m = 0;  // over the inliers
  std::size_t samples = 0;    // associated with the ground truth at the final offset
  std::size_t inliers = 0;
  Eigen::Vector3d spread_m = Eigen::Vector3d::Zero();  // of the inliers, principal axes
  CalibrationUncertainty standard_error;                // CalibrationOptions::jackknife_blocks
  /// Empty, or why an estimate is weaker than the goal (the offset's 95 % interval wider than
  /// CalibrationOptions::offset_error_caveat_s) and what that costs.
  std::string caveat;
  CalibrationInfo info() const;  // recording.json's calibration block
};

/// The robust tracker's measurements (FrameResult::measurement at measured_s), started where
/// the UAV is first seen moving. Measurements, not the filter's estimates: a causal filter's
/// estimate trails the UAV through every manoeuvre (7-15 ms along the path on the simulated
/// hall flights), and a lag along the path is what the clock offset is fitted to.
/// `config` must have loss handling (e.g. the robust profile).
std::vector<TrackSample> track_samples(const TrackableRecording& recording,
                                       const TrackerConfig& config);

/// Offset and transform from `track` (sensor frame, LiDAR clock) and `ground_truth` (world frame,
/// its own clock). Throws InputError(`source`, "calibration", why) when they cannot be determined.
Calibration calibrate(std::span<const TrackSample> track, const Trajectory& ground_truth,
                      const std::filesystem::path& source, const CalibrationOptions& options = {});

/// Tracks and calibrates `recording` (its own sensor_to_world is ignored).
Calibration calibrate(const TrackableRecording& recording, const TrackerConfig& config,
                      const CalibrationOptions& options = {});

/// `recording` rewritten to `output` (atomically): the same scans, `calibration`'s
/// sensor_to_world, the ground truth moved to the LiDAR's clock, the start position and time from
/// its first pose, and recording.json's calibration block.
void write_calibrated(const Recording& recording, const Calibration& calibration,
                      const std::filesystem::path& output);

}  // namespace uavtrack
