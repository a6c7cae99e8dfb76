// CTRV extended Kalman filter (see ekf.hpp).
//
// With a = yaw_rate * dt the horizontal motion is written through sinc-like functions
//   px' = px + v dt (cos(yaw) s(a) - sin(yaw) c(a)),  py' = py + v dt (sin(yaw) s(a) + cos(yaw)
//   c(a)), s(a) = sin(a) / a,  c(a) = (1 - cos(a)) / a,
// which equals the textbook v / yaw_rate (sin(yaw + a) - sin(yaw)) form but has no division by
// the yaw rate: near a = 0 the Taylor series of s and c (and of their derivatives) take over,
// so both the motion and its Jacobian are smooth through straight flight.
#include "uavtrack/track/ekf.hpp"

#include <Eigen/LU>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "uavtrack/track/covariance_only_ekf.hpp"
#include "uavtrack/track/filter_registry.hpp"
#include "uavtrack/track/kf.hpp"
#include "uavtrack/track/position_update.hpp"

namespace uavtrack {

inline constexpr json_io::Name<EkfModel> kEkfModelNames[] = {
    {EkfModel::ctrv, "ctrv"}, {EkfModel::covariance_only, "covariance-only"}};
constexpr std::span<const json_io::Name<EkfModel>> names(EkfModel) {
  return kEkfModelNames;
}

template <class V, json_io::Either<EkfParams> S>
void fields(V& v, S& ekf) {
  using json_io::positive;
  v("model", ekf.model);
  v("sigma_a", ekf.sigma_a, positive);
  v("sigma_cross_acc", ekf.sigma_cross_acc, positive);
  v("heading_speed", ekf.heading_speed, positive);
  v("sigma_yaw_acc", ekf.sigma_yaw_acc, positive);
  v("sigma_vz_acc", ekf.sigma_vz_acc, positive);
  v("sigma_z", ekf.sigma_z, positive);
  v("initial_pos_sigma", ekf.initial_pos_sigma, positive);
  v("initial_speed_sigma", ekf.initial_speed_sigma, positive);
  v("initial_yaw_sigma", ekf.initial_yaw_sigma, positive);
  v("initial_yaw_rate_sigma", ekf.initial_yaw_rate_sigma, positive);
  v("initial_vz_sigma", ekf.initial_vz_sigma, positive);
}
namespace {

constexpr double kSeriesBelow = 1e-3;  // |a| below: series (error < a^4/120 ~ 1e-14)

struct Turn {
  double s, c, ds, dc;  // s(a), c(a) and their derivatives d/da
};

Turn turn(double a) {
  if (std::abs(a) < kSeriesBelow) {
    const double a2 = a * a;
    return {1 - a2 / 6, a / 2 - a * a2 / 24, -a / 3 + a * a2 / 30, 0.5 - a2 / 8};
  }
  const double sin_a = std::sin(a), cos_a = std::cos(a);
  return {sin_a / a, (1 - cos_a) / a, (a * cos_a - sin_a) / (a * a),
          (a * sin_a - (1 - cos_a)) / (a * a)};
}

double wrap_angle(double angle) {
  return std::remainder(angle, 2 * std::numbers::pi);  // (-pi, pi]
}

}  // namespace

ExtendedKalmanFilter::ExtendedKalmanFilter(const EkfParams& params, double stamp_s,
                                           const Eigen::Vector3d& position)
    : params_(params), stamp_s_(stamp_s) {
  x_.setZero();
  x_.head<3>() = position;
  start_ = position;
  auto sq = [](double v) { return v * v; };
  P_.setZero();
  P_.diagonal() << Eigen::Vector3d::Constant(sq(params.initial_pos_sigma)),
      sq(params.initial_speed_sigma), sq(params.initial_yaw_sigma),
      sq(params.initial_yaw_rate_sigma), sq(params.initial_vz_sigma);
}

ExtendedKalmanFilter::State ExtendedKalmanFilter::motion(const State& x, double dt) {
  const double v = x[kV], yaw = x[kYaw];
  const Turn t = turn(x[kYawRate] * dt);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  State out = x;
  out[kPx] += v * dt * (cy * t.s - sy * t.c);
  out[kPy] += v * dt * (sy * t.s + cy * t.c);
  out[kPz] += x[kVz] * dt;
  out[kYaw] += x[kYawRate] * dt;
  return out;
}

ExtendedKalmanFilter::Matrix ExtendedKalmanFilter::jacobian(const State& x, double dt) {
  const double v = x[kV], yaw = x[kYaw];
  const Turn t = turn(x[kYawRate] * dt);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double along_x = cy * t.s - sy * t.c;  // d px' / d(v dt)
  const double along_y = sy * t.s + cy * t.c;
  Matrix F = Matrix::Identity();
  F(kPx, kV) = dt * along_x;
  F(kPx, kYaw) = -v * dt * along_y;
  F(kPx, kYawRate) = v * dt * dt * (cy * t.ds - sy * t.dc);
  F(kPy, kV) = dt * along_y;
  F(kPy, kYaw) = v * dt * along_x;
  F(kPy, kYawRate) = v * dt * dt * (sy * t.ds + cy * t.dc);
  F(kPz, kVz) = dt;
  F(kYaw, kYawRate) = dt;
  return F;
}

ExtendedKalmanFilter::Matrix ExtendedKalmanFilter::process_noise(const EkfParams& params,
                                                                 const State& x, double dt) {
  // Noise inputs [longitudinal acc, cross-track acc, yaw acc, vertical acc], each held over the
  // interval. A cross-track acceleration moves the position sideways and turns the velocity:
  // by a dt / v at speed; v / (v^2 + v0^2) keeps that finite at hover, where the heading is
  // undetermined and the position term alone carries it.
  Eigen::Matrix<double, 7, 4> G = Eigen::Matrix<double, 7, 4>::Zero();
  const double half_dt2 = dt * dt / 2;
  const double cy = std::cos(x[kYaw]), sy = std::sin(x[kYaw]);
  const double v = x[kV], v0 = params.heading_speed;
  G(kPx, 0) = half_dt2 * cy;
  G(kPy, 0) = half_dt2 * sy;
  G(kV, 0) = dt;
  G(kPx, 1) = -half_dt2 * sy;
  G(kPy, 1) = half_dt2 * cy;
  G(kYaw, 1) = dt * v / (v * v + v0 * v0);
  G(kYaw, 2) = half_dt2;
  G(kYawRate, 2) = dt;
  G(kPz, 3) = half_dt2;
  G(kVz, 3) = dt;
  auto sq = [](double s) { return s * s; };
  const Eigen::Vector4d variances(sq(params.sigma_a), sq(params.sigma_cross_acc),
                                  sq(params.sigma_yaw_acc), sq(params.sigma_vz_acc));
  return G * variances.asDiagonal() * G.transpose();
}

Eigen::Vector3d ExtendedKalmanFilter::predict_scaled(double stamp_s, double noise_scale) {
  const double dt = stamp_s - stamp_s_;
  if (dt < 0) throw std::logic_error("ExtendedKalmanFilter::predict: stamp goes back in time");
  const Matrix F = jacobian(x_, dt);
  // Every noise input's sigma times the scale: Q = G diag(sigma^2) G' times its square.
  P_ = F * P_ * F.transpose() + noise_scale * noise_scale * process_noise(params_, x_, dt);
  x_ = motion(x_, dt);
  x_[kYaw] = wrap_angle(x_[kYaw]);
  stamp_s_ = stamp_s;
  return position();
}

void ExtendedKalmanFilter::update_scaled(const Eigen::Vector3d& z, double noise_scale) {
  align_heading(z);
  const State prior = x_;
  position_update(x_, P_, z, params_.sigma_z * noise_scale);
  x_ = velocity_as_vector(prior, x_);
}

ExtendedKalmanFilter::State ExtendedKalmanFilter::velocity_as_vector(const State& prior,
                                                                     const State& linear) {
  // The linear update corrects (v, yaw) along the prior's Jacobian d(vx, vy)/d(v, yaw), which
  // holds for small corrections only: a heading correction of dyaw at speed v stands for a
  // velocity change of v dyaw across the heading, but added to yaw it turns the whole velocity,
  // new speed included. After a long prediction at low speed (N = 50: 0.5 s) the correction is
  // radians, and the filter would fly off in a direction no measurement showed. So the
  // correction is applied as the velocity change it stands for; (v, yaw) are recovered from the
  // vector, the heading on the axis nearer the prior's (v keeps its sign convention).
  const double v = prior[kV], c = std::cos(prior[kYaw]), s = std::sin(prior[kYaw]);
  const double dv = linear[kV] - v, dyaw = linear[kYaw] - prior[kYaw];
  const Eigen::Vector2d velocity(v * c + c * dv - v * s * dyaw, v * s + s * dv + v * c * dyaw);
  State out = linear;
  out[kYaw] = prior[kYaw];
  out[kV] = velocity.norm();
  if (out[kV] > 0) {
    const double heading = std::atan2(velocity.y(), velocity.x());
    const bool backwards = std::cos(heading - prior[kYaw]) < 0;
    out[kYaw] = backwards ? heading + std::numbers::pi : heading;
    if (backwards) out[kV] = -out[kV];
  }
  out[kYaw] = wrap_angle(out[kYaw]);
  return out;
}

void ExtendedKalmanFilter::align_heading(const Eigen::Vector3d& z) {
  // Below heading_speed the heading barely affects the motion, so the Jacobian's heading column
  // (proportional to v) nearly vanishes and no measurement could turn it: a target leaving at
  // right angles to it would never gain speed. A horizontal displacement the model did not
  // predict sets it instead: from the start, the first one beyond sigma_z (two-point
  // initialisation); later, an innovation beyond 3 sigma_z while slow. Once there is a heading
  // it is an axis: the direction nearer the current yaw is taken and v's sign says which way,
  // so a reversal passes through v = 0 and never flips the heading by pi.
  if (has_heading_ && std::abs(x_[kV]) >= params_.heading_speed) return;
  const Eigen::Vector2d from = has_heading_ ? Eigen::Vector2d(x_.head<2>()) : start_.head<2>();
  const Eigen::Vector2d d = z.head<2>() - from;
  if (d.norm() <= (has_heading_ ? 3.0 : 1.0) * params_.sigma_z) return;
  double yaw = std::atan2(d.y(), d.x());
  if (has_heading_ && std::cos(yaw - x_[kYaw]) < 0) yaw += std::numbers::pi;
  x_[kYaw] = wrap_angle(yaw);
  has_heading_ = true;
}

Eigen::Vector3d ExtendedKalmanFilter::extrapolate(double stamp_s) const {
  return motion(x_, stamp_s - stamp_s_).head<3>();
}

Eigen::Matrix3d ExtendedKalmanFilter::position_covariance(double stamp_s) const {
  const double dt = stamp_s - stamp_s_;
  const Matrix F = jacobian(x_, dt);
  return (F * P_ * F.transpose() + process_noise(params_, x_, dt)).topLeftCorner<3, 3>();
}

extern const FilterEntry kEkfFilter{
    FilterKind::ekf,
    "ekf",
    "extended Kalman filter, constant turn rate and velocity (ekf.model covariance-only: the "
    "authors' covariance-only EKF on the KF's parameters)",
    [](const FilterParams& p, double stamp_s, const Eigen::Vector3d& position) {
      const EkfParams& ekf = p.get<EkfParams>();
      if (ekf.model == EkfModel::covariance_only)
        return std::unique_ptr<Filter>(
            new CovarianceOnlyEkf(p.get<KfParams>(), ekf, stamp_s, position));
      return std::unique_ptr<Filter>(new ExtendedKalmanFilter(ekf, stamp_s, position));
    },
    [](const FilterParams& p) {
      const EkfParams& ekf = p.get<EkfParams>();
      return ekf.model == EkfModel::covariance_only ? p.get<KfParams>().sigma_z : ekf.sigma_z;
    },
    [] { return own_params<EkfParams>("ekf", FilterKind::ekf, ParamsWritten::always); }};

}  // namespace uavtrack
