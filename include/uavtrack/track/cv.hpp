#pragma once
// `cv`: the paper's "tracking by detection" as its authors describe it (Qingqing et al. 2021,
// adaptive scan integration). No filter: the estimate is the last detection. The next search
// centre extrapolates it with a velocity fitted to the detections over a baseline of at least
// `velocity_baseline_s` (a 20 ms difference of two centroids is mostly noise), clamped to the
// UAV's speed limit. A frame without points holds the last detection (whatever the miss policy:
// that is the method) while the loop widens the search radius with the time since it, up to a
// cap (CvParams; the registry entry's SearchWidening). With
// `--scans adaptive` the window also keeps growing over empty frames (adaptive_integration.hpp).
#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "uavtrack/track/filter.hpp"

namespace uavtrack {

/// Its parameters (the object "cv" of a tracker config, written only for cv). The paper's CV
/// ("tracking by detection", cv.hpp): no filter, the estimate is the detection.
struct CvParams {
  double velocity_baseline_s = 0.2;  // velocity: a least-squares fit of the detections back to
                                     // the first one this much older (0.1 m centroid noise
                                     // over 20 ms would be 7 m/s of velocity noise)
  double max_speed_mps = 6.0;        // |v| clamp, the UAV's physical limit (PX4's 5 m/s cruise
                                     // speed in position mode, plus margin)
  double radius_growth_mps = 2.0;    // the search radius widens at this rate from the last
                                     // detection on (how far a manoeuvre takes the target
                                     // from the extrapolation) ...
  double max_radius_m = 1.5;         // ... up to this
};

class DetectionTracker final : public Filter {
 public:
  DetectionTracker(const CvParams& params, double stamp_s, const Eigen::Vector3d& position);

  Eigen::Vector3d predict(double stamp_s) override;
  void update(const Eigen::Vector3d& measurement) override;
  Eigen::Vector3d position() const override { return detections_[newest_].p; }
  /// The last detection and the velocity: a prediction moves neither.
  Eigen::VectorXd state_vector() const override;
  void set_state_vector(const Eigen::VectorXd& v) override;
  double stamp() const override { return stamp_s_; }
  Eigen::Vector3d extrapolate(double stamp_s) const override;
  /// The detection's noise growing at radius_growth_mps since the last detection.
  Eigen::Matrix3d position_covariance(double stamp_s) const override;

  const Eigen::Vector3d& velocity() const { return velocity_; }
  double last_detection_s() const { return detections_[newest_].t; }

 private:
  struct Detection {
    double t = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
  };
  void fit_velocity();

  CvParams params_;
  double stamp_s_;
  // The last detections, a ring (the start counts as one): enough for any baseline at 100 Hz
  // frames up to 0.3 s; a full ring fits over what it holds.
  std::array<Detection, 32> detections_{};
  std::size_t newest_ = 0, count_ = 1;
  Eigen::Vector3d velocity_ = Eigen::Vector3d::Zero();
};

}  // namespace uavtrack
