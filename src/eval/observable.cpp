// Coverage while observable (see evaluation.hpp): counted over ground-truth poses, as the
// independent check (shared/tools/inview-coverage) counts them, so the two can be compared.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

double radians(double deg) {
  return deg * std::numbers::pi / 180;
}

// A pose stands for the time to the next one, capped: the ground truth has gaps where the
// motion capture lost the UAV, and those carry no claim either way.
constexpr double kMaxPoseWeightS = 0.1;

}  // namespace

bool in_field_of_view(const RecordingMeta& meta, const Eigen::Vector3d& world_point) {
  const SensorInfo& sensor = meta.sensor;
  const Eigen::Vector3d p = Eigen::Affine3d(meta.sensor_to_world).inverse() * world_point;
  // A spinning head (360 deg) sees behind it too; anything narrower looks along +x.
  const bool all_round = sensor.fov_horizontal_deg >= 360;
  if (!all_round && p.x() <= 0) return false;
  const double azimuth = std::atan2(p.y(), p.x());
  const double elevation = std::atan2(p.z(), std::hypot(p.x(), p.y()));
  const double half_height = radians(sensor.fov_vertical_deg) / 2;
  const double low = sensor.elevation_range_deg ? radians((*sensor.elevation_range_deg)[0])
                                                : -half_height;
  const double high = sensor.elevation_range_deg ? radians((*sensor.elevation_range_deg)[1])
                                                 : half_height;
  return (all_round || std::abs(azimuth) <= radians(sensor.fov_horizontal_deg) / 2) &&
         elevation >= low && elevation <= high;
}

TargetSightings::TargetSightings(std::vector<std::pair<double, double>> spans) {
  first_.reserve(spans.size());
  last_max_.reserve(spans.size());
  for (const auto& [first, last] : spans) {
    first_.push_back(first);
    last_max_.push_back(last_max_.empty() ? last : std::max(last, last_max_.back()));
  }
}

std::optional<TargetSightings> TargetSightings::of(const Recording& recording) {
  const auto& hits = recording.target_hits();
  if (!hits) return std::nullopt;
  std::vector<std::pair<double, double>> spans;
  spans.reserve(hits->size());
  for (const TargetHitScan& h : *hits) {
    const std::int64_t start_ns = recording.scan(h.scan).start_ns;  // integer ns, then seconds
    spans.emplace_back(static_cast<double>(start_ns + h.first_offset_ns) * 1e-9,
                       static_cast<double>(start_ns + h.last_offset_ns) * 1e-9);
  }
  return TargetSightings(std::move(spans));
}

bool TargetSightings::hit_between(double from, double to) const {
  // The spans starting by `to`; one of them reaches `from` exactly when the latest end does.
  const auto n = static_cast<std::size_t>(std::upper_bound(first_.begin(), first_.end(), to) -
                                          first_.begin());
  return n > 0 && last_max_[n - 1] >= from;
}

ObservableCoverage observable_coverage(const Trajectory& est, const Trajectory& gt,
                                       const RecordingMeta& meta, const QualityOptions& o,
                                       const TargetSightings* sightings) {
  ObservableCoverage out;
  if (sightings) out.observability = Observability::field_of_view_and_hits;
  if (est.empty() || gt.empty()) return out;
  const auto& t = gt.stamps;
  std::size_t seen = 0, covered = 0;
  bool uncovered = false;      // in a run of observable poses the estimate misses
  double uncovered_run_s = 0;  // observable time of that run
  for (std::size_t i = static_cast<std::size_t>(
           std::lower_bound(t.begin(), t.end(), est.stamps.front()) - t.begin());
       i < t.size(); ++i) {
    const double weight = std::min(i + 1 < t.size() ? t[i + 1] - t[i] : 0.0, kMaxPoseWeightS);
    const auto after = std::upper_bound(est.stamps.begin(), est.stamps.end(), t[i]);
    const auto j = static_cast<std::size_t>(after - est.stamps.begin()) - 1;
    const bool fresh = t[i] - est.stamps[j] <= o.max_age_s;
    const bool near = (est.positions[j] - gt.positions[i]).norm() <= o.distance_m;
    if (!fresh) out.lost_output_s += weight;
    if (fresh && !near) out.false_track_s += weight;
    if (!in_field_of_view(meta, gt.positions[i])) continue;
    if (sightings && !sightings->hit_between(t[i] - o.hit_window_s, t[i])) continue;
    ++seen;
    out.observable_s += weight;
    const bool ok = fresh && near;
    if (ok) {
      ++covered;
      if (uncovered) {
        if (uncovered_run_s >= o.loss_min_s) ++out.reacquisitions;
        out.max_reacquire_s = std::max(out.max_reacquire_s, uncovered_run_s);
      }
      uncovered = false;
      uncovered_run_s = 0;
    } else {
      uncovered = true;
      uncovered_run_s += weight;
    }
  }
  out.coverage = seen > 0 ? static_cast<double>(covered) / static_cast<double>(seen) : 0.0;
  return out;
}

}  // namespace uavtrack
