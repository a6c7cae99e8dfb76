#pragma once
// Extended Kalman filter over a CTRV model: state [px, py, pz, v, yaw, yaw_rate, vz], where v is
// the signed horizontal speed along the heading yaw (negative: flying backwards along it),
// turning at yaw_rate; vz is the climb rate.
// The state itself is propagated through the nonlinear motion (not only the covariance through
// the Jacobian); the measurement is the position, so the update is linear.
#include <Eigen/Core>

#include "uavtrack/track/filter.hpp"

namespace uavtrack {

class ExtendedKalmanFilter final : public Filter {
 public:
  using State = Eigen::Matrix<double, 7, 1>;
  using Matrix = Eigen::Matrix<double, 7, 7>;
  enum Index { kPx, kPy, kPz, kV, kYaw, kYawRate, kVz };

  ExtendedKalmanFilter(const EkfParams& params, double stamp_s, const Eigen::Vector3d& position);

  Eigen::Vector3d predict(double stamp_s) override { return predict_scaled(stamp_s, 1.0); }
  Eigen::Vector3d predict_scaled(double stamp_s, double noise_scale) override;
  void update(const Eigen::Vector3d& measurement) override { update_scaled(measurement, 1.0); }
  void update_scaled(const Eigen::Vector3d& measurement, double noise_scale) override;
  void miss(MissPolicy policy) override;
  Eigen::Vector3d position() const override { return x_.head<3>(); }
  double stamp() const override { return stamp_s_; }
  Eigen::Vector3d extrapolate(double stamp_s) const override;
  Eigen::Matrix3d position_covariance(double stamp_s) const override;

  const State& state() const { return x_; }
  const Matrix& covariance() const { return P_; }

  /// The CTRV motion over dt; smooth through yaw_rate = 0 (series form there, no branch jump).
  static State motion(const State& x, double dt);
  /// d motion / d x at x.
  static Matrix jacobian(const State& x, double dt);
  /// Longitudinal, cross-track, yaw and vertical white accelerations mapped into the state.
  static Matrix process_noise(const EkfParams& params, const State& x, double dt);
  /// The linear update's posterior `linear` with its (v, yaw) correction applied to the prior
  /// as the horizontal velocity change it stands for (see ekf.cpp); the rest as `linear`.
  static State velocity_as_vector(const State& prior, const State& linear);

 private:
  void align_heading(const Eigen::Vector3d& measurement);

  EkfParams params_;
  double stamp_s_;
  State x_;
  State x_before_predict_;
  Matrix P_;
  Eigen::Vector3d start_;
  bool has_heading_ = false;
};

}  // namespace uavtrack
