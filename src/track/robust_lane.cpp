// The robust tracker: Algorithm 1 on the points found rather than their sum, so that each of
// its parts can look at them (docs/tracking.md says what each buys). This file is the lane's
// state: what it learns, when it follows, updates, loses and re-acquires the track; the pieces
// that need no state are next to it (gate.hpp: the search region; target_points.hpp: the
// measurement from the points found), so each can be tested on its own, and so is the sampling of
// the surface under a known start (start_support.hpp).
//   background   returns in the static scene are dropped; the scene is learned from every
//                return away from the track (background.hpp);
//   gate         the search radius follows the filter's uncertainty and the window's smear
//                (per axis: the ellipsoid of its covariance's axes inside that sphere);
//   mode seeking the measurement is the target-sized densest cluster, not the mean of all;
//   point time   the update is at the points' mean time, the output extrapolated to the end;
//   once         a sliding window's same returns are applied once, not at every scan;
//   loss         no detection for too long, or too uncertain: the track is lost, the frame
//                outputs nothing, and the detector looks for target-sized foreground clusters
//                in a region growing from the last position until one re-acquires the track.
//                A target not yet seen at its known start rests there (a small one hides in
//                the surface it sits on): it is held there, not lost. With early search
//                (loss.early_search_s) an unseen track looks for candidates before it is lost,
//                and moves to the nearest one outside its gate;
//   surface      (measurement.surface_offset) the centre is behind the returns' centroid, along
//                the line of sight, by a fraction of the known target's radius.
//   de-skew      (measurement.deskew) each point found is moved by the predicted velocity to
//                the time the gate is centred on, so a long window's smear does not widen it.
//   slices       (measurement.slice_scans) a long tumbling window is measured slice by slice,
//                each slice's update at its own time: the output is extrapolated from the
//                newest slice, and the velocity is measured within the window.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <optional>

#include "gate.hpp"
#include "lane.hpp"
#include "scene_learning.hpp"
#include "start_support.hpp"
#include "target_points.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/track/background.hpp"
#include "uavtrack/track/detector.hpp"
#include "uavtrack/track/filter.hpp"

namespace uavtrack::detail {
namespace {

// Without a start position the scene is learned for persist_s (the soonest a voxel becomes
// scene) and this long again before anything is acquired.
constexpr double kAcquireMarginS = 0.7;

// The track's lifecycle. A filter exists in resting_at_start and tracking only.
//   acquiring         no track has existed (no start position): the scene is learned from every
//                     return, then the detector looks for the target in the whole view;
//   resting_at_start  a known start, the target not seen since (loss handling only): held there,
//                     not lost, until a first sight (first_sight) starts tracking;
//   tracking          the filter follows the target's returns;
//   lost              no detection for too long, or too uncertain: nothing is output and the
//                     detector searches a region grown from the last position until it
//                     re-acquires the target (tracking).
enum class Phase { acquiring, resting_at_start, tracking, lost };

class RobustLane final : public Lane {
 public:
  RobustLane(const TrackerConfig& config, const TrackStart& start, FrameResults& out)
      : c_(config),
        start_(start),
        out_(out),
        target_radius_(start.target_radius_m),
        gate_size_{config.radius_m, config.gate, start.target_radius_m},
        radius_at_(config),
        support_(
            config.background.enabled && config.background.support_plane && start.position_known,
            start.position_sensor, start.stamp_s, start.target_radius_m,
            config.background.guard_m) {
    if (c_.background.enabled) {
      background_.emplace(c_.background.voxel_m, c_.background.persist_s);
      if (c_.background.store == SceneStore::octomap)
        background_->use_octomap(c_.background.octomap);
      for (const ScanView& scan : start.background)
        for (std::size_t i = 0; i < scan.x.size(); ++i)
          background_->mark_scene(scan.x[i], scan.y[i], scan.z[i], 0.0f);
    }
    if (start.position_known) {
      filter_ = make_filter(c_, start.stamp_s, start.position_sensor);
      radius_at_.updated(filter_->stamp());
      last_detection_s_ = start.stamp_s;
      last_position_ = start.position_sensor;
      // Without loss handling nothing is ever lost, so there is nothing to hold the track from.
      phase_ = c_.loss.enabled ? Phase::resting_at_start : Phase::tracking;
    }
  }

  void step(const NeighborSearch& search, const FrameInput& frame) override {
    FrameResult& r = out_.emplace_back();
    r.stamp_s = frame.stamp_s;
    r.integrate_s = frame.integrate_s;
    const auto t0 = Clock::now();
    learn(frame.arrived);
    if (has_track()) {
      follow(search, frame, r);
    } else {
      acquire(frame, r);
    }
    r.filter_s = seconds(t0, Clock::now()) - r.search_s;
  }

