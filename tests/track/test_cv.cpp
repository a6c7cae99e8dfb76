// The paper's CV (cv.hpp): baseline velocity, hold on a miss, widening radius, speed clamp.
#include <gtest/gtest.h>

#include <stdexcept>

#include "lane.hpp"
#include "uavtrack/track/cv.hpp"
#include "uavtrack/track/cv_naive.hpp"

namespace uavtrack {
namespace {

TEST(Cv, EstimateIsTheDetection) {
  DetectionTracker cv({}, 0.0, {0, 0, 0});
  EXPECT_EQ(cv.predict(0.1), Eigen::Vector3d(0, 0, 0));  // at rest before any detection
  cv.update({0.1, 0.05, 0});
  EXPECT_EQ(cv.position(), Eigen::Vector3d(0.1, 0.05, 0));
  EXPECT_TRUE(cv.velocity().isApprox(Eigen::Vector3d(1, 0.5, 0)));  // from the start
}

// Detections every 20 ms of a target at 2 m/s along x with +-5 cm of centroid noise: the
// difference of the last two is off by 5 m/s, a fit over the 0.2 s baseline by a fraction.
TEST(Cv, VelocityComesFromABaselineOfDetections) {
  DetectionTracker cv({}, 0.0, {0, 0, 0});
  ConstantVelocityTracker naive(0.0, {0, 0, 0});
  for (int k = 1; k <= 30; ++k) {
    const double t = 0.02 * k;
    const Eigen::Vector3d z(2.0 * t + (k % 2 == 0 ? 0.05 : -0.05), 0, 0);
    cv.predict(t);
    cv.update(z);
    naive.predict(t);
    naive.update(z);
  }
  EXPECT_NEAR(naive.velocity().x(), 7.0, 1e-9);  // (2 * 0.02 + 0.1) / 0.02
  EXPECT_NEAR(cv.velocity().x(), 2.0, 0.2);
  EXPECT_NEAR(cv.velocity().norm(), 2.0, 0.2);
}

TEST(Cv, ExactMotionGivesTheExactVelocityOverAnyBaseline) {
  CvParams p;
  p.velocity_baseline_s = 0.25;
  DetectionTracker cv(p, 0.0, {1, 2, 3});
  for (int k = 1; k <= 20; ++k) {
    const double t = 0.05 * k;
    cv.predict(t);
    cv.update(Eigen::Vector3d(1, 2, 3) + t * Eigen::Vector3d(1.5, -0.5, 0.25));
  }
  EXPECT_TRUE(cv.velocity().isApprox(Eigen::Vector3d(1.5, -0.5, 0.25), 1e-9));
  EXPECT_TRUE(cv.predict(1.2).isApprox(Eigen::Vector3d(1, 2, 3) + 1.2 * cv.velocity(), 1e-12));
}

TEST(Cv, AnEmptyFrameHoldsTheLastDetection) {
  DetectionTracker cv({}, 0.0, {0, 0, 0});
  cv.predict(0.2);
  cv.update({0.4, 0, 0});  // 2 m/s
  for (MissPolicy policy : {MissPolicy::predict, MissPolicy::hold}) {
    detail::MissHold hold(policy);  // the loop's (lane.hpp)
    hold.before_predict(cv);
    cv.predict(0.3 + (policy == MissPolicy::hold ? 0.1 : 0));
    hold.missed(cv);
    EXPECT_EQ(cv.position(), Eigen::Vector3d(0.4, 0, 0));  // whatever the policy
  }
  // The search centre still follows the motion from the detection.
  EXPECT_TRUE(cv.predict(0.5).isApprox(Eigen::Vector3d(1.0, 0, 0)));
  EXPECT_EQ(cv.last_detection_s(), 0.2);
}

TEST(Cv, TheLoopWidensItsRadiusWithTheTimeSinceTheDetectionUpToTheCap) {
  TrackerConfig c;
  c.filter = FilterKind::cv;
  CvParams& p = c.filter_params.get<CvParams>();
  p.radius_growth_mps = 2.0;
  p.max_radius_m = 1.5;
  detail::SearchRadius radius(c);  // the loop's (lane.hpp), from cv's registry entry
  radius.updated(1.0);
  EXPECT_DOUBLE_EQ(radius.at(1.0, 0.5), 0.5);
  EXPECT_NEAR(radius.at(1.1, 0.5), 0.7, 1e-12);
  EXPECT_NEAR(radius.at(1.25, 0.5), 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(radius.at(3.0, 0.5), 1.5);  // capped
  EXPECT_DOUBLE_EQ(radius.at(3.0, 2.0), 2.0);  // never below the configured radius
  radius.updated(3.0);                         // a detection resets it
  EXPECT_DOUBLE_EQ(radius.at(3.0, 0.5), 0.5);
  c.filter = FilterKind::kf;  // a filter whose entry does not widen: the radius as given
  EXPECT_DOUBLE_EQ(detail::SearchRadius(c).at(3.0, 0.5), 0.5);
}

TEST(Cv, SpeedIsClampedToThePhysicalLimit) {
  CvParams p;
  p.max_speed_mps = 6.0;
  DetectionTracker cv(p, 0.0, {0, 0, 0});
  cv.predict(0.3);
  cv.update({3, 4, 0});  // 16.7 m/s: a jump to clutter, not a UAV
  EXPECT_NEAR(cv.velocity().norm(), 6.0, 1e-12);
  EXPECT_TRUE(cv.velocity().normalized().isApprox(Eigen::Vector3d(0.6, 0.8, 0)));
}

TEST(Cv, PredictMustNotGoBack) {
  DetectionTracker cv({}, 1.0, {0, 0, 0});
  EXPECT_THROW(cv.predict(0.5), std::logic_error);
}

}  // namespace
}  // namespace uavtrack
