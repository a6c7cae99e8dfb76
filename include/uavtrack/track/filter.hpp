#pragma once
// The filters behind the tracking loop, one per file (kf.cpp, ekf.cpp, cv.cpp, cv_ekf.cpp,
// imm.cpp, cv_naive.cpp, covariance_only_ekf.cpp). Per frame the loop calls predict(stamp) for the
// search centre, then update(measurement) when points were found or miss(policy) when none were;
// position() is the frame's estimate.
#include <Eigen/Core>
#include <memory>

#include "uavtrack/track/filter_kind.hpp"

namespace uavtrack {

class Filter {
 public:
  virtual ~Filter() = default;
  /// Moves the state to `stamp_s` (not before the last stamp) and returns the predicted position.
  virtual Eigen::Vector3d predict(double stamp_s) = 0;
  /// As predict(), with the process noise's standard deviation (sigma_a) multiplied by
  /// `noise_scale` > 0 (every motion noise input's, for the EKF and each IMM model): a step known
  /// to stand for a longer one. The filters without a motion noise (cv, cv-naive) ignore it.
  virtual Eigen::Vector3d predict_scaled(double stamp_s, double /*noise_scale*/) {
    return predict(stamp_s);
  }
  /// Corrects the prediction of the current stamp with a measured position.
  virtual void update(const Eigen::Vector3d& measurement) = 0;
  /// As update(), with the measurement noise's standard deviation (sigma_z) multiplied by
  /// `noise_scale` > 0: a measurement known to be better or worse than the configured one.
  /// Filters without a noise model (cv, cv-naive) ignore the scale.
  virtual void update_scaled(const Eigen::Vector3d& measurement, double /*noise_scale*/) {
    update(measurement);
  }
  /// No measurement at the current stamp. predict: the prediction stands (KF/EKF) or the
  /// extrapolation does (CV); hold: the position of the previous stamp is kept.
  virtual void miss(MissPolicy policy) = 0;
  virtual Eigen::Vector3d position() const = 0;

  // For the robust tracker (the paper's loop uses only the four above).
  /// The stamp the state is at.
  virtual double stamp() const = 0;
  /// The position the motion model gives at `stamp_s` (>= stamp()), the state left unchanged:
  /// the output at a window's end after an update at the points' mean time.
  virtual Eigen::Vector3d extrapolate(double stamp_s) const = 0;
  /// The position's covariance the motion model gives at `stamp_s` (>= stamp()): the gate.
  virtual Eigen::Matrix3d position_covariance(double stamp_s) const = 0;
  /// The radius to search at `stamp_s` given the configured one. Only `cv` widens it (with the
  /// time since its last detection); a Kalman filter's search region is the gate's business.
  virtual double search_radius(double /*stamp_s*/, double base_m) const { return base_m; }
};

struct TrackerConfig;

/// The measurement noise (sigma_z, m) of the filter `config.filter`; 0 for the filters without
/// one (cv, cv-naive).
double measurement_sigma(const TrackerConfig& config);

/// The filter `config.filter` with its parameters, at rest at `position` at `stamp_s`
/// (filter_registry.hpp).
std::unique_ptr<Filter> make_filter(const TrackerConfig& config, double stamp_s,
                                    const Eigen::Vector3d& position);

}  // namespace uavtrack