  Motion motion() const override {
    if (has_track()) return motion_of(*filter_);
    return {last_position_, 0.0};  // no track: the last position, and a long window to find it
  }

  // No track: nothing to output, as a lost frame itself outputs nothing.
  void output_between(double stamp_s) override {
    if (has_track()) out_.push_back(prediction_between(*filter_, stamp_s));
  }

 private:
  // --- lifecycle --------------------------------------------------------------------------
  bool has_track() const { return phase_ == Phase::resting_at_start || phase_ == Phase::tracking; }

  // A known target not seen since its start rests where it is known to be: a small one sitting
  // on a floor is within the floor's noise (a 4 cm Tello within the support plane's 6 cm), so
  // seeing nothing there is no sign of a loss.
  bool resting_unseen() const { return phase_ == Phase::resting_at_start; }

  void lose_track() {
    filter_.reset();
    phase_ = Phase::lost;
  }

  // --- background -----------------------------------------------------------------------
  void learn(std::span<const ScanView> arrived) {
    if (!background_) return;
    for (const ScanView& scan : arrived) {
      const double t = scan.start_s();
      support_.add(scan, t, *background_);
      switch (phase_) {
        case Phase::resting_at_start:
        case Phase::tracking:
          learn_scan(scan, t, filter_->extrapolate(std::max(t, filter_->stamp())));
          break;
        case Phase::acquiring:
          learn_scan(scan, t, std::nullopt);  // no track yet: everything is learned
          break;
        case Phase::lost:  // the target may be anywhere and must not become scene
          break;
      }
    }
  }

  // One scan's returns away from the track (`track`, none before any track) into the scene.
  void learn_scan(const ScanView& scan, double t, const std::optional<Eigen::Vector3d>& track) {
    SceneGuard guard{track,          start_.position_sensor, at_start(), resting_unseen(),
                     target_radius_, c_.background.guard_m};
    detail::learn_scan(*background_, scan, t, guard);
  }

  // The target is known to be at rest at its start until the track leaves it (a UAV waiting on
  // the floor, or hovering there before it sets off).
  bool at_start() const {
    if (!start_.position_known || !has_track()) return false;
    return !left_start_ &&
           (filter_->position() - start_.position_sensor).norm() < target_radius_ / 2;
  }

  // The first sight of a target resting unseen is an acquisition: as many points as the
  // detector wants of a candidate, clear of the support surface by twice its noise band (returns
  // just above a floor seen at a grazing angle are the floor's noise), and only once that
  // surface is known (until then what is found near a resting target is as likely the surface
  // as the target).
  bool first_sight(const Found& found) const {
    if (found.points < static_cast<std::size_t>(c_.loss.min_points)) return false;
    if (!background_ || !c_.background.support_plane) return true;
    // A target in the air has no surface around it being sampled: it waits for nothing.
    if (support_.pending()) return false;
    return !on_support(found.position);
  }

  // Within twice the support surface's noise band of it (the band first_sight keeps clear of).
  bool on_support(const Eigen::Vector3d& p) const {
    if (!background_ || !background_->support()) return false;
    return std::abs(background_->support()->distance(p)) <= 2 * background_->support_thickness();
  }

  // --- tracking ---------------------------------------------------------------------------
  std::vector<TimedPoint> mode_sought(std::vector<TimedPoint> points,
                                      const Eigen::Vector3d& from) const {
    if (!c_.measurement.mode_seeking) return points;
    return densest_target(std::move(points), from, target_radius_);
  }

  // The measurement of the target's returns `points`: their mean time, and its centre.
  Found measured(const std::vector<TimedPoint>& points) const {
    Found f = summarise(points);
    f.position = centre_of(f.position);
    return f;
  }

  // The target's centre from the centroid of its returns (measurement.surface_offset).
  Eigen::Vector3d centre_of(const Eigen::Vector3d& centroid) const {
    return centre_behind(centroid, c_.measurement.surface_offset * target_radius_);
  }

