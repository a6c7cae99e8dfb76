#pragma once
// What a run is judged by: APE over the tracked frames, track quality (because APE over tracked
// frames hides lost tracks) and per-frame latency.
#include <nlohmann/json.hpp>
#include <vector>

#include "uavtrack/eval/ape.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {

struct QualityOptions {
  double distance_m = 0.5;  // D: the estimate "has" the target within this distance
  double loss_min_s = 0.5;  // a loss event: error above D for longer than this
};

struct TrackQuality {
  double coverage = 0;              // share of ground-truth time with the estimate within D
  std::size_t loss_events = 0;
  double time_to_first_loss_s = -1; // from the start; -1: never lost
  double detection_rate = 0;        // frames with at least one point
  double points_per_detection = 0;
};

struct Percentiles {
  double p50 = 0, p95 = 0, p99 = 0, max = 0;  // seconds
};

struct LatencyStats {
  Percentiles integrate, search, filter, total;
};

LatencyStats latency_stats(const std::vector<FrameResult>& frames);

/// Estimates as a TUM trajectory in the world frame (through meta.sensor_to_world).
Trajectory estimate_in_world(const std::vector<FrameResult>& frames, const RecordingMeta& meta);

TrackQuality track_quality(const std::vector<FrameResult>& frames, const Trajectory& estimate_world,
                           const Trajectory& ground_truth, const QualityOptions& options = {});

struct RunEvaluation {
  Trajectory estimate_world;
  ApeStats ape;
  TrackQuality quality;
  LatencyStats latency;
};

/// Throws std::invalid_argument when the ground truth is empty.
RunEvaluation evaluate_run(const std::vector<FrameResult>& frames, const RecordingMeta& meta,
                           const Trajectory& ground_truth, const ApeOptions& ape_options = {},
                           const QualityOptions& quality_options = {});

nlohmann::json to_json(const RunEvaluation& evaluation);  // summary.json: no per-pose arrays

}  // namespace uavtrack
