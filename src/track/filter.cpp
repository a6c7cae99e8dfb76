// make_filter: the one place that maps FilterKind to a filter.
#include "uavtrack/track/covariance_only_ekf.hpp"
#include "uavtrack/track/cv.hpp"
#include "uavtrack/track/cv_ekf.hpp"
#include "uavtrack/track/cv_naive.hpp"
#include "uavtrack/track/ekf.hpp"
#include "uavtrack/track/imm.hpp"
#include "uavtrack/track/kf.hpp"

namespace uavtrack {

std::unique_ptr<Filter> make_kf(const KfParams& params, double stamp_s,
                                const Eigen::Vector3d& position) {
  return std::make_unique<KalmanFilter>(params, stamp_s, position);
}

std::unique_ptr<Filter> make_ekf(const EkfParams& params, double stamp_s,
                                 const Eigen::Vector3d& position) {
  return std::make_unique<ExtendedKalmanFilter>(params, stamp_s, position);
}

std::unique_ptr<Filter> make_imm(const ImmParams& params, double stamp_s,
                                 const Eigen::Vector3d& position) {
  return std::make_unique<InteractingMultipleModel>(params, stamp_s, position);
}

std::unique_ptr<Filter> make_cv(const CvParams& params, double stamp_s,
                                const Eigen::Vector3d& position) {
  return std::make_unique<DetectionTracker>(params, stamp_s, position);
}

std::unique_ptr<Filter> make_cv_naive(double stamp_s, const Eigen::Vector3d& position) {
  return std::make_unique<ConstantVelocityTracker>(stamp_s, position);
}

double measurement_sigma(const TrackerConfig& config) {
  switch (config.filter) {
    case FilterKind::kf:
    case FilterKind::cv_ekf:
      return config.kf.sigma_z;
    case FilterKind::ekf:
      return config.ekf.model == EkfModel::covariance_only ? config.kf.sigma_z : config.ekf.sigma_z;
    case FilterKind::imm:
      return config.imm.sigma_z;
    case FilterKind::cv:
    case FilterKind::cv_naive:
      return 0;
  }
  return 0;
}

std::unique_ptr<Filter> make_filter(const TrackerConfig& config, double stamp_s,
                                    const Eigen::Vector3d& position) {
  switch (config.filter) {
    case FilterKind::kf:
      return make_kf(config.kf, stamp_s, position);
    case FilterKind::ekf:
      if (config.ekf.model == EkfModel::covariance_only)
        return std::make_unique<CovarianceOnlyEkf>(config.kf, config.ekf, stamp_s, position);
      return make_ekf(config.ekf, stamp_s, position);
    case FilterKind::cv:
      return make_cv(config.cv, stamp_s, position);
    case FilterKind::cv_naive:
      return make_cv_naive(stamp_s, position);
    case FilterKind::cv_ekf:
      return std::make_unique<CvExtendedKalmanFilter>(config.kf, stamp_s, position);
    case FilterKind::imm:
      return make_imm(config.imm, stamp_s, position);
  }
  return nullptr;
}

}  // namespace uavtrack
