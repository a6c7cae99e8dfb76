#pragma once
// One recording made ready for tracking and evaluation, the way every caller tracks one (the
// sweep, `uavtrack run`, `uavtrack perf replay`, the tests): opened, its returns taken (no-return
// shots removed), the tracker started at the recording's known initial position.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "uavtrack/eval/evaluation.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {

struct TrackedRun {
  FrameResults frames;
  RunEvaluation evaluation;
};

class TrackableRecording {
 public:
  /// `max_scans` > 0: only the first max_scans scans (a short replay).
  explicit TrackableRecording(Recording recording, std::size_t max_scans = 0);

  const Recording& recording() const { return recording_; }
  std::span<const ScanView> scans() const { return returns_.scans(); }
  const TrackStart& start() const { return start_; }
  /// false: the tracker is not told where the target starts (it must acquire it).
  void set_position_known(bool known) { start_.position_known = known; }
  /// The scene recorded without the target (see TrackStart::background); `scene` must outlive
  /// this object's runs. Throws InputError when its sensor pose is not this recording's.
  void set_background(const TrackableRecording& scene);

  /// Every configuration over one window stream (track_group's rules), each run evaluated
  /// against the recording's ground truth; a run that cannot be (evaluate_run's
  /// std::invalid_argument: nothing associated, nothing tracked) is an InputError
  /// "<recording>: ground truth: <why>".
  /// `path`: as track_group's.
  std::vector<TrackedRun> run(std::span<const TrackerConfig> configs, const ApeOptions& ape = {},
                              const QualityOptions& quality = {},
                              SearchPath path = SearchPath::backend) const;

 private:
  Recording recording_;
  ReturnScans returns_;
  TrackStart start_;
  std::optional<TargetSightings> sightings_;  // a simulated recording's hits
};

}  // namespace uavtrack
