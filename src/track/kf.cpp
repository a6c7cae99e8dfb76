// Linear constant-velocity Kalman filter (see kf.hpp).
#include "uavtrack/track/kf.hpp"

#include <stdexcept>

#include "uavtrack/track/filter_registry.hpp"
#include "uavtrack/track/position_update.hpp"

namespace uavtrack {

template <class V, json_io::Either<KfParams> S>
void fields(V& v, S& kf) {
  using json_io::positive;
  v("sigma_a", kf.sigma_a, positive);
  v("sigma_z", kf.sigma_z, positive);
  v("initial_pos_sigma", kf.initial_pos_sigma, positive);
  v("initial_vel_sigma", kf.initial_vel_sigma, positive);
  v("initial_vel_sigma_z", kf.initial_vel_sigma_z, json_io::at_least(0));
  v("fixed_dt_s", kf.fixed_dt_s, json_io::at_least(0));
}

KalmanFilter::KalmanFilter(const KfParams& params, double stamp_s, const Eigen::Vector3d& position)
    : params_(params), stamp_s_(stamp_s) {
  x_ << position, Eigen::Vector3d::Zero();
  P_ = initial_covariance(params);
}

KalmanFilter::Matrix KalmanFilter::initial_covariance(const KfParams& params) {
  const double v = params.initial_vel_sigma;
  const double vz = params.initial_vel_sigma_z > 0 ? params.initial_vel_sigma_z : v;
  Matrix P = Matrix::Zero();
  P.diagonal() << Eigen::Vector3d::Constant(params.initial_pos_sigma * params.initial_pos_sigma),
      v * v, v * v, vz * vz;
  return P;
}

KalmanFilter::Matrix KalmanFilter::transition(double dt) {
  Matrix F = Matrix::Identity();
  F.topRightCorner<3, 3>().diagonal().setConstant(dt);
  return F;
}

KalmanFilter::Matrix KalmanFilter::process_noise(double sigma_a, double dt) {
  const double q = sigma_a * sigma_a;
  const double dt2 = dt * dt;
  Matrix Q = Matrix::Zero();
  Q.topLeftCorner<3, 3>().diagonal().setConstant(q * dt2 * dt2 / 4);
  Q.topRightCorner<3, 3>().diagonal().setConstant(q * dt2 * dt / 2);
  Q.bottomLeftCorner<3, 3>().diagonal().setConstant(q * dt2 * dt / 2);
  Q.bottomRightCorner<3, 3>().diagonal().setConstant(q * dt2);
  return Q;
}

double KalmanFilter::motion_step(const KfParams& params, double from_s, double to_s) {
  if (to_s < from_s) throw std::logic_error("KalmanFilter::predict: stamp goes back in time");
  return params.fixed_dt_s > 0 ? params.fixed_dt_s : to_s - from_s;
}

Eigen::Vector3d KalmanFilter::predict_scaled(double stamp_s, double noise_scale) {
  const double dt = motion_step(params_, stamp_s_, stamp_s);
  const Matrix F = transition(dt);
  x_ = F * x_;
  P_ = F * P_ * F.transpose() + process_noise(params_.sigma_a * noise_scale, dt);
  stamp_s_ = stamp_s;
  return position();
}

void KalmanFilter::update_scaled(const Eigen::Vector3d& z, double noise_scale) {
  position_update(x_, P_, z, params_.sigma_z * noise_scale);
}

Eigen::Vector3d KalmanFilter::extrapolate(double stamp_s) const {
  return x_.head<3>() + x_.tail<3>() * (stamp_s - stamp_s_);
}

Eigen::Matrix3d KalmanFilter::position_covariance(double stamp_s) const {
  const double dt = stamp_s - stamp_s_;
  const Matrix F = transition(dt);
  return (F * P_ * F.transpose() + process_noise(params_.sigma_a, dt)).topLeftCorner<3, 3>();
}

extern const FilterEntry kKfFilter{
    FilterKind::kf,
    "kf",
    "linear Kalman filter, constant velocity",
    [](const FilterParams& p, double stamp_s, const Eigen::Vector3d& position) {
      return std::unique_ptr<Filter>(new KalmanFilter(p.get<KfParams>(), stamp_s, position));
    },
    [](const FilterParams& p) { return p.get<KfParams>().sigma_z; },
    [] { return own_params<KfParams>("kf", FilterKind::kf, ParamsWritten::always); }};

}  // namespace uavtrack
