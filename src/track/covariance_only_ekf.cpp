// The authors' covariance-only "EKF" (see covariance_only_ekf.hpp).
#include "uavtrack/track/covariance_only_ekf.hpp"

#include <cmath>

#include "uavtrack/track/kf.hpp"
#include "uavtrack/track/position_update.hpp"

namespace uavtrack {

CovarianceOnlyEkf::CovarianceOnlyEkf(const KfParams& kf, const EkfParams& ekf, double stamp_s,
                                     const Eigen::Vector3d& position)
    : kf_(kf), stamp_s_(stamp_s), P_(KalmanFilter::initial_covariance(kf)) {
  x_ << position, Eigen::Vector3d::Zero();
  const double a = ekf.sigma_a * ekf.sigma_a;
  const double yaw = ekf.sigma_yaw_acc * ekf.sigma_yaw_acc;
  Q_ = Matrix::Zero();
  Q_.diagonal() << a, a, a, a, yaw, yaw;
}

CovarianceOnlyEkf::Matrix CovarianceOnlyEkf::jacobian(const State& x, double dt) {
  // Their code reads the velocity entries as CTRV's speed, yaw and yaw rate.
  const double v = x(3);
  const double yaw_rate = x(5);
  const double w = std::abs(yaw_rate) > 1e-3 ? yaw_rate : 1e-3;
  const double yaw = x(4) + yaw_rate * dt;  // the yaw after the step, with the unclamped rate
  const double s0 = std::sin(yaw), c0 = std::cos(yaw);
  const double s1 = std::sin(yaw + w * dt), c1 = std::cos(yaw + w * dt);
  Matrix F = Matrix::Identity();
  F(0, 3) = (s1 - s0) / w;
  F(0, 4) = v / w * (c1 - c0);
  F(0, 5) = dt * v / w * c1 - v / (w * w) * (s1 - s0);
  F(1, 3) = (c0 - c1) / w;
  F(1, 4) = v / w * (s1 - s0);
  F(1, 5) = dt * v / w * s1 - v / (w * w) * (c0 - c1);
  return F;
}

CovarianceOnlyEkf::Matrix CovarianceOnlyEkf::propagated(double dt) const {
  const Matrix F = jacobian(x_, dt);
  return F * P_ * F.transpose() + Q_;
}

Eigen::Vector3d CovarianceOnlyEkf::predict(double stamp_s) {
  P_ = propagated(KalmanFilter::motion_step(kf_, stamp_s_, stamp_s));
  stamp_s_ = stamp_s;
  return position();
}

void CovarianceOnlyEkf::update_scaled(const Eigen::Vector3d& z, double noise_scale) {
  position_update(x_, P_, z, kf_.sigma_z * noise_scale);
}

Eigen::Vector3d CovarianceOnlyEkf::extrapolate(double) const {
  return position();
}

Eigen::Matrix3d CovarianceOnlyEkf::position_covariance(double stamp_s) const {
  return propagated(KalmanFilter::motion_step(kf_, stamp_s_, stamp_s)).topLeftCorner<3, 3>();
}

}  // namespace uavtrack
