#pragma once
// The "EKF" of the authors' public code (TIERS/dynamic_scan_tracking, predictEKF), reproduced so
// the `authors` profile runs what they ran. It keeps the KF's state [p, v] and start, but its
// prediction only propagates the covariance: P = F P F' + Q with F a CTRV Jacobian evaluated
// as if the state's last three entries were (speed, yaw, yaw rate) and Q constant (not scaled
// by dt). The state is never moved, so the position changes through updates only and the
// velocity rows never reach it. docs/tracking.md lists how this differs from a CTRV EKF.
#include <Eigen/Core>

#include "uavtrack/track/ekf.hpp"
#include "uavtrack/track/filter.hpp"
#include "uavtrack/track/kf.hpp"

namespace uavtrack {

class CovarianceOnlyEkf final : public Filter {
 public:
  using State = Eigen::Matrix<double, 6, 1>;
  using Matrix = Eigen::Matrix<double, 6, 6>;

  /// kf: the state's start, the measurement noise and the step (fixed_dt_s); ekf: sigma_a and
  /// sigma_yaw_acc, the constant process noise of the position/"speed" and "yaw" entries.
  CovarianceOnlyEkf(const KfParams& kf, const EkfParams& ekf, double stamp_s,
                    const Eigen::Vector3d& position);

  Eigen::Vector3d predict(double stamp_s) override;
  void update(const Eigen::Vector3d& measurement) override { update_scaled(measurement, 1.0); }
  void update_scaled(const Eigen::Vector3d& measurement, double noise_scale) override;
  Eigen::Vector3d position() const override { return x_.head<3>(); }
  Eigen::VectorXd state_vector() const override { return x_; }
  void set_state_vector(const Eigen::VectorXd& v) override { x_ = v; }
  double stamp() const override { return stamp_s_; }
  Eigen::Vector3d extrapolate(double stamp_s) const override;
  Eigen::Matrix3d position_covariance(double stamp_s) const override;

  const State& state() const { return x_; }
  const Matrix& covariance() const { return P_; }

  /// The authors' Jacobian at x over dt (a yaw rate within 1e-3 of zero is taken as 1e-3).
  static Matrix jacobian(const State& x, double dt);

 private:
  Matrix propagated(double dt) const;

  KfParams kf_;
  Matrix Q_;
  double stamp_s_;
  State x_;
  Matrix P_;
};

}  // namespace uavtrack
