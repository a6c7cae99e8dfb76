#include "uavtrack/eval/trackable_recording.hpp"

#include <algorithm>
#include <stdexcept>

#include "uavtrack/core/error.hpp"

namespace uavtrack {
namespace {

ScratchVector<ScanView> first_scans(const Recording& recording, std::size_t max_scans) {
  ScratchVector<ScanView> scans = recording.scans();
  if (max_scans > 0) scans.resize(std::min(max_scans, scans.size()));
  return scans;
}

}  // namespace

TrackableRecording::TrackableRecording(Recording recording, std::size_t max_scans)
    : recording_(std::move(recording)),
      returns_(first_scans(recording_, max_scans)),
      start_(track_start(recording_.meta())),
      sightings_(TargetSightings::of(recording_)) {}

void TrackableRecording::set_background(const TrackableRecording& scene) {
  if (!scene.recording().meta().sensor_to_world.isApprox(recording_.meta().sensor_to_world, 1e-9))
    throw InputError(scene.recording().path(), "sensor_to_world",
                     "the background recording's sensor pose is not the one of " +
                         recording_.path().string() + ": its scene would not line up");
  start_.background = scene.scans();
}

std::vector<TrackedRun> TrackableRecording::run(std::span<const TrackerConfig> configs,
                                                const ApeOptions& ape,
                                                const QualityOptions& quality,
                                                SearchPath path) const {
  std::vector<TrackedRun> runs;
  for (auto& frames : track_group(scans(), start_, configs, path)) {
    RunEvaluation evaluation;
    try {
      evaluation = evaluate_run(frames, recording_.meta(), recording_.ground_truth(), ape, quality,
                                sightings_ ? &*sightings_ : nullptr);
    } catch (const std::invalid_argument& why) {  // nothing to evaluate against: bad input
      throw InputError(recording_.path(), "ground truth", why.what());
    }
    runs.push_back({std::move(frames), std::move(evaluation)});
  }
  return runs;
}

}  // namespace uavtrack
