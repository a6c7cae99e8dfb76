#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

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

TEST(Ekf, ProcessNoiseAtHoverIsTheSameInEveryHorizontalDirection) {
  // Longitudinal and cross-track accelerations are equally likely at hover: whatever the
  // heading, the position noise of one interval is sigma^2 dt^4 / 4 both ways.
  EkfParams p;
  const double dt = 0.2, expected = p.sigma_a * p.sigma_a * std::pow(dt, 4) / 4;
  for (const double yaw : {0.0, 0.7, -2.0}) {
    Ekf::State x = Ekf::State::Zero();
    x[Ekf::kYaw] = yaw;
    const Ekf::Matrix Q = Ekf::process_noise(p, x, dt);
    EXPECT_NEAR(Q(Ekf::kPx, Ekf::kPx), expected, 1e-15) << yaw;
    EXPECT_NEAR(Q(Ekf::kPy, Ekf::kPy), expected, 1e-15) << yaw;
    EXPECT_NEAR(Q(Ekf::kPx, Ekf::kPy), 0.0, 1e-15) << yaw;
    EXPECT_NEAR(Q(Ekf::kYaw, Ekf::kYaw), p.sigma_yaw_acc * p.sigma_yaw_acc * std::pow(dt, 4) / 4,
                1e-15);
    EXPECT_LT((Q - Q.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(Ekf, CrossTrackNoiseTurnsTheHeadingAtSpeed) {
  // A cross-track acceleration a over dt turns a velocity v by a dt / v: at 4 m/s a 5 m/s^2
  // manoeuvre is 1.25 rad/s of heading change, far more than the yaw acceleration's noise.
  EkfParams p;
  Ekf::State x = Ekf::State::Zero();
  x[Ekf::kV] = -4.0;  // the sign does not matter
  const double dt = 0.1, v0 = p.heading_speed;
  const double turn = p.sigma_cross_acc * dt * 4.0 / (16.0 + v0 * v0);
  const Ekf::Matrix Q = Ekf::process_noise(p, x, dt);
  EXPECT_NEAR(Q(Ekf::kYaw, Ekf::kYaw), turn * turn + std::pow(p.sigma_yaw_acc * dt * dt / 2, 2),
              1e-15);
  EXPECT_GT(Q(Ekf::kYaw, Ekf::kYaw), 100 * std::pow(p.sigma_yaw_acc * dt * dt / 2, 2));
  x[Ekf::kV] = 0.0;  // at hover the heading is undetermined: the position term alone
  EXPECT_EQ(Ekf::process_noise(p, x, dt)(Ekf::kYaw, Ekf::kPy), 0.0);
}

TEST(Ekf, LateralCovarianceGrowsAtHover) {
  Ekf ekf({}, 0.0, {0, 0, 0});  // at rest, heading 0: y is cross-track
  const double start = ekf.covariance()(Ekf::kPy, Ekf::kPy);
  for (int k = 1; k <= 50; ++k) {
    ekf.predict(0.02 * k);
    ekf.miss(MissPolicy::predict);
  }
  EXPECT_GT(ekf.covariance()(Ekf::kPy, Ekf::kPy), start);
  // Over one long interval the gate widens sideways by the cross-track acceleration.
  const EkfParams p;
  EXPECT_GT(ekf.position_covariance(1.5)(1, 1) - ekf.covariance()(Ekf::kPy, Ekf::kPy),
            0.99 * p.sigma_cross_acc * p.sigma_cross_acc * std::pow(0.5, 4) / 4);
}

// Measurements of a target moving from `origin` along the direction `yaw` as s(t), every 20 ms,
// 3 cm noise.
template <class Path>
void feed_line(Ekf& ekf, const Eigen::Vector3d& origin, double yaw, Path s, double t0, double t1,
               std::mt19937& rng, double* max_error, std::vector<double>* speeds = nullptr) {
  std::normal_distribution<double> noise(0.0, 0.03);
  const Eigen::Vector3d dir(std::cos(yaw), std::sin(yaw), 0);
  for (double t = t0 + 0.02; t <= t1 + 1e-9; t += 0.02) {
    ekf.predict(t);
    const Eigen::Vector3d truth = origin + s(t) * dir;
    ekf.update(truth + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    if (t > t0 + 0.3) *max_error = std::max(*max_error, (ekf.position() - truth).norm());
    if (speeds) speeds->push_back(ekf.state()[Ekf::kV]);
  }
}

TEST(Ekf, AStraightReversalPassesThroughZeroSpeed) {
  // Back and forth along one line (2.5 m/s peak, reversals at 1.3 s and 3.9 s): the speed
  // changes sign and the heading stays on the line's first direction, never flipped by pi.
  const double yaw = 0.6;
  Ekf ekf({}, 0.0, Eigen::Vector3d(0, 0, 1));
  std::mt19937 rng(5);
  double max_error = 0;
  std::vector<double> speeds;
  feed_line(
      ekf, {0, 0, 1}, yaw, [](double t) { return 2.5 * std::sin(1.2 * t) / 1.2; }, 0.0, 5.0, rng,
      &max_error, &speeds);
  EXPECT_LT(max_error, 0.15);
  EXPECT_GT(*std::max_element(speeds.begin(), speeds.end()), 2.0);
  EXPECT_LT(*std::min_element(speeds.begin(), speeds.end()), -2.0);
  EXPECT_LT(std::abs(std::remainder(ekf.state()[Ekf::kYaw] - yaw, 2 * std::numbers::pi)), 0.2);
}

TEST(Ekf, LeavesAHoverSideways) {
  // Along x at 2 m/s, stop, hover, then away along y: at hover the heading (x) has no effect, so
  // the filter re-aligns it to the unpredicted displacement instead of losing the target.
  Ekf ekf({}, 0.0, Eigen::Vector3d(0, 0, 1));
  std::mt19937 rng(9);
  double max_error = 0;
  feed_line(
      ekf, {0, 0, 1}, 0.0, [](double t) { return t < 1 ? 2 * t : 2.0; }, 0.0, 3.0, rng, &max_error);
  feed_line(
      ekf, {2, 0, 1}, std::numbers::pi / 2, [](double t) { return 2 * (t - 3.0); }, 3.0, 5.0, rng,
      &max_error);
  // The re-alignment waits for a 3 sigma_z innovation: the error peaks there, inside R = 0.5 m.
  EXPECT_LT(max_error, 0.45);
  EXPECT_NEAR(std::abs(ekf.state()[Ekf::kV]), 2.0, 0.2);
  EXPECT_NEAR(std::abs(std::cos(ekf.state()[Ekf::kYaw])), 0.0, 0.1);
}

Eigen::Vector2d horizontal_velocity(const Ekf::State& x) {
  return x[Ekf::kV] * Eigen::Vector2d(std::cos(x[Ekf::kYaw]), std::sin(x[Ekf::kYaw]));
}

TEST(Ekf, TheVelocityCorrectionIsAVelocityChange) {
  Ekf::State prior;
  prior << 1, 2, 3, 0.3, 0.0, 0.2, 0.1;  // slowly along +x
  // A linear update that asks for 1.6 m/s more speed and -1.5 rad of heading: at 0.3 m/s the
  // heading term stands for 0.45 m/s across the heading, not for turning the new 1.9 m/s by
  // 1.5 rad (which would fly along -y at 1.9 m/s, a direction no measurement showed).
  Ekf::State linear = prior;
  linear[Ekf::kV] += 1.6;
  linear[Ekf::kYaw] -= 1.5;
  linear[Ekf::kPx] += 0.4;
  linear[Ekf::kYawRate] = -0.3;
  const Ekf::State out = Ekf::velocity_as_vector(prior, linear);
  EXPECT_LT((horizontal_velocity(out) - Eigen::Vector2d(1.9, -0.45)).norm(), 1e-12);
  EXPECT_GT(out[Ekf::kV], 0);
  for (const int i : {Ekf::kPx, Ekf::kPy, Ekf::kPz, Ekf::kYawRate, Ekf::kVz})
    EXPECT_EQ(out[i], linear[i]) << i;
  // The linear update turned the velocity by ~86 deg; the vector keeps it within 14 deg of +x.
  EXPECT_LT(horizontal_velocity(linear).x(), 0.2);

  // Small corrections are the linear update's to first order.
  Ekf::State small = prior;
  small[Ekf::kV] += 1e-4;
  small[Ekf::kYaw] += 1e-4;
  const Ekf::State close = Ekf::velocity_as_vector(prior, small);
  EXPECT_NEAR(close[Ekf::kV], small[Ekf::kV], 1e-7);
  EXPECT_NEAR(close[Ekf::kYaw], small[Ekf::kYaw], 1e-7);

  // Slowing through zero keeps the heading axis and signs the speed (a reversal, not a flip).
  Ekf::State reverse = prior;
  reverse[Ekf::kYaw] = 2.0;
  Ekf::State slower = reverse;
  slower[Ekf::kV] = -0.2;
  const Ekf::State back = Ekf::velocity_as_vector(reverse, slower);
  EXPECT_NEAR(back[Ekf::kV], -0.2, 1e-12);
  EXPECT_NEAR(back[Ekf::kYaw], 2.0, 1e-12);
}

TEST(Ekf, FollowsASlowTargetThatDashesSidewaysAt2Hz) {
  // N = 50 frames (2 Hz): creeping along +x at 0.3 m/s for 3 s, then away at 2 m/s in a
  // direction 100-135 deg off the heading. Each 0.5 s prediction must stay within R = 0.5 m of
  // the target's next position once the filter has seen the dash twice.
  for (const double turn : {1.75, 2.0, 2.35, -2.0}) {
    Ekf ekf({}, 0.0, Eigen::Vector3d(0, 0, 1));
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 0.03);
    const Eigen::Vector3d dash(std::cos(turn), std::sin(turn), 0);
    auto truth = [&](double t) {
      const Eigen::Vector3d creep(0.3 * std::min(t, 3.0), 0, 1);
      return t <= 3.0 ? creep : Eigen::Vector3d(creep + 2.0 * (t - 3.0) * dash);
    };
    double worst = 0;
    for (int k = 1; k <= 16; ++k) {
      const double t = 0.5 * k;
      const Eigen::Vector3d predicted = ekf.predict(t);
      if (t > 4.0) worst = std::max(worst, (predicted - truth(t)).norm());
      ekf.update(truth(t) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
    }
    EXPECT_LT(worst, 0.5) << "turn " << turn;
  }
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
    const double yaw = ekf.state()[Ekf::kYaw];
    EXPECT_LE(std::abs(yaw), std::numbers::pi);
    // ... and follows the heading (0.3 k + pi/2 going round, 6 rad in all: it wraps) once the
    // turn is learnt, rather than staying anywhere within (-pi, pi].
    const double heading = 0.3 * k + std::numbers::pi / 2;
    const double off = std::remainder(yaw - heading, 2 * std::numbers::pi);
    if (k >= 8) {
      EXPECT_LT(std::abs(off), 0.6) << k << ": yaw " << yaw;
    }
  }
}

}  // namespace
}  // namespace uavtrack
