// Track quality: what APE over the tracked frames hides (see evaluation.hpp for the rules).
#include <algorithm>
#include <optional>

#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

ScratchVector<double> errors_at_ground_truth(const Trajectory& estimate, const Trajectory& gt,
                                             std::size_t& first) {
  ScratchVector<double> errors;
  first = gt.size();
  if (estimate.empty()) return errors;
  first = static_cast<std::size_t>(
      std::lower_bound(gt.stamps.begin(), gt.stamps.end(), estimate.stamps.front()) -
      gt.stamps.begin());
  errors.reserve(gt.size() - first);
  for (std::size_t i = first; i < gt.size(); ++i) {
    // The latest frame at or before the ground-truth stamp: what a consumer had at that time.
    const auto after =
        std::upper_bound(estimate.stamps.begin(), estimate.stamps.end(), gt.stamps[i]);
    const auto j = static_cast<std::size_t>(after - estimate.stamps.begin()) - 1;
    errors.push_back((estimate.positions[j] - gt.positions[i]).norm());
  }
  return errors;
}

}  // namespace

std::optional<Eigen::Vector3d> position_at(const Trajectory& trajectory, double t) {
  const auto& s = trajectory.stamps;
  if (s.empty() || t < s.front() || t > s.back()) return std::nullopt;
  const auto after = std::upper_bound(s.begin(), s.end(), t);
  if (after == s.end()) return trajectory.positions.back();
  const auto j = static_cast<std::size_t>(after - s.begin());
  const double a = (t - s[j - 1]) / (s[j] - s[j - 1]);
  return (1 - a) * trajectory.positions[j - 1] + a * trajectory.positions[j];
}

TrackQuality track_quality(const FrameResults& frames, const Trajectory& estimate_world,
                           const Trajectory& ground_truth, const QualityOptions& options) {
  TrackQuality q;
  std::size_t detections = 0, searched = 0;  // predictions between frames search nothing
  std::uint64_t points = 0;
  for (const FrameResult& f : frames) {
    searched += f.predicted ? 0 : 1;
    detections += f.detected ? 1 : 0;
    points += f.detected ? f.points : 0;
  }
  if (searched > 0)
    q.detection_rate = static_cast<double>(detections) / static_cast<double>(searched);
  if (detections > 0)
    q.points_per_detection = static_cast<double>(points) / static_cast<double>(detections);

  std::size_t first = 0;
  const ScratchVector<double> errors = errors_at_ground_truth(estimate_world, ground_truth, first);
  if (errors.empty()) return q;
  const ScratchVector<double>& t = ground_truth.stamps;
  // Sample i stands for the time until the next ground-truth stamp (the last for the one before).
  auto weight = [&](std::size_t i) {
    if (i + 1 < t.size()) return t[i + 1] - t[i];
    return i > 0 ? t[i] - t[i - 1] : 1.0;
  };
  // A NaN error (a NaN estimate) is not within D: it is a loss, never a sample that is
  // neither within nor beyond D (the loss loop below would not advance past one).
  const auto within = [&](std::size_t k) { return errors[k] <= options.distance_m; };
  double covered = 0, total = 0;
  for (std::size_t k = 0; k < errors.size(); ++k) {
    const double w = weight(first + k);
    total += w;
    if (within(k)) covered += w;
  }
  q.coverage = total > 0 ? covered / total : 0.0;

  // Loss events: runs of samples beyond D, lasting from the run's first sample to the next
  // sample back within D (or the last ground-truth stamp).
  for (std::size_t k = 0; k < errors.size();) {
    if (within(k)) {
      ++k;
      continue;
    }
    std::size_t end = k + 1;
    while (end < errors.size() && !within(end)) ++end;
    const double begin_s = t[first + k];
    const double end_s = end < errors.size() ? t[first + end] : t.back();
    if (end_s - begin_s > options.loss_min_s) {
      if (q.loss_events == 0) q.time_to_first_loss_s = begin_s - t[first];
      ++q.loss_events;
    }
    k = end;
  }
  return q;
}

}  // namespace uavtrack
