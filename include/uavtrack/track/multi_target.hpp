#pragma once
// Tracking every target at once (`run --all-targets`): tracking by detection with a lifecycle per
// track, the shape of ByteTrack's STrack and ctu-mrs lidar_tracker's (targets with known starts
// begin as confirmed tracks resting there, see track_all_targets):
//   - the scene is learned as the robust tracker learns it (background.hpp), only slower
//     (persist_s), except around every live track; once it is learned the detector finds
//     target-sized foreground clusters in each frame's window;
//   - each live track predicts to a cluster's time, and clusters are given to tracks within
//     each track's gate jointly (the most pairs, then the least squared distances, over each
//     group of tracks sharing a cluster; confirmed tracks before tentative ones, so a newborn
//     track cannot take a confirmed track's target); a cluster between two tracks predicted
//     within two target radii of each other is both targets merged and goes to neither;
//   - a cluster no track takes is born as a tentative track, unless it lies beside a live track
//     (a second cluster of a target already tracked);
//   - a tentative track is confirmed after `confirm_hits` detections in its last
//     `confirm_frames` frames once it has moved `confirm_motion_m` from where it was born, and
//     gets the next identity: scene that a mover uncovers (the floor a UAV took off from) is
//     target-sized foreground until learned, but it does not move. A tentative track detected
//     less often, or not moving within `confirm_within_s`, is dropped (and what it guarded is
//     learned);
//   - a cluster with learned scene just beyond it is a patch of a surface (floor, wall) not
//     learned yet: it starts no track, and a confirmed track of a known start takes it only
//     while following its target (a UAV flying low far away), one with scene all round it
//     only when nothing clear of the surface is in its gate; the floor beside a target seen at
//     its start is learned at once;
//   - a confirmed track is output while it was measured within `coast_s`; unseen it coasts on
//     its motion model, ready to be re-associated, and is deleted once its position's sigma
//     passes `delete_sigma_m` (ctu-mrs: 5 m) or two confirmed tracks sit on one target (the
//     younger goes).
// Each track's filter is the configuration's (`filter`, with its parameters), in the sensor frame.
#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack {

struct MultiTargetOptions {
  /// M-of-N confirmation: a tentative track is confirmed once it was detected in `confirm_hits`
  /// of its last `confirm_frames` frames and has moved `confirm_motion_m` from where it was
  /// born. It is dropped when fewer of its last `confirm_frames` frames detected it, or when it
  /// has not moved that far within `confirm_within_s`.
  /// ctu-mrs confirms after 2 detections; on the hall flights that confirmed patches of far
  /// floor that flicker in and out of the sparse returns (docs/tracking.md, "Every target").
  /// (A window of 0.5 s instead, the same at every N, confirmed more false tracks by detection
  /// on the open field at N = 2 and 5, and the presets with several UAVs did not need it.)
  std::size_t confirm_hits = 3;
  std::size_t confirm_frames = 5;
  double confirm_motion_m = 0.3;
  double confirm_within_s = 2.0;
  /// A cluster starts a track only with this many returns (a live track takes clusters of
  /// loss.min_points): the sparse returns of far ground not learned yet come in twos.
  std::size_t birth_points = 3;
  /// A voxel is scene once it returned points this far apart in time: longer than the robust
  /// tracker's background.persist_s (0.3 s), which guards its one target from the first frame,
  /// while here a mover is unguarded until it is born, and a slow UAV's returns stay in a voxel
  /// for (its size + the voxel) / its speed, over a second at walking pace. Nothing is detected
  /// before the first scan + persist_s + 1 s: until then most of the scene is not learned.
  double persist_s = 2.0;
  double coast_s = 0.5;           // a confirmed track is output this long after a detection
  double delete_sigma_m = 5.0;    // and deleted when its position sigma passes this
  double target_radius_m = 0.35;  // the largest target (the detector's cluster size)
};

/// Where a target is known to start (the recording's targets list each one's): a track that
/// exists from the first frame, held there until the target is first seen.
struct KnownStart {
  double stamp_s = 0;
  Eigen::Vector3d position_sensor = Eigen::Vector3d::Zero();
};

/// Why a track ended.
enum class TrackEnd { recording_end, uncertain, duplicate, unconfirmed };
std::string to_string(TrackEnd end);

/// One confirmed track: its identity, its output (the estimate at each frame it was output,
/// sensor frame) and its lifecycle's figures.
struct TargetTrack {
  std::size_t id = 0;  // 1, 2, ... in order of confirmation
  double born_s = 0, confirmed_s = 0, ended_s = 0;
  std::size_t detections = 0;    // frames whose cluster updated it
  std::size_t points = 0;        // over those detections
  std::vector<double> stamps_s;  // one per frame it was output
  std::vector<Eigen::Vector3d> positions;
  TrackEnd end = TrackEnd::recording_end;
};

struct MultiTargetRun {
  std::vector<double> frame_stamps_s;  // every frame's (the window's end)
  std::vector<TargetTrack> tracks;     // confirmed tracks, by id
  std::size_t tentative_dropped = 0;   // births never confirmed
};

/// Tracks every target-sized mover through `scans` (time order) with `config`'s integration
/// (tumbling or sliding N; adaptive and dynamic integration choose frames for one target and
/// are refused), filter, background, gate and loss.min_points. Throws UsageError when the
/// configuration has no background model (every patch of scene would be a target) or asks for
/// adaptive integration, std::invalid_argument on no scans.
/// Throws UsageError when the configuration has no background model, asks for adaptive or
/// dynamic integration, or an option is out of its range (track_all_targets calls it).
void validate(const TrackerConfig& config, const MultiTargetOptions& options);

/// `starts` (may be empty): targets known to rest at their starts. Each is a confirmed track
/// from the first frame (ids 1, 2, ... in their order), output at its start until the target is
/// first seen (as the robust tracker's resting_at_start), and the first kLearnFirstS of returns
/// away from them are scene at once, so nothing waits for persist_s to find them.
MultiTargetRun track_all_targets(std::span<const ScanView> scans, const TrackerConfig& config,
                                 const MultiTargetOptions& options,
                                 std::span<const KnownStart> starts = {});

}  // namespace uavtrack
