// The paper's tracking by detection (see cv.hpp).
#include "uavtrack/track/cv.hpp"

#include <algorithm>
#include <stdexcept>

#include "uavtrack/track/filter_registry.hpp"

namespace uavtrack {

template <class V, json_io::Either<CvParams> S>
void fields(V& v, S& cv) {
  using json_io::positive;
  v("velocity_baseline_s", cv.velocity_baseline_s, positive);
  v("max_speed_mps", cv.max_speed_mps, positive);
  v("radius_growth_mps", cv.radius_growth_mps, json_io::at_least(0));
  v("max_radius_m", cv.max_radius_m, positive);
}

DetectionTracker::DetectionTracker(const CvParams& params, double stamp_s,
                                   const Eigen::Vector3d& position)
    : params_(params), stamp_s_(stamp_s) {
  detections_[0] = {stamp_s, position};
}

Eigen::Vector3d DetectionTracker::predict(double stamp_s) {
  if (stamp_s < stamp_s_) throw std::logic_error("DetectionTracker::predict: stamp goes back");
  stamp_s_ = stamp_s;
  return extrapolate(stamp_s);
}

void DetectionTracker::update(const Eigen::Vector3d& z) {
  newest_ = (newest_ + 1) % detections_.size();
  detections_[newest_] = {stamp_s_, z};
  count_ = std::min(count_ + 1, detections_.size());
  fit_velocity();
}

// Least squares over the newest detections back to the first one at least the baseline older
// (all of the ring when it does not reach that far). Two detections: their difference.
void DetectionTracker::fit_velocity() {
  const std::size_t ring = detections_.size();
  const double newest_t = detections_[newest_].t;
  std::size_t used = 1;
  while (used < count_ &&
         newest_t - detections_[(newest_ + ring - used + 1) % ring].t < params_.velocity_baseline_s)
    ++used;
  double mean_t = 0;
  Eigen::Vector3d mean_p = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < used; ++k) {
    const Detection& d = detections_[(newest_ + ring - k) % ring];
    mean_t += d.t;
    mean_p += d.p;
  }
  mean_t /= static_cast<double>(used);
  mean_p /= static_cast<double>(used);
  double stt = 0;
  Eigen::Vector3d stp = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < used; ++k) {
    const Detection& d = detections_[(newest_ + ring - k) % ring];
    stt += (d.t - mean_t) * (d.t - mean_t);
    stp += (d.t - mean_t) * (d.p - mean_p);
  }
  if (!(stt > 0)) return;  // detections at one instant say nothing about the velocity
  velocity_ = stp / stt;
  const double speed = velocity_.norm();
  if (speed > params_.max_speed_mps) velocity_ *= params_.max_speed_mps / speed;
}

Eigen::Vector3d DetectionTracker::extrapolate(double stamp_s) const {
  const Detection& d = detections_[newest_];
  return d.p + velocity_ * (stamp_s - d.t);
}

Eigen::Matrix3d DetectionTracker::position_covariance(double stamp_s) const {
  constexpr double kDetectionSigmaM = 0.1;  // a centroid of a few surface points
  const double sigma =
      kDetectionSigmaM + params_.radius_growth_mps * (stamp_s - last_detection_s());
  return Eigen::Matrix3d::Identity() * sigma * sigma;
}

Eigen::VectorXd DetectionTracker::state_vector() const {
  Eigen::VectorXd v(6);
  v << detections_[newest_].p, velocity_;
  return v;
}

void DetectionTracker::set_state_vector(const Eigen::VectorXd& v) {
  detections_[newest_].p = v.head<3>();
  velocity_ = v.tail<3>();
}

extern const FilterEntry kCvFilter{
    FilterKind::cv,
    "cv",
    "the paper's tracking by detection: the estimate is the detection",
    [](const FilterParams& p, double stamp_s, const Eigen::Vector3d& position) {
      return std::unique_ptr<Filter>(new DetectionTracker(p.get<CvParams>(), stamp_s, position));
    },
    [](const FilterParams&) { return 0.0; },  // no noise model
    [] { return own_params<CvParams>("cv", FilterKind::cv, ParamsWritten::when_chosen); },
    [](const FilterParams& p) {
      const CvParams& cv = p.get<CvParams>();
      return SearchWidening{cv.radius_growth_mps, cv.max_radius_m};
    }};

}  // namespace uavtrack
