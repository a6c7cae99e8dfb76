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
  using results::Form;
  return {{"poses", e.ape.matched},
          {"ape", to_json(e.ape)},
          {"ape_aligned", e.ape_aligned ? to_json(*e.ape_aligned) : nlohmann::json(nullptr)},
          {"quality", results::write(e.quality, Form::trajectory)}};
}

nlohmann::json to_json(const ApeStats& s) {
  return results::write(static_cast<const ApeFigures&>(s), results::Form::summary);
}

nlohmann::json to_json(const RunEvaluation& e) {
  // summary.json names the unit in each latency key; the timing files name it once (latency_s).
  const nlohmann::json percentiles = json_io::write(e.latency);
  nlohmann::json latency = nlohmann::json::object();
  for (const auto& [key, value] : percentiles.items()) latency[key + "_s"] = value;
  return {{"frames", e.estimate_world.size()},
          {"ape", to_json(e.ape)},
          {"quality", results::write(e.quality, results::Form::summary)},
          {"latency", std::move(latency)}};
}

}  // namespace uavtrack
