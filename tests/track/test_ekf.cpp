#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "uavtrack/track/ekf.hpp"

namespace uavtrack {
namespace {

using Ekf = ExtendedKalmanFilter;

Ekf::Matrix numeric_jacobian(const Ekf::State& x, double dt) {
  Ekf::Matrix J;
  for (int c = 0; c < 7; ++c) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[c]));
    Ekf::State plus = x, minus = x;
    plus[c] += h;
    minus[c] -= h;
    J.col(c) = (Ekf::motion(plus, dt) - Ekf::motion(minus, dt)) / (2 * h);
  }
  return J;
}

class EkfJacobian : public testing::TestWithParam<double> {};

TEST_P(EkfJacobian, MatchesNumericalDifferentiation) {
  const double yaw_rate = GetParam();
  for (const double dt : {0.02, 0.1, 0.5}) {
    for (const double yaw : {0.3, 2.5, -1.9}) {
      Ekf::State x;
      x << 4.0, -2.0, 1.5, 3.2, yaw, yaw_rate, -0.4;
      const Ekf::Matrix analytic = Ekf::jacobian(x, dt);
      const Ekf::Matrix numeric = numeric_jacobian(x, dt);
      EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-7)
          << "yaw_rate " << yaw_rate << " dt " << dt << " yaw " << yaw << "\n"
          << analytic << "\n\n"
          << numeric;
    }
  }
}

// Straight flight, the series region (|yaw_rate dt| < 1e-3) and its edge, and real turns.
INSTANTIATE_TEST_SUITE_P(YawRates, EkfJacobian,
                         testing::Values(0.0, 1e-7, -1e-4, 1.9e-3, 2.1e-3, 0.05, -0.8, 2.0));

TEST(Ekf, MotionIsTheCtrvModel) {
  Ekf::State x;
  x << 1, 2, 3, 2.0, 0.4, 0.7, 0.5;
  const double dt = 0.3;
  const Ekf::State y = Ekf::motion(x, dt);
  const double v = 2.0, yaw = 0.4, w = 0.7;
  EXPECT_NEAR(y[0], 1 + v / w * (std::sin(yaw + w * dt) - std::sin(yaw)), 1e-12);
  EXPECT_NEAR(y[1], 2 + v / w * (std::cos(yaw) - std::cos(yaw + w * dt)), 1e-12);
  EXPECT_NEAR(y[2], 3 + 0.5 * dt, 1e-12);
  EXPECT_NEAR(y[4], yaw + w * dt, 1e-12);
  EXPECT_EQ(y[3], v);
  EXPECT_EQ(y[5], w);
  EXPECT_EQ(y[6], 0.5);
}

TEST(Ekf, MotionIsContinuousThroughZeroYawRate) {
  Ekf::State straight, turning;
  straight << 0, 0, 0, 3.0, 1.0, 0.0, 0;
  turning = straight;
  turning[5] = 1e-9;
  const double dt = 0.2;
  EXPECT_NEAR((Ekf::motion(straight, dt) - Ekf::motion(turning, dt)).head<2>().norm(), 0.0, 1e-9);
  EXPECT_NEAR(Ekf::motion(straight, dt)[0], 3.0 * dt * std::cos(1.0), 1e-15);
}

TEST(Ekf, PropagatesTheStateNotOnlyTheCovariance) {
  EkfParams p;
  Ekf ekf(p, 0.0, {0, 0, 0});
  // Feed a target flying along +y at 2 m/s: speed and heading become observable.
  for (int k = 1; k <= 40; ++k) {
    ekf.predict(0.05 * k);
    ekf.update({0, 0.1 * k, 0});
  }
  EXPECT_NEAR(std::abs(ekf.state()[Ekf::kV]), 2.0, 0.1);
  const Eigen::Vector3d before = ekf.position();
  const Eigen::Vector3d predicted = ekf.predict(2.5);  // 0.5 s without a measurement
  EXPECT_NEAR(predicted.y() - before.y(), 1.0, 0.1);
  EXPECT_NEAR(predicted.x() - before.x(), 0.0, 0.1);
}

TEST(Ekf, MissHoldKeepsThePosition) {
  Ekf ekf({}, 0.0, {0, 0, 0});
  for (int k = 1; k <= 10; ++k) {
    ekf.predict(0.1 * k);
    ekf.update({0.2 * k, 0, 0});
  }
  const Eigen::Vector3d before = ekf.position();
  const double var_before = ekf.covariance()(0, 0);
  ekf.predict(1.1);
  ekf.miss(MissPolicy::hold);
  EXPECT_EQ(ekf.position(), before);
  EXPECT_GT(ekf.covariance()(0, 0), var_before);
}

TEST(Ekf, YawStaysWrapped) {
  Ekf ekf({}, 0.0, {0, 0, 0});
  for (int k = 1; k <= 20; ++k) {
    ekf.predict(0.1 * k);
    ekf.update({std::cos(0.3 * k), std::sin(0.3 * k), 0});  // circling: yaw keeps growing
    EXPECT_LE(std::abs(ekf.state()[Ekf::kYaw]), std::numbers::pi);
  }
}

}  // namespace
}  // namespace uavtrack
