// The IMM of two constant-velocity KFs: its mode probabilities follow the manoeuvres, and with two
// identical models it is the KF.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "lane.hpp"
#include "track/synthetic.hpp"
#include "uavtrack/track/imm.hpp"
#include "uavtrack/track/kf.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

using Imm = InteractingMultipleModel;

ImmParams same_as_kf(const KfParams& kf) {
  ImmParams p;
  p.sigma_a_calm = p.sigma_a_manoeuvre = kf.sigma_a;
  p.sigma_z = kf.sigma_z;
  p.initial_pos_sigma = kf.initial_pos_sigma;
  p.initial_vel_sigma = kf.initial_vel_sigma;
  return p;
}

TEST(Imm, TransitionIsAContinuousTimeChain) {
  const ImmParams p;
  EXPECT_EQ(Imm::transition(p, 0.0), Imm::Transition::Identity());
  for (const double dt : {0.01, 0.2, 3.0}) {
    const Imm::Transition T = Imm::transition(p, dt);
    EXPECT_NEAR(T.row(0).sum(), 1.0, 1e-15);
    EXPECT_NEAR(T.row(1).sum(), 1.0, 1e-15);
    EXPECT_GT(T(0, 1), 0.0);
    // Two frames of dt are one of 2 dt: the switching does not depend on the frame rate.
    EXPECT_LT((Imm::transition(p, dt) * Imm::transition(p, dt) - Imm::transition(p, 2 * dt))
                  .cwiseAbs()
                  .maxCoeff(),
              1e-14);
  }
  // Over a short frame: leaving calm at rate 1 / calm_mean_s.
  EXPECT_NEAR(Imm::transition(p, 1e-4)(0, 1), 1e-4 / p.calm_mean_s, 1e-8);
  // Long after: the stationary share of the manoeuvre mode, tau_m / (tau_c + tau_m).
  EXPECT_NEAR(Imm::transition(p, 100.0)(0, 1),
              p.manoeuvre_mean_s / (p.calm_mean_s + p.manoeuvre_mean_s), 1e-12);
}

TEST(Imm, WithTwoIdenticalModelsItIsTheKf) {
  const KfParams kf_params;
  KalmanFilter kf(kf_params, 0.0, {1, 2, 3});
  Imm imm(same_as_kf(kf_params), 0.0, {1, 2, 3});
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.1);
  double t = 0;
  for (int k = 1; k <= 200; ++k) {
    t += k % 7 == 0 ? 0.07 : 0.02;  // frames of uneven length
    const MissPolicy policy = k % 2 == 0 ? MissPolicy::hold : MissPolicy::predict;
    detail::MissHold kf_hold(policy), imm_hold(policy);  // the loop's (lane.hpp)
    kf_hold.before_predict(kf);
    imm_hold.before_predict(imm);
    EXPECT_LT((kf.predict(t) - imm.predict(t)).norm(), 1e-9) << k;
    if (k % 3 == 0) {
      kf_hold.missed(kf);
      imm_hold.missed(imm);
    } else {
      const Eigen::Vector3d z(1 + std::sin(0.1 * k) + noise(rng), 2 + 0.05 * k + noise(rng),
                              3 + noise(rng));
      kf.update(z);
      imm.update(z);
    }
    EXPECT_LT((kf.position() - imm.position()).norm(), 1e-9) << k;
    EXPECT_LT((kf.extrapolate(t + 0.3) - imm.extrapolate(t + 0.3)).norm(), 1e-9) << k;
    EXPECT_LT(
        (kf.position_covariance(t + 0.3) - imm.position_covariance(t + 0.3)).cwiseAbs().maxCoeff(),
        1e-9)
        << k;
  }
}

class ImmEqualsKfInTheLoop : public testing::TestWithParam<std::pair<int, bool>> {};

TEST_P(ImmEqualsKfInTheLoop, OnEveryFrame) {
  const test::SyntheticTarget target;
  const auto buffers = target.make();
  const auto scans = test::views(buffers);
  const TrackStart start{target.start_s(), target.centre(target.start_s())};
  TrackerConfig kf;
  kf.integration = {GetParam().first, GetParam().second};
  TrackerConfig imm = kf;
  imm.filter = FilterKind::imm;
  imm.filter_params.get<ImmParams>() = same_as_kf(kf.filter_params.get<KfParams>());
  const auto a = track(scans, start, kf);
  const auto b = track(scans, start, imm);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_LT((a[k].estimate - b[k].estimate).norm(), 1e-9) << k;
    EXPECT_EQ(a[k].points, b[k].points) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Windows, ImmEqualsKfInTheLoop,
                         testing::Values(std::pair{2, false}, std::pair{10, false},
                                         std::pair{5, true}));

