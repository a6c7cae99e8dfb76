#pragma once
// Extended Kalman filter over a CTRV model: state [px, py, pz, v, yaw, yaw_rate, vz], where v is
// the signed horizontal speed along the heading yaw (negative: flying backwards along it),
// turning at yaw_rate; vz is the climb rate.
// The state itself is propagated through the nonlinear motion (not only the covariance through
// the Jacobian); the measurement is the position, so the update is linear.
#include <Eigen/Core>

#include "uavtrack/track/filter.hpp"

namespace uavtrack {

/// ctrv: the EKF of ekf.hpp. covariance_only: the authors' public code's "EKF"
/// (covariance_only_ekf.hpp): a CTRV Jacobian propagates the covariance of the KF's state, the
/// state itself is never moved by the prediction.
enum class EkfModel { ctrv, covariance_only };

/// Its parameters (the object "ekf" of a tracker config): EKF over a CTRV state [px, py, pz, v,
/// yaw, yaw_rate, vz] (v: signed horizontal speed along the heading yaw).
struct EkfParams {
  EkfModel model = EkfModel::ctrv;
  double sigma_a = 5.0;                 // m/s^2, longitudinal acceleration noise (as KfParams)
  double sigma_cross_acc = 5.0;         // m/s^2, cross-track acceleration noise: a quadrotor
                                        // tilts as hard sideways as forwards (as sigma_a)
  double heading_speed = 0.5;           // m/s, below this speed the heading is undetermined:
                                        // cross-track noise turns it by a dt v / (v^2 + this^2)
                                        // and a measurement may re-align it (ekf.cpp)
  double sigma_yaw_acc = 1.0;           // rad/s^2
  double sigma_vz_acc = 1.0;            // m/s^2
  double sigma_z = 0.1;                 // m, as KfParams::sigma_z
  double initial_pos_sigma = 0.1;       // m
  double initial_speed_sigma = 1.0;     // m/s (starts at rest)
  double initial_yaw_sigma = 3.14;      // rad (heading unknown at start)
  double initial_yaw_rate_sigma = 0.5;  // rad/s
  double initial_vz_sigma = 0.5;        // m/s
};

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
  Eigen::Vector3d position() const override { return x_.head<3>(); }
  Eigen::VectorXd state_vector() const override { return x_; }
  void set_state_vector(const Eigen::VectorXd& v) override { x_ = v; }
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
  Matrix P_;
  Eigen::Vector3d start_;
  bool has_heading_ = false;
};

}  // namespace uavtrack
