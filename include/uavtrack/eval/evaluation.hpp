#pragma once
// What a run is judged by: APE over the tracked frames, track quality (because APE over tracked
// frames hides lost tracks) and per-frame latency.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/eval/ape.hpp"
#include "uavtrack/eval/result_fields.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {

struct QualityOptions {
  double distance_m = 0.5;    // D: the estimate "has" the target within this distance
  double loss_min_s = 0.5;    // a loss event: error above D for longer than this
  double max_age_s = 0.6;     // coverage while observable: an estimate older than this is none
  double hit_window_s = 0.1;  // and, where the recording knows its hits, the target must have
                              // been hit by a ray this recently
};

template <class V, json_io::Either<QualityOptions> S>
void fields(V& v, S& quality) {
  v("distance_m", quality.distance_m, json_io::Bound{0, 1e4, true});
  v("loss_min_s", quality.loss_min_s, json_io::within(0, 86400));
  v("max_age_s", quality.max_age_s, json_io::positive,
    json_io::written_unless(QualityOptions{}.max_age_s));
  v("hit_window_s", quality.hit_window_s, json_io::positive,
    json_io::written_unless(QualityOptions{}.hit_window_s));
}

/// When rays actually hit the target (a simulated recording's target_hits.csv): for each scan
/// with returns on it, the times of the first and the last, seconds on the recording's clock.
class TargetSightings {
 public:
  TargetSightings() = default;
  /// Spans in scan order (first <= last each; they may overlap).
  explicit TargetSightings(std::vector<std::pair<double, double>> spans);
  /// From the recording's target hits; none when it has no target_hits.csv.
  static std::optional<TargetSightings> of(const Recording& recording);

  /// Whether some hit lies in [from, to].
  bool hit_between(double from, double to) const;

 private:
  ScratchVector<double> first_;     // ascending
  ScratchVector<double> last_max_;  // the latest `last` of the spans up to each
};

enum class Observability {
  field_of_view,           // the ground truth inside the sensor's field of view
  field_of_view_and_hits,  // that, and a ray hit the target within hit_window_s
};
inline constexpr json_io::Name<Observability> kObservabilityNames[] = {
    {Observability::field_of_view, "fov"}, {Observability::field_of_view_and_hits, "fov+hits"}};
constexpr std::span<const json_io::Name<Observability>> names(Observability) {
  return kObservabilityNames;
}

/// Coverage while observable: over the ground-truth time from the first estimate on during
/// which the target is inside the sensor's field of view (from the ground truth and the
/// extrinsic) and, when the recording knows its hits (TargetSightings), was hit by a ray within
/// the last hit_window_s, the share during which the latest estimate, at most max_age_s old, is
/// within D. A tracker that outputs nothing while it has lost the target is charged for that time;
/// one that coasts on is charged too unless its coasting happens to stay within D.
struct ObservableCoverage {
  Observability observability = Observability::field_of_view;  // what "observable" meant
  double coverage = 0;
  double observable_s = 0;         // ground-truth time in the field of view
  std::size_t reacquisitions = 0;  // a run of uncovered observable time that ended covered
  double max_reacquire_s = 0;      // the longest such run (time to re-acquire), seconds
  double lost_output_s = 0;        // time (observable or not) with no estimate younger than
                                   // max_age_s: what a lost track did not output
  double false_track_s = 0;        // time (observable or not) with an estimate younger than
                                   // max_age_s farther than D from the target: locked on
                                   // something that is not the UAV, or coasting away from it
};

template <class V, json_io::Either<ObservableCoverage> S>
void fields(V& v, S& o) {
  v("coverage", o.coverage, results::column("coverage_in_view"));
  v("observability", o.observability, results::late_column("observability"));
  v("observable_s", o.observable_s);
  v("reacquisitions", o.reacquisitions, results::column("reacquisitions"));
  v("max_reacquire_s", o.max_reacquire_s, results::column("max_reacquire_s"));
  v("lost_output_s", o.lost_output_s);
  v("false_track_s", o.false_track_s, results::column("false_track_s"));
}

/// Track quality is measured at the ground-truth stamps from the first frame's stamp on (before
/// it the tracker has output nothing). At a ground-truth stamp t the estimate is the latest frame
/// at or before t (zero-order hold: what a consumer of the tracker had at that moment), so a
/// tracker's output lag counts against it. Each ground-truth sample stands for the time until the
/// next one (the last sample for the interval before it).
struct TrackQuality {
  double coverage = 0;               // share of that ground-truth time with the estimate within D
  std::size_t loss_events = 0;       // runs of samples beyond D lasting longer than loss_min_s
                                     // (from the run's first sample to the next one within D)
  double time_to_first_loss_s = -1;  // from the first evaluated ground-truth stamp to the
                                     // first loss event's start; -1: never lost
  double detection_rate = 0;         // share of frames with at least one point
  double points_per_detection = 0;   // mean points found over the detecting frames
  ObservableCoverage observable;
};

