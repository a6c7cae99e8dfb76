// Small hand-made cases of evo's rules: which side is iterated, argmin ties, the tolerance,
// alignment variants and the statistics.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "uavtrack/eval/ape.hpp"

namespace uavtrack {
namespace {

Trajectory line(std::vector<double> stamps, double speed = 1.0) {
  Trajectory t;
  for (const double s : stamps) t.push_back(s, {speed * s, 0, 0});
  return t;
}

TEST(Associate, IteratesTheEstimateWhenNotLonger) {
  // Equal lengths: evo iterates the second trajectory (the estimate).
  const Trajectory ref = line({0.0, 0.1, 0.2});
  const Trajectory est = line({0.004, 0.104, 0.5});
  const Association a = associate(ref, est, 0.01);
  EXPECT_EQ(a.est_index, (ScratchVector<std::size_t>{0, 1}));
  EXPECT_EQ(a.ref_index, (ScratchVector<std::size_t>{0, 1}));
}

TEST(Associate, IteratesTheReferenceWhenTheEstimateIsLonger) {
  // Two reference poses near the same estimate pose both take it: the longer side may repeat.
  const Trajectory ref = line({0.0, 0.003});
  const Trajectory est = line({0.001, 0.1, 0.2});
  const Association a = associate(ref, est, 0.01);
  EXPECT_EQ(a.ref_index, (ScratchVector<std::size_t>{0, 1}));
  EXPECT_EQ(a.est_index, (ScratchVector<std::size_t>{0, 0}));
}

TEST(Associate, TiesGoToTheEarlierStamp) {
  // 0.25 is exactly between 0.0 and 0.5 (all exact in binary): np.argmin takes the first.
  const Trajectory ref = line({0.0, 0.5, 1.0});
  const Trajectory est = line({0.25, 0.75});
  const Association a = associate(ref, est, 0.25);
  EXPECT_EQ(a.ref_index, (ScratchVector<std::size_t>{0, 1}));
  EXPECT_EQ(a.est_index, (ScratchVector<std::size_t>{0, 1}));
}

TEST(Associate, ToleranceIsInclusive) {
  const Trajectory ref = line({0.0, 1.0});
  const Trajectory est = line({0.25, 2.0});
  EXPECT_EQ(associate(ref, est, 0.25).ref_index.size(), 1u);
  EXPECT_EQ(associate(ref, est, 0.2499).ref_index.size(), 0u);
}

TEST(Ape, StatisticsAreEvosNumpyStatistics) {
  Trajectory ref, est;
  const std::vector<double> offsets{0.1, 0.4, 0.2, 0.3};  // errors along y
  for (std::size_t i = 0; i < offsets.size(); ++i) {
    ref.push_back(static_cast<double>(i), {static_cast<double>(i), 0, 0});
    est.push_back(static_cast<double>(i), {static_cast<double>(i), offsets[i], 0});
  }
  const ApeStats s = ape(ref, est);
  EXPECT_EQ(s.matched, 4u);
  EXPECT_EQ(s.errors.size(), 4u);
  EXPECT_NEAR(s.errors[1], 0.4, 1e-15);  // association order
  EXPECT_NEAR(s.mean, 0.25, 1e-15);
  EXPECT_NEAR(s.median, 0.25, 1e-15);  // mean of the two middle values
  EXPECT_NEAR(s.sse, 0.30, 1e-15);
  EXPECT_NEAR(s.rmse, std::sqrt(0.30 / 4), 1e-15);
  EXPECT_NEAR(s.std, std::sqrt(0.05 / 4), 1e-15);  // population
  EXPECT_NEAR(s.min, 0.1, 1e-15);
  EXPECT_NEAR(s.max, 0.4, 1e-15);
}

TEST(Ape, OddCountMedianIsTheMiddle) {
  Trajectory ref, est;
  for (int i = 0; i < 3; ++i) {
    ref.push_back(i, {0, 0, 0});
    est.push_back(i, {0, 0, i == 0 ? 5.0 : 1.0 + i});
  }
  EXPECT_NEAR(ape(ref, est).median, 3.0, 1e-15);
}

Trajectory helix(double scale, const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  Trajectory out;
  for (int i = 0; i < 50; ++i) {
    const double s = 0.1 * i;
    const Eigen::Vector3d p(std::cos(s), std::sin(s), 0.2 * s);
    out.push_back(s, scale * (R * p) + t);
  }
  return out;
}

TEST(Ape, AlignmentRecoversAKnownSimilarity) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  const Eigen::Vector3d t(1, -2, 0.5);
  const Trajectory ref = helix(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const Trajectory moved = helix(1.0, R, t);
  const Trajectory scaled = helix(2.5, R, t);

  EXPECT_GT(ape(ref, moved).rmse, 1.0);
  ApeOptions se3;
  se3.align = true;
  const ApeStats a = ape(ref, moved, se3);
  EXPECT_LT(a.max, 1e-12);
  EXPECT_TRUE(a.alignment.rotation.isApprox(R.transpose(), 1e-12));
  EXPECT_EQ(a.alignment.scale, 1.0);

  ApeOptions sim3 = se3;
  sim3.correct_scale = true;
  const ApeStats b = ape(ref, scaled, sim3);
  EXPECT_LT(b.max, 1e-12);
  EXPECT_NEAR(b.alignment.scale, 1 / 2.5, 1e-12);
  EXPECT_GT(ape(ref, scaled, se3).rmse, 0.1);  // SE(3) cannot undo the scale
}

TEST(Ape, ScaleOnlyScalesAboutTheOrigin) {
  const Trajectory ref = helix(1.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  const Trajectory scaled = helix(3.0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  ApeOptions only_scale;
  only_scale.correct_scale = true;
  const ApeStats s = ape(ref, scaled, only_scale);
  EXPECT_NEAR(s.alignment.scale, 1 / 3.0, 1e-12);
  EXPECT_LT(s.max, 1e-12);
  EXPECT_TRUE(s.alignment.rotation.isIdentity());
}

TEST(Ape, NothingAssociatedIsAnError) {
  EXPECT_THROW(ape(line({0.0, 1.0}), line({5.0, 6.0})), std::invalid_argument);
  EXPECT_THROW(ape(Trajectory{}, line({0.0})), std::invalid_argument);
}

TEST(Umeyama, DegenerateInputIsAnError) {
  const std::vector<Eigen::Vector3d> one{{1, 2, 3}};
  EXPECT_THROW(umeyama(one, one, false), std::invalid_argument);
  const std::vector<Eigen::Vector3d> a{{0, 0, 0}, {1, 0, 0}}, b{{0, 0, 0}};
  EXPECT_THROW(umeyama(a, b, false), std::invalid_argument);
}

}  // namespace
}  // namespace uavtrack