  void follow(const NeighborSearch& search, const FrameInput& frame, FrameResult& r) {
    const double end = frame.stamp_s;
    const double window_start = frame.window.front().start_s();
    const double query_t =
        std::max(c_.measurement.point_time ? (window_start + end) / 2 : end, filter_->stamp());
    const Gate gate = make_gate(*filter_, gate_size_, query_t, frame.window.size(),
                                radius_at_.at(query_t, gate_size_.radius_m));
    const Eigen::Vector3d& centre = gate.centre;
    const auto t0 = Clock::now();
    std::vector<TimedPoint> points =
        foreground_points(search, frame.window, gate, background_ ? &*background_ : nullptr);
    r.search_s = seconds(t0, Clock::now());
    if (c_.measurement.deskew) deskew(points, predicted_velocity(*filter_, query_t), query_t);
    r.search_centre = centre;
    const std::size_t slices =
        resting_unseen()
            ? 1
            : slice_count(c_.measurement.slice_scans, c_.integration.sliding, frame.window.size());
    if (slices > 1) {
      update_sliced(std::move(points), frame, slices, r);
    } else {
      Found found = measured(mode_sought(std::move(points), centre));
      if (resting_unseen() && !first_sight(found)) found.points = 0;
      if (found.points > 0) update_with(found, end, r);
    }
    if (!r.detected && resting_unseen()) {
      // At rest where it is known to be: the start again, not a prediction drifting from it.
      filter_ = make_filter(c_, std::max(end, filter_->stamp()), start_.position_sensor);
      radius_at_.updated(filter_->stamp());
      last_detection_s_ = filter_->stamp();
      last_update_s_.reset();
    } else if (!r.detected && early_search_due(end)) {
      // Unseen for a while: the track may have gone off while the target is in view elsewhere.
      // A target-sized candidate outside the gate is taken now, not after max_unseen_s.
      if (const auto best = detect(frame, r, /*in_flight=*/true)) {
        start_track(*best, frame, r);
        return;
      }
    }
    const bool hold = !r.detected && c_.miss == MissPolicy::hold;
    r.estimate = hold ? filter_->position() : filter_->extrapolate(std::max(end, filter_->stamp()));
    if (c_.loss.enabled && lost(end)) {
      lose_track();
      r.tracked = false;
    }
  }

  // The filter updated with a measurement of `found.points` (> 0) returns, its prediction to
  // the measurement's time with sigma_a times `process_scale`.
  void update_with(const Found& found, double end, FrameResult& r, double process_scale = 1.0) {
    const double measured_s = c_.measurement.point_time ? found.time_s : end;
    const double t = std::max(measured_s, filter_->stamp());
    if (!repeated(measured_s)) {
      filter_->predict_scaled(t, process_scale);
      filter_->update_scaled(found.position,
                             centroid_noise_scale(c_.measurement.point_spread, target_radius_,
                                                  measurement_sigma(c_), found.points));
      radius_at_.updated(filter_->stamp());
      last_update_s_ = measured_s;
      r.measured = true;
      r.measured_s = measured_s;
      r.measurement = found.position;
    }
    last_detection_s_ = t;
    last_position_ = filter_->position();
    left_start_ =
        left_start_ || (last_position_ - start_.position_sensor).norm() >= target_radius_ / 2;
    r.detected = true;
    r.points += found.points;
    phase_ = Phase::tracking;  // resting at the start: this was the first sight
  }

  // The gate's points split into `slices` runs of consecutive scans of `window`, each measured
  // in time order: mode seeking from the prediction to the slice's middle, then an update at
  // its points' mean time, so the next slice is sought from a prediction that has seen it.
  void update_sliced(std::vector<TimedPoint> points, const FrameInput& frame, std::size_t slices,
                     FrameResult& r) {
    const std::span<const ScanView> window = frame.window;
    // The white-acceleration noise is per step, so s short steps would let the velocity change
    // by far less than one step over the window does, though the target manoeuvres as much.
    // The first update's step comes from the frame before, a long step already; the steps
    // within the window each carry the noise of one over the window (sigma_a sqrt(s)).
    const double inner_scale = std::sqrt(static_cast<double>(slices));
    std::vector<std::vector<TimedPoint>> parts = split_slices(points, window.size(), slices);
    for (std::size_t k = 0; k < slices; ++k) {
      if (parts[k].empty()) continue;
      const double middle = slice_middle_s(window, slices, k);
      const Eigen::Vector3d centre = filter_->extrapolate(std::max(middle, filter_->stamp()));
      const Found found = measured(mode_sought(std::move(parts[k]), centre));
      if (found.points > 0) update_with(found, frame.stamp_s, r, r.detected ? inner_scale : 1.0);
    }
  }

  // measurement.once: a measurement not later than the last update's is not applied. With
  // point_time its time is its points' mean: a window that slid on with no new return of the
  // target finds the same returns at the same mean. (Windows that share only some returns keep
  // being applied: that overlap is the sliding method's own.)
  bool repeated(double measured_s) const {
    return c_.measurement.once && last_update_s_ && measured_s <= *last_update_s_;
  }

