// A run's evaluation: estimates into the world frame, APE against the ground truth, track
// quality and latency; and the summary.json form of it.
#include "uavtrack/eval/evaluation.hpp"

#include <Eigen/Geometry>
#include <stdexcept>

namespace uavtrack {

Trajectory estimate_in_world(const FrameResults& frames, const RecordingMeta& meta) {
  const Eigen::Affine3d sensor_to_world(meta.sensor_to_world);
  Trajectory out;
  out.stamps.reserve(frames.size());
  out.positions.reserve(frames.size());
  out.orientations.reserve(frames.size());
  for (const FrameResult& f : frames)
    if (f.tracked) out.push_back(f.stamp_s, sensor_to_world * f.estimate);
  return out;
}

RunEvaluation evaluate_run(const FrameResults& frames, const RecordingMeta& meta,
                           const Trajectory& ground_truth, const ApeOptions& ape_options,
                           const QualityOptions& quality_options,
                           const TargetSightings* sightings) {
  if (ground_truth.empty()) throw std::invalid_argument("evaluation: the ground truth is empty");
  if (frames.empty()) throw std::invalid_argument("evaluation: the run has no frames");
  RunEvaluation e;
  e.estimate_world = estimate_in_world(frames, meta);
  e.ape = ape(ground_truth, e.estimate_world, ape_options);
  e.quality = track_quality(frames, e.estimate_world, ground_truth, quality_options);
  e.quality.observable =
      observable_coverage(e.estimate_world, ground_truth, meta, quality_options, sightings);
  e.latency = latency_stats(frames);
  return e;
}

TrajectoryEvaluation evaluate_trajectory(const Trajectory& estimate_world,
                                         const RecordingMeta& meta, const Trajectory& ground_truth,
                                         const ApeOptions& ape_options,
                                         const QualityOptions& quality_options,
                                         const TargetSightings* sightings) {
  if (ground_truth.empty()) throw std::invalid_argument("evaluation: the ground truth is empty");
  if (estimate_world.empty()) throw std::invalid_argument("evaluation: the estimate is empty");
  TrajectoryEvaluation e;
  ApeOptions unaligned = ape_options, aligned = ape_options;
  unaligned.align = false;
  aligned.align = true;
  e.ape = ape(ground_truth, estimate_world, unaligned);
  try {
    e.ape_aligned = ape(ground_truth, estimate_world, aligned);
  } catch (const std::invalid_argument& why) {  // degenerate: the unaligned figures stand
    e.alignment_failure = why.what();
  }
  e.quality = track_quality({}, estimate_world, ground_truth, quality_options);
  e.quality.observable =
      observable_coverage(estimate_world, ground_truth, meta, quality_options, sightings);
  return e;
}

nlohmann::json to_json(const TrajectoryEvaluation& e) {
  const TrackQuality& q = e.quality;
  return {{"poses", e.ape.matched},
          {"ape", to_json(e.ape)},
          {"ape_aligned", e.ape_aligned ? to_json(*e.ape_aligned) : nlohmann::json(nullptr)},
          {"quality",
           {{"coverage", q.coverage},
            {"loss_events", q.loss_events},
            {"time_to_first_loss_s", q.time_to_first_loss_s},
            {"observable", to_json(q.observable)}}}};
}

namespace {

nlohmann::json to_json(const Percentiles& p) {
  return {{"p50", p.p50}, {"p95", p.p95}, {"p99", p.p99}, {"max", p.max}};
}

}  // namespace

nlohmann::json to_json(const ApeStats& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median}, {"std", s.std},
          {"min", s.min},   {"max", s.max},   {"sse", s.sse},       {"matched", s.matched}};
}

nlohmann::json to_json(const ObservableCoverage& o) {
  return {{"coverage", o.coverage},
          {"observability", to_string(o.observability)},
          {"observable_s", o.observable_s},
          {"reacquisitions", o.reacquisitions},
          {"max_reacquire_s", o.max_reacquire_s},
          {"lost_output_s", o.lost_output_s},
          {"false_track_s", o.false_track_s}};
}

nlohmann::json to_json(const TrackQuality& q) {
  return {{"coverage", q.coverage},
          {"observable", to_json(q.observable)},
          {"loss_events", q.loss_events},
          {"time_to_first_loss_s", q.time_to_first_loss_s},
          {"detection_rate", q.detection_rate},
          {"points_per_detection", q.points_per_detection}};
}

nlohmann::json to_json(const LatencyStats& l) {
  return {{"integrate_s", to_json(l.integrate)},
          {"search_s", to_json(l.search)},
          {"filter_s", to_json(l.filter)},
          {"total_s", to_json(l.total)}};
}

nlohmann::json to_json(const RunEvaluation& e) {
  return {{"frames", e.estimate_world.size()},
          {"ape", to_json(e.ape)},
          {"quality", to_json(e.quality)},
          {"latency", to_json(e.latency)}};
}

}  // namespace uavtrack
