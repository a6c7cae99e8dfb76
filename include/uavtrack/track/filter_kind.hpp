#pragma once
// The filters a tracker config may choose; each is one entry of the registry
// (filter_registry.hpp), which gives its name, help, parameters and factory.
namespace uavtrack {

// cv: the paper's tracking by detection (cv.hpp); cv_naive: the first reading of it, kept as a
// baseline (cv_naive.hpp); cv_ekf: the EKF's machinery with the KF's model (equals kf);
// imm: interacting multiple models, a calm and a manoeuvring constant-velocity KF (imm.hpp).
enum class FilterKind { kf, ekf, cv, cv_ekf, imm, cv_naive };

enum class MissPolicy {
  predict,  // no points: KF/EKF predict only, CV extrapolates (the paper's behaviour)
  hold,     // no points: the position stays where it was (KF/EKF keep the grown covariance)
};

}  // namespace uavtrack
