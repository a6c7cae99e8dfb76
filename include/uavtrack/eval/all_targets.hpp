#pragma once
// Every target of a recording tracked at once (track/multi_target.hpp) and scored against every
// target's ground truth (mot_metrics.hpp): what `run --all-targets` writes out and what a sweep
// with --all-targets stores per (recording, profile, N, mode), computed in one place so both
// report the same numbers.
#include <vector>

#include "uavtrack/eval/mot_metrics.hpp"
#include "uavtrack/eval/trackable_recording.hpp"
#include "uavtrack/track/multi_target.hpp"

namespace uavtrack {

struct AllTargetsEvaluation {
  MultiTargetRun run;
  MotTargets targets;
  std::vector<Trajectory> tracks_world;  // run.tracks in the world frame, in their order
  MotMetrics metrics;                    // at the tracker's frame stamps (mot_frames_at)
};

/// `lifecycle.target_radius_m` is replaced by the largest bounding radius of the recording's
/// targets (the detector keeps clusters no larger); `starts_known`: every target starts as a
/// track at its listed start (run's default), else each is found by detection alone.
/// Throws InputError "<recording>: <where>: <what>" for a recording without scans or ground
/// truth, one failing preflight, or a track that is not finite; UsageError from validate()
/// for a configuration the multi-target tracker refuses.
AllTargetsEvaluation evaluate_all_targets(const TrackableRecording& tracked,
                                          const TrackerConfig& config,
                                          MultiTargetOptions lifecycle, bool starts_known = true);

}  // namespace uavtrack
