#pragma once
// `cv-naive`: the first, literal reading of the paper's CV, kept as a baseline. No filter: the
// estimate is the measurement; the next search centre is the last measurement plus the velocity
// between the last two measurements times the elapsed time. Over 20 ms frames that velocity is
// mostly centroid noise, which is why it runs away (docs/tracking.md); `cv` (cv.hpp) is the
// method as the paper means it.
#include <Eigen/Core>

#include "uavtrack/track/filter.hpp"

namespace uavtrack {

class ConstantVelocityTracker final : public Filter {
 public:
  ConstantVelocityTracker(double stamp_s, const Eigen::Vector3d& position);

  Eigen::Vector3d predict(double stamp_s) override;
  void update(const Eigen::Vector3d& measurement) override;
  Eigen::Vector3d position() const override { return estimate_; }
  /// The estimate and the velocity; setting them anchors the extrapolation there at the stamp.
  Eigen::VectorXd state_vector() const override;
  void set_state_vector(const Eigen::VectorXd& v) override;
  double stamp() const override { return stamp_s_; }
  Eigen::Vector3d extrapolate(double stamp_s) const override;
  /// No filter, so no covariance: an uncertainty that grows from the detection's noise at the
  /// target's speed limit over the time since the last measurement (the radius widens with it).
  Eigen::Matrix3d position_covariance(double stamp_s) const override;

  /// Between the last two measurements (the start counts as one); zero until the first.
  const Eigen::Vector3d& velocity() const { return velocity_; }

 private:
  double stamp_s_;     // the current frame
  double measured_s_;  // the last measurement (or the start): velocity
  Eigen::Vector3d measured_;
  double anchor_s_;  // where extrapolation starts: the last measurement, or a held position
  Eigen::Vector3d anchor_;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d estimate_;
};

}  // namespace uavtrack