// Hover, a hard sideways dash (+6 m/s^2 for 0.5 s, -6 m/s^2 for 0.5 s), hover again; a centroid
// with 5 cm noise every 20 ms. Returns the calm mode's probability per frame.
std::vector<double> calm_probability_through_a_dash(std::vector<double>* times = nullptr) {
  Imm imm({}, 0.0, {5, 0, 1});
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 0.05);
  auto dash = [](double t) {  // displacement along y
    const double s = t - 3.0, a = 6.0;
    if (s <= 0) return 0.0;
    if (s <= 0.5) return a * s * s / 2;
    if (s <= 1.0) return 0.75 + 3.0 * (s - 0.5) - a * (s - 0.5) * (s - 0.5) / 2;
    return 1.5;
  };
  std::vector<double> calm;
  for (int k = 1; k <= 350; ++k) {  // 7 s
    const double t = 0.02 * k;
    imm.predict(t);
    imm.update(Eigen::Vector3d(5 + noise(rng), dash(t) + noise(rng), 1 + noise(rng)));
    calm.push_back(imm.mode_probabilities()[Imm::kCalm]);
    if (times) times->push_back(t);
  }
  return calm;
}

TEST(Imm, ModeFollowsAManoeuvreAndReturnsAtHover) {
  std::vector<double> t;
  const std::vector<double> calm = calm_probability_through_a_dash(&t);
  double calm_before = 0, least_during = 1, calm_after = 0;
  for (std::size_t k = 0; k < calm.size(); ++k) {
    if (t[k] > 2.5 && t[k] <= 3.0) calm_before = std::max(calm_before, calm[k]);
    if (t[k] > 3.0 && t[k] <= 4.2) least_during = std::min(least_during, calm[k]);
    if (t[k] > 6.5) calm_after = std::max(calm_after, calm[k]);
  }
  EXPECT_GT(calm_before, 0.8);
  EXPECT_LT(least_during, 0.2);  // the manoeuvre model takes over during the dash
  EXPECT_GT(calm_after, 0.8);    // and hands back once the UAV hovers again
  for (const double p : calm) EXPECT_TRUE(p >= 0 && p <= 1) << p;
}

TEST(Imm, IsDeterministic) {
  EXPECT_EQ(calm_probability_through_a_dash(), calm_probability_through_a_dash());
  const test::SyntheticTarget target;
  const auto buffers = target.make();
  const auto scans = test::views(buffers);
  const TrackStart start{target.start_s(), target.centre(target.start_s())};
  TrackerConfig c;
  c.filter = FilterKind::imm;
  const auto a = track(scans, start, c);
  const auto b = track(scans, start, c);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_EQ(a[k].estimate, b[k].estimate) << k;
}

TEST(Imm, PositionCovarianceIsTheMixtures) {
  Imm imm({}, 0.0, {0, 0, 0});
  for (int k = 1; k <= 30; ++k) {
    imm.predict(0.02 * k);
    imm.update({0.1 * k * k * 0.02, 0, 0});  // accelerating: the modes disagree
  }
  // At the state's own stamp nothing is predicted: the mixture of the models as they are.
  EXPECT_LT((imm.position_covariance(imm.stamp()) - imm.covariance().topLeftCorner<3, 3>())
                .cwiseAbs()
                .maxCoeff(),
            1e-15);
  // The spread of the models' means counts: the mixture is wider than the weighted covariances.
  const Imm::Probabilities mu = imm.mode_probabilities();
  const Eigen::Matrix3d weighted = mu[0] * imm.model(Imm::kCalm).P.topLeftCorner<3, 3>() +
                                   mu[1] * imm.model(Imm::kManoeuvre).P.topLeftCorner<3, 3>();
  EXPECT_GT(imm.covariance()(0, 0), weighted(0, 0));
  EXPECT_GT(imm.position_covariance(imm.stamp() + 0.5)(0, 0), imm.covariance()(0, 0));
}

TEST(Imm, MissHoldKeepsThePosition) {
  Imm imm({}, 0.0, {0, 0, 0});
  for (int k = 1; k <= 10; ++k) {
    imm.predict(0.1 * k);
    imm.update({0.2 * k, 0, 0});
  }
  const Eigen::Vector3d before = imm.position();
  const double var_before = imm.covariance()(0, 0);
  detail::MissHold hold(MissPolicy::hold);
  hold.before_predict(imm);
  imm.predict(1.1);
  hold.missed(imm);
  EXPECT_EQ(imm.position(), before);
  EXPECT_GT(imm.covariance()(0, 0), var_before);
  EXPECT_THROW(imm.predict(1.0), std::logic_error);
}

TEST(Imm, IsNamedImm) {
  EXPECT_EQ(parse_filter("imm"), FilterKind::imm);
  EXPECT_EQ(to_string(FilterKind::imm), "imm");
  TrackerConfig c;
  c.filter = FilterKind::imm;
  EXPECT_NE(dynamic_cast<Imm*>(make_filter(c, 0.0, {0, 0, 0}).get()), nullptr);
}

}  // namespace
}  // namespace uavtrack
