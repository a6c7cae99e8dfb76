#pragma once
// The extended Kalman filter's machinery (state propagated through a motion function, the
// covariance through its Jacobian) run with the KF's constant-velocity model. With a linear
// model an EKF is the KF, so this filter equals `kf` to rounding (a test holds it to 1e-9):
// whatever separates `ekf` from `kf` in a sweep is the CTRV model, not the EKF.
#include <Eigen/Core>

#include "uavtrack/track/filter.hpp"
#include "uavtrack/track/kf.hpp"

namespace uavtrack {

class CvExtendedKalmanFilter final : public Filter {
 public:
  using State = Eigen::Matrix<double, 6, 1>;
  using Matrix = Eigen::Matrix<double, 6, 6>;

  CvExtendedKalmanFilter(const KfParams& params, double stamp_s, const Eigen::Vector3d& position);

  Eigen::Vector3d predict(double stamp_s) override { return predict_scaled(stamp_s, 1.0); }
  Eigen::Vector3d predict_scaled(double stamp_s, double noise_scale) override;
  void update(const Eigen::Vector3d& measurement) override { update_scaled(measurement, 1.0); }
  void update_scaled(const Eigen::Vector3d& measurement, double noise_scale) override;
  Eigen::Vector3d position() const override { return x_.head<3>(); }
  Eigen::VectorXd state_vector() const override { return x_; }
  void set_state_vector(const Eigen::VectorXd& v) override { x_ = v; }
  double stamp() const override { return stamp_s_; }
  Eigen::Vector3d extrapolate(double stamp_s) const override;
  Eigen::Matrix3d position_covariance(double stamp_s) const override;

  /// The motion over dt as a function of the state, and its Jacobian.
  static State motion(const State& x, double dt);
  static Matrix jacobian(double dt);

 private:
  KfParams params_;
  double stamp_s_;
  State x_;
  Matrix P_;
};

}  // namespace uavtrack
