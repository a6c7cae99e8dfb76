#include <gtest/gtest.h>

#include "lane.hpp"
#include "uavtrack/track/kf.hpp"

namespace uavtrack {
namespace {

constexpr double kTol = 1e-12;

TEST(KalmanFilter, StartsAtRestWithTheConfiguredCovariance) {
  const KalmanFilter kf({}, 5.0, {1, 2, 3});
  EXPECT_EQ(kf.state(), (KalmanFilter::State() << 1, 2, 3, 0, 0, 0).finished());
  EXPECT_NEAR(kf.covariance()(0, 0), 0.01, kTol);
  EXPECT_NEAR(kf.covariance()(5, 5), 1.0, kTol);
  EXPECT_EQ(kf.covariance()(0, 3), 0.0);
}

TEST(KalmanFilter, ProcessNoiseIsTheWhiteAccelerationModel) {
  // sigma_a = 2, dt = 0.1: 4 * [[1e-4/4, 1e-3/2], [1e-3/2, 1e-2]] per axis.
  const KalmanFilter::Matrix Q = KalmanFilter::process_noise(2.0, 0.1);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(Q(a, a), 1e-4, kTol);
    EXPECT_NEAR(Q(a, a + 3), 2e-3, kTol);
    EXPECT_NEAR(Q(a + 3, a), 2e-3, kTol);
    EXPECT_NEAR(Q(a + 3, a + 3), 4e-2, kTol);
    for (int b = 0; b < 3; ++b)
      if (b != a) {
        EXPECT_EQ(Q(a, b), 0.0);  // axes are independent
      }
  }
}

TEST(KalmanFilter, AScaledPredictionIsOneWithSigmaATimesTheScale) {
  KfParams p;
  p.sigma_a = 2.0;
  KfParams doubled = p;
  doubled.sigma_a = 4.0;
  KalmanFilter scaled(p, 0.0, {1, 2, 3}), plain(p, 0.0, {1, 2, 3}), wide(doubled, 0.0, {1, 2, 3});
  scaled.predict_scaled(0.1, 2.0);
  plain.predict(0.1);
  wide.predict(0.1);
  EXPECT_TRUE(scaled.covariance().isApprox(wide.covariance(), kTol));
  EXPECT_GT(scaled.covariance()(3, 3), plain.covariance()(3, 3) + 0.1);
  EXPECT_EQ(scaled.state(), plain.state());
}

TEST(KalmanFilter, PredictAndUpdateMatchHandComputedMatrices) {
  KfParams p;
  p.sigma_a = 2.0;
  p.sigma_z = 0.1;
  p.initial_pos_sigma = 0.1;
  p.initial_vel_sigma = 1.0;
  KalmanFilter kf(p, 0.0, {1, 1, 1});

  // Per axis P0 = [[0.01, 0], [0, 1]], dt = 0.1:
  // F P0 F^T = [[0.01 + 0.01, 0.1], [0.1, 1]], plus Q = [[1e-4, 2e-3], [2e-3, 4e-2]].
  const Eigen::Vector3d centre = kf.predict(0.1);
  EXPECT_EQ(centre, Eigen::Vector3d(1, 1, 1));  // at rest
  const double p11 = 0.0201, p12 = 0.102, p22 = 1.04;
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(kf.covariance()(a, a), p11, kTol);
    EXPECT_NEAR(kf.covariance()(a, a + 3), p12, kTol);
    EXPECT_NEAR(kf.covariance()(a + 3, a + 3), p22, kTol);
  }

  // z = p + [0.5, -0.2, 0]: S = p11 + 0.01 = 0.0301, K = [p11, p12] / S.
  kf.update({1.5, 0.8, 1.0});
  const double S = 0.0301, k1 = p11 / S, k2 = p12 / S;
  const Eigen::Vector3d innovation(0.5, -0.2, 0.0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(kf.state()[a], 1.0 + k1 * innovation[a], kTol);
    EXPECT_NEAR(kf.state()[a + 3], k2 * innovation[a], kTol);
    // (I - K H) P: [[p11 (1 - k1), p12 (1 - k1)], [., p22 - k2 p12]].
    EXPECT_NEAR(kf.covariance()(a, a), p11 * 0.01 / S, kTol);
    EXPECT_NEAR(kf.covariance()(a, a + 3), p12 * 0.01 / S, kTol);
    EXPECT_NEAR(kf.covariance()(a + 3, a), p12 * 0.01 / S, kTol);
    EXPECT_NEAR(kf.covariance()(a + 3, a + 3), p22 - p12 * p12 / S, kTol);
  }
  EXPECT_NEAR(kf.position().x(), 1.0 + 0.5 * 0.0201 / 0.0301, kTol);
}

TEST(KalmanFilter, UsesTheActualFrameIntervals) {
  KalmanFilter kf({}, 0.0, {0, 0, 0});
  kf.predict(0.1);
  kf.update({0.1, 0, 0});
  const double v = kf.state()[3];
  ASSERT_GT(v, 0.0);
  const double x = kf.state()[0];
  // A longer gap extrapolates further: x + v dt with dt = 0.35, not a fixed frame period.
  EXPECT_NEAR(kf.predict(0.45).x(), x + v * 0.35, kTol);
}

TEST(KalmanFilter, MissPredictKeepsThePredictionHoldKeepsThePosition) {
  KalmanFilter moving({}, 0.0, {0, 0, 0});
  moving.predict(0.1);
  moving.update({0.2, 0, 0});
  KalmanFilter held = moving;
  const Eigen::Vector3d before = moving.position();

  const Eigen::Vector3d predicted = moving.predict(0.2);  // miss "predict": it stands
  EXPECT_EQ(moving.position(), predicted);
  EXPECT_GT(predicted.x(), before.x());

  detail::MissHold hold(MissPolicy::hold);  // the loop's (lane.hpp)
  hold.before_predict(held);
  held.predict(0.2);
  hold.missed(held);
  EXPECT_EQ(held.position(), before);
  // Either way the uncertainty grew over the unobserved interval.
  EXPECT_EQ(held.covariance(), moving.covariance());
}

TEST(KalmanFilter, RefusesToPredictBackInTime) {
  KalmanFilter kf({}, 1.0, {0, 0, 0});
  EXPECT_THROW(kf.predict(0.5), std::logic_error);
}

}  // namespace
}  // namespace uavtrack
