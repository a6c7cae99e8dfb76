// predict_scaled (the sliced windows' steps, measurement.slice_scans) multiplies every motion
// noise of every filter that has one, so the filters stay comparable with slices on: cv-ekf
// equals the KF there too (test_cv_ekf.cpp), and the EKF and the IMM are not made stiffer than
// the KF.
#include <gtest/gtest.h>

#include "uavtrack/track/ekf.hpp"
#include "uavtrack/track/filter.hpp"
#include "uavtrack/track/imm.hpp"
#include "uavtrack/track/kf.hpp"

namespace uavtrack {
namespace {

/// The configuration with every motion noise of `kind`'s filter times `scale`.
TrackerConfig with_noise(FilterKind kind, double scale) {
  TrackerConfig c;
  c.filter = kind;
  c.filter_params.get<KfParams>().sigma_a *= scale;
  c.filter_params.get<EkfParams>().sigma_a *= scale;
  c.filter_params.get<EkfParams>().sigma_cross_acc *= scale;
  c.filter_params.get<EkfParams>().sigma_yaw_acc *= scale;
  c.filter_params.get<EkfParams>().sigma_vz_acc *= scale;
  c.filter_params.get<ImmParams>().sigma_a_calm *= scale;
  c.filter_params.get<ImmParams>().sigma_a_manoeuvre *= scale;
  return c;
}

class ScaledPrediction : public testing::TestWithParam<FilterKind> {};

TEST_P(ScaledPrediction, IsThePredictionWithEveryMotionNoiseTimesTheScale) {
  // From the start, where the three have the same state and covariance (the noise plays no
  // part in either yet).
  const Eigen::Vector3d start(4, -2, 1);
  auto scaled = make_filter(with_noise(GetParam(), 1.0), 0.0, start);
  auto wide = make_filter(with_noise(GetParam(), 2.5), 0.0, start);
  auto plain = make_filter(with_noise(GetParam(), 1.0), 0.0, start);
  scaled->predict_scaled(0.25, 2.5);
  wide->predict(0.25);
  plain->predict(0.25);
  EXPECT_TRUE(scaled->position_covariance(0.25).isApprox(wide->position_covariance(0.25), 1e-12))
      << scaled->position_covariance(0.25) << "\n"
      << wide->position_covariance(0.25);
  EXPECT_GT(scaled->position_covariance(0.25).trace(),
            plain->position_covariance(0.25).trace() * 1.01);
  EXPECT_EQ(scaled->position(), plain->position());  // the state moves alike
}

INSTANTIATE_TEST_SUITE_P(Filters, ScaledPrediction,
                         testing::Values(FilterKind::kf, FilterKind::cv_ekf, FilterKind::ekf,
                                         FilterKind::imm),
                         [](const auto& info) {
                           std::string name = to_string(info.param);
                           std::erase(name, '-');
                           return name;
                         });

}  // namespace
}  // namespace uavtrack
