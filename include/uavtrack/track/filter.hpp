#pragma once
// The filters behind the tracking loop, one per file (kf.cpp, ekf.cpp, cv.cpp, cv_ekf.cpp,
// imm.cpp, cv_naive.cpp, covariance_only_ekf.cpp). A filter is an estimator only: per frame the
// loop calls predict(stamp) for the search centre, then update(measurement) when points were
// found; position() is the frame's estimate. What a frame without points does (miss "hold") and
// how far the loop searches are the loop's (src/track/lane.hpp), the same for every filter.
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
  virtual Eigen::Vector3d position() const = 0;
  /// The estimate without its uncertainty (the KF's and EKF's state; the IMM's models' states
  /// and mode probabilities; cv's last detection and velocity). set_state_vector() of one taken
  /// before a prediction puts the estimate back where it was at the new stamp and keeps the
  /// grown uncertainty: the loop's miss "hold" (src/track/lane.hpp).
  virtual Eigen::VectorXd state_vector() const = 0;
  virtual void set_state_vector(const Eigen::VectorXd& v) = 0;

  // For the robust tracker (the paper's loop uses only the four above).
  /// The stamp the state is at.
  virtual double stamp() const = 0;
  /// The position the motion model gives at `stamp_s` (>= stamp()), the state left unchanged:
  /// the output at a window's end after an update at the points' mean time.
  virtual Eigen::Vector3d extrapolate(double stamp_s) const = 0;
  /// The position's covariance the motion model gives at `stamp_s` (>= stamp()): the gate.
  virtual Eigen::Matrix3d position_covariance(double stamp_s) const = 0;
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