// In results.csv's column order.
template <class V, json_io::Either<TrackQuality> S>
void fields(V& v, S& q) {
  v("coverage", q.coverage, results::column("coverage"));
  v("observable", q.observable);
  v("loss_events", q.loss_events, results::column("loss_events"));
  v("time_to_first_loss_s", q.time_to_first_loss_s, results::column("time_to_first_loss_s"));
  v("detection_rate", q.detection_rate, results::of_frames, results::column("detection_rate"));
  v("points_per_detection", q.points_per_detection, results::of_frames,
    results::column("points_per_detection"));
}

struct Percentiles {
  double p50 = 0, p95 = 0, p99 = 0, max = 0;  // seconds (numpy-style linear interpolation)
};

template <class V, json_io::Either<Percentiles> S>
void fields(V& v, S& p) {
  v("p50", p.p50);
  v("p95", p.p95);
  v("p99", p.p99);
  v("max", p.max);
}

/// Per frame: the window's update and build, the radius search, the filter step, all three.
struct LatencyStats {
  Percentiles integrate, search, filter, total;
};

template <class V, json_io::Either<LatencyStats> S>
void fields(V& v, S& l) {
  v("integrate", l.integrate);
  v("search", l.search);
  v("filter", l.filter);
  v("total", l.total);
}

LatencyStats latency_stats(const FrameResults& frames);

/// Estimates as a TUM trajectory in the world frame (through meta.sensor_to_world); identity
/// orientations (the tracker estimates positions only).
Trajectory estimate_in_world(const FrameResults& frames, const RecordingMeta& meta);

TrackQuality track_quality(const FrameResults& frames, const Trajectory& estimate_world,
                           const Trajectory& ground_truth, const QualityOptions& options = {});

/// Inside the field of view of the recording's sensor (a point in the world frame): within half
/// its horizontal field either side of +x (anywhere round for 360 deg), and within its
/// elevation band (sensor.elevation_range_deg, else +-half its vertical field).
bool in_field_of_view(const RecordingMeta& meta, const Eigen::Vector3d& world_point);

/// `sightings`: the recording's hits, or nullptr (field of view only).
ObservableCoverage observable_coverage(const Trajectory& estimate_world,
                                       const Trajectory& ground_truth, const RecordingMeta& meta,
                                       const QualityOptions& options = {},
                                       const TargetSightings* sightings = nullptr);

/// The trajectory's position at t, linearly interpolated; nullopt outside its time span.
std::optional<Eigen::Vector3d> position_at(const Trajectory& trajectory, double t);

struct RunEvaluation {
  Trajectory estimate_world;
  ApeStats ape;
  TrackQuality quality;
  LatencyStats latency;
};

/// APE is ape(ground_truth, estimate_world, ape_options). Throws std::invalid_argument when the
/// ground truth or the frames are empty, or when no frame can be associated.
RunEvaluation evaluate_run(const FrameResults& frames, const RecordingMeta& meta,
                           const Trajectory& ground_truth, const ApeOptions& ape_options = {},
                           const QualityOptions& quality_options = {},
                           const TargetSightings* sightings = nullptr);

/// An estimate made by any tracker (e.g. a TUM file a ROS tracker wrote while replaying the
/// recording), judged as a run is: APE unaligned and SE(3)-aligned over its poses, coverage and
/// loss events, coverage while observable. No detection or latency figures (nothing to see).
struct TrajectoryEvaluation {
  ApeStats ape;
  std::optional<ApeStats> ape_aligned;  // none when no alignment exists (e.g. a straight line)
  std::string alignment_failure;        // why not
  TrackQuality quality;                 // detection_rate and points_per_detection stay 0
};
/// Throws std::invalid_argument as evaluate_run does (empty, nothing associated).
TrajectoryEvaluation evaluate_trajectory(const Trajectory& estimate_world,
                                         const RecordingMeta& meta, const Trajectory& ground_truth,
                                         const ApeOptions& ape_options = {},
                                         const QualityOptions& quality_options = {},
                                         const TargetSightings* sightings = nullptr);
nlohmann::json to_json(const TrajectoryEvaluation& evaluation);

nlohmann::json to_json(const ApeStats& ape);              // its figures, as summary.json has them
nlohmann::json to_json(const RunEvaluation& evaluation);  // summary.json: no per-pose arrays

}  // namespace uavtrack
