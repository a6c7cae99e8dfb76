// The EKF's machinery with the constant-velocity model (see cv_ekf.hpp).
#include "uavtrack/track/cv_ekf.hpp"

#include <stdexcept>

#include "uavtrack/track/filter_registry.hpp"
#include "uavtrack/track/kf.hpp"
#include "uavtrack/track/position_update.hpp"

namespace uavtrack {

CvExtendedKalmanFilter::CvExtendedKalmanFilter(const KfParams& params, double stamp_s,
                                               const Eigen::Vector3d& position)
    : params_(params), stamp_s_(stamp_s) {
  x_ << position, Eigen::Vector3d::Zero();
  P_ = KalmanFilter::initial_covariance(params);
}

CvExtendedKalmanFilter::State CvExtendedKalmanFilter::motion(const State& x, double dt) {
  State out = x;
  out.head<3>() += dt * x.tail<3>();
  return out;
}

CvExtendedKalmanFilter::Matrix CvExtendedKalmanFilter::jacobian(double dt) {
  return KalmanFilter::transition(dt);  // d motion / d x: the model is linear
}

Eigen::Vector3d CvExtendedKalmanFilter::predict_scaled(double stamp_s, double noise_scale) {
  const double dt = KalmanFilter::motion_step(params_, stamp_s_, stamp_s);
  const Matrix F = jacobian(dt);
  P_ = F * P_ * F.transpose() + KalmanFilter::process_noise(params_.sigma_a * noise_scale, dt);
  x_ = motion(x_, dt);
  stamp_s_ = stamp_s;
  return position();
}

void CvExtendedKalmanFilter::update_scaled(const Eigen::Vector3d& z, double noise_scale) {
  position_update(x_, P_, z, params_.sigma_z * noise_scale);
}

Eigen::Vector3d CvExtendedKalmanFilter::extrapolate(double stamp_s) const {
  return motion(x_, stamp_s - stamp_s_).head<3>();
}

Eigen::Matrix3d CvExtendedKalmanFilter::position_covariance(double stamp_s) const {
  const double dt = stamp_s - stamp_s_;
  const Matrix F = jacobian(dt);
  return (F * P_ * F.transpose() + KalmanFilter::process_noise(params_.sigma_a, dt))
      .topLeftCorner<3, 3>();
}

extern const FilterEntry kCvEkfFilter{
    FilterKind::cv_ekf, "cv-ekf",
    "the EKF's machinery with the KF's model and parameters (equals kf)",
    [](const FilterParams& p, double stamp_s, const Eigen::Vector3d& position) {
      return std::unique_ptr<Filter>(
          new CvExtendedKalmanFilter(p.get<KfParams>(), stamp_s, position));
    },
    [](const FilterParams& p) { return p.get<KfParams>().sigma_z; }};

}  // namespace uavtrack
