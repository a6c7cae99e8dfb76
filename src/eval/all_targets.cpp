#include "uavtrack/eval/all_targets.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <string>

#include "uavtrack/core/error.hpp"
#include "uavtrack/eval/preflight.hpp"

namespace uavtrack {
namespace {

Trajectory world_track(const TargetTrack& t, const Eigen::Affine3d& sensor_to_world) {
  Trajectory out;
  for (std::size_t k = 0; k < t.stamps_s.size(); ++k)
    out.push_back(t.stamps_s[k], sensor_to_world * t.positions[k]);
  return out;
}

void check(const Recording& rec, const MotTargets& targets) {
  if (rec.scan_count() == 0) throw InputError(rec.path(), "scans", "the recording has no scans");
  if (targets.ground_truths.empty() || targets.ground_truths.front().empty())
    throw InputError(rec.path(), "ground truth",
                     "the recording has none (groundtruth.tum), so the run cannot be evaluated");
  for (const PreflightProblem& p : preflight(rec)) throw InputError(rec.path(), p.where, p.what);
}

}  // namespace

AllTargetsEvaluation evaluate_all_targets(const TrackableRecording& tracked,
                                          const TrackerConfig& config,
                                          MultiTargetOptions lifecycle, bool starts_known) {
  const Recording& rec = tracked.recording();
  AllTargetsEvaluation e;
  e.targets = mot_targets(rec);
  check(rec, e.targets);
  // The detector keeps clusters no larger than the largest target.
  lifecycle.target_radius_m = 0;
  for (const ActorInfo& a : targets_of(rec.meta()))
    lifecycle.target_radius_m = std::max(lifecycle.target_radius_m, a.bounding_radius_m);
  const Eigen::Affine3d sensor_to_world(rec.meta().sensor_to_world);
  std::vector<KnownStart> starts;
  if (starts_known)
    for (const ActorInfo& a : targets_of(rec.meta()))
      starts.push_back({a.start_time_s, sensor_to_world.inverse() * a.start_position_world});
  e.run = track_all_targets(tracked.scans(), config, lifecycle, starts);
  for (const TargetTrack& t : e.run.tracks) e.tracks_world.push_back(world_track(t, sensor_to_world));
  for (std::size_t k = 0; k < e.tracks_world.size(); ++k)
    for (const Eigen::Vector3d& p : e.tracks_world[k].positions)
      if (!p.allFinite())
        throw InputError(rec.path(), "track " + std::to_string(k + 1),
                         "not finite (NaN or infinite)");
  e.metrics = mot_metrics(mot_sequence(
      mot_frames_at(e.run.frame_stamps_s, e.targets.ground_truths, e.tracks_world)));
  return e;
}

}  // namespace uavtrack