  bool lost(double t) const {
    if (t - last_detection_s_ > c_.loss.max_unseen_s) return true;
    const Eigen::Matrix3d P = filter_->position_covariance(std::max(t, filter_->stamp()));
    return std::sqrt(P.trace() / 3) > c_.loss.max_sigma_m;
  }

  // Only with a scene model: without one every target-sized patch of scene is a candidate, and
  // a track merely unseen for a moment would move to one.
  bool early_search_due(double t) const {
    return c_.loss.enabled && c_.loss.early_search_s > 0 && background_ && !resting_unseen() &&
           t - last_detection_s_ > c_.loss.early_search_s;
  }

  // --- acquisition ------------------------------------------------------------------------
  void acquire(const FrameInput& frame, FrameResult& r) {
    r.tracked = false;
    r.estimate = last_position_;
    r.search_centre = last_position_;
    if (phase_ == Phase::acquiring && background_ &&
        frame.stamp_s < start_.stamp_s + c_.background.persist_s + kAcquireMarginS)
      return;
    if (const auto best = detect(frame, r)) start_track(*best, frame, r);
  }

  // The detector's best candidate in a region grown from the last position at the target's
  // speed since it was last seen (past a limit, or before any track, the whole view).
  // A track not lost yet moves only to a candidate clear of the support surface (`in_flight`):
  // an unlearned patch of floor is the likeliest target-sized foreground far from the track.
  std::optional<Candidate> detect(const FrameInput& frame, FrameResult& r,
                                  bool in_flight = false) const {
    DetectorOptions o;
    o.target_radius_m = target_radius_;
    o.min_points = static_cast<std::size_t>(c_.loss.min_points);  // validated >= 1
    o.centre = last_position_;
    const double since = frame.stamp_s - last_detection_s_;
    const bool first_acquisition = phase_ == Phase::acquiring;
    if (!first_acquisition && since < c_.loss.search_all_after_s)
      o.region_m = target_radius_ + c_.gate.max_radius_m + c_.loss.search_speed_mps * since;
    const auto t0 = Clock::now();
    std::vector<Candidate> candidates =
        detect_targets(frame.window, background_ ? &*background_ : nullptr, o);
    r.search_s += seconds(t0, Clock::now());
    if (in_flight)
      std::erase_if(candidates, [&](const Candidate& c) { return on_support(c.centroid); });
    if (candidates.empty()) return std::nullopt;
    // Re-acquisition takes the candidate nearest the last position; a first acquisition, with
    // nothing to be near, the one with the most returns.
    if (!first_acquisition) return candidates.front();
    return *std::max_element(
        candidates.begin(), candidates.end(),
        [](const Candidate& a, const Candidate& b) { return a.points < b.points; });
  }

  void start_track(const Candidate& best, const FrameInput& frame, FrameResult& r) {
    const double t = c_.measurement.point_time ? best.mean_time_s : frame.stamp_s;
    filter_ = make_filter(c_, std::min(t, frame.stamp_s), centre_of(best.centroid));
    radius_at_.updated(filter_->stamp());
    last_update_s_ = t;  // the candidate's returns are the filter's first measurement
    phase_ = Phase::tracking;
    last_detection_s_ = filter_->stamp();
    last_position_ = filter_->position();
    r.tracked = true;
    r.detected = true;
    r.points = best.points;
    r.measured = true;
    r.measured_s = t;
    r.measurement = centre_of(best.centroid);
    r.estimate = filter_->extrapolate(frame.stamp_s);
  }

  TrackerConfig c_;
  TrackStart start_;
  FrameResults& out_;
  double target_radius_;
  GateSize gate_size_;
  SearchRadius radius_at_;  // the filter's own widening (cv) of the gate's radius
  Phase phase_ = Phase::acquiring;
  std::unique_ptr<Filter> filter_;  // the track's (has_track()), else none
  std::optional<BackgroundModel> background_;
  double last_detection_s_ = 0;
  std::optional<double> last_update_s_;  // the measurement time of the filter's last update
  Eigen::Vector3d last_position_ = Eigen::Vector3d::Zero();
  StartSupport support_;  // the surface under the known start, sampled from the first scans
  // The track has been away from the known start: the scene guard's, not the lifecycle's (a
  // target seen at its start and still there is tracked, and its surroundings still guarded).
  bool left_start_ = false;
};

}  // namespace

std::unique_ptr<Lane> make_robust_lane(const TrackerConfig& config, const TrackStart& start,
                                       const NeighborSearch& search, FrameResults& out) {
  require_points(config, search);
  return std::make_unique<RobustLane>(config, start, out);
}

}  // namespace uavtrack::detail
