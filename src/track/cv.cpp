// Tracking by detection (see cv.hpp).
#include "uavtrack/track/cv.hpp"

#include <stdexcept>

namespace uavtrack {

ConstantVelocityTracker::ConstantVelocityTracker(double stamp_s, const Eigen::Vector3d& position)
    : stamp_s_(stamp_s),
      measured_s_(stamp_s),
      measured_(position),
      anchor_s_(stamp_s),
      anchor_(position),
      estimate_(position),
      previous_estimate_(position) {}

Eigen::Vector3d ConstantVelocityTracker::predict(double stamp_s) {
  if (stamp_s < stamp_s_)
    throw std::logic_error("ConstantVelocityTracker::predict: stamp goes back in time");
  previous_estimate_ = estimate_;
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

void ConstantVelocityTracker::miss(MissPolicy policy) {
  if (policy == MissPolicy::predict) return;  // the extrapolation is the estimate
  // hold: the centre stays where it was and the next extrapolation starts from there.
  anchor_ = estimate_ = previous_estimate_;
  anchor_s_ = stamp_s_;
}

}  // namespace uavtrack
