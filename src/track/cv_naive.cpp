// Tracking by detection (see cv_naive.hpp).
#include "uavtrack/track/cv_naive.hpp"

#include <stdexcept>

#include "uavtrack/track/filter_registry.hpp"

namespace uavtrack {

ConstantVelocityTracker::ConstantVelocityTracker(double stamp_s, const Eigen::Vector3d& position)
    : stamp_s_(stamp_s),
      measured_s_(stamp_s),
      measured_(position),
      anchor_s_(stamp_s),
      anchor_(position),
      estimate_(position) {}

Eigen::Vector3d ConstantVelocityTracker::predict(double stamp_s) {
  if (stamp_s < stamp_s_)
    throw std::logic_error("ConstantVelocityTracker::predict: stamp goes back in time");
  stamp_s_ = stamp_s;
  estimate_ = anchor_ + velocity_ * (stamp_s - anchor_s_);
  return estimate_;
}

void ConstantVelocityTracker::update(const Eigen::Vector3d& z) {
  const double dt = stamp_s_ - measured_s_;
  if (dt > 0) velocity_ = (z - measured_) / dt;
  measured_ = anchor_ = estimate_ = z;
  measured_s_ = anchor_s_ = stamp_s_;
}

Eigen::Vector3d ConstantVelocityTracker::extrapolate(double stamp_s) const {
  return anchor_ + velocity_ * (stamp_s - anchor_s_);
}

Eigen::Matrix3d ConstantVelocityTracker::position_covariance(double stamp_s) const {
  constexpr double kDetectionSigmaM = 0.1;   // a centroid of a few surface points
  constexpr double kSpeedUncertainty = 2.0;  // m/s: a quadrotor's change of velocity per second
  const double sigma = kDetectionSigmaM + kSpeedUncertainty * (stamp_s - measured_s_);
  return Eigen::Matrix3d::Identity() * sigma * sigma;
}

Eigen::VectorXd ConstantVelocityTracker::state_vector() const {
  Eigen::VectorXd v(6);
  v << estimate_, velocity_;
  return v;
}

void ConstantVelocityTracker::set_state_vector(const Eigen::VectorXd& v) {
  // The next extrapolation starts from here, now.
  anchor_ = estimate_ = v.head<3>();
  velocity_ = v.tail<3>();
  anchor_s_ = stamp_s_;
}

extern const FilterEntry kCvNaiveFilter{
    FilterKind::cv_naive, "cv-naive",
    "the first, literal reading of the paper's CV (a baseline: it runs away)",
    [](const FilterParams&, double stamp_s, const Eigen::Vector3d& position) {
      return std::unique_ptr<Filter>(new ConstantVelocityTracker(stamp_s, position));
    },
    [](const FilterParams&) { return 0.0; }};  // no noise model, no parameters

}  // namespace uavtrack
