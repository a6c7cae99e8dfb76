#include <gtest/gtest.h>

#include "lane.hpp"
#include "uavtrack/track/cv_naive.hpp"

namespace uavtrack {
namespace {

TEST(ConstantVelocity, EstimateIsTheMeasurement) {
  ConstantVelocityTracker cv(0.0, {0, 0, 0});
  EXPECT_EQ(cv.predict(0.1), Eigen::Vector3d(0, 0, 0));  // at rest before any measurement
  cv.update({1, 0.5, 0});
  EXPECT_EQ(cv.position(), Eigen::Vector3d(1, 0.5, 0));
  EXPECT_TRUE(cv.velocity().isApprox(Eigen::Vector3d(10, 5, 0)));  // from the start position
}

TEST(ConstantVelocity, ExtrapolatesTheLastMeasuredVelocity) {
  ConstantVelocityTracker cv(0.0, {0, 0, 0});
  cv.predict(0.1);
  cv.update({1, 0, 0});
  cv.predict(0.2);
  cv.update({2, 1, 0});  // velocity (10, 10, 0)
  EXPECT_TRUE(cv.predict(0.25).isApprox(Eigen::Vector3d(2.5, 1.5, 0)));
}

TEST(ConstantVelocity, MissesExtrapolateFromTheLastMeasurement) {
  ConstantVelocityTracker cv(0.0, {0, 0, 0});
  cv.predict(0.1);
  cv.update({1, 0, 0});                                             // velocity (10, 0, 0)
  EXPECT_TRUE(cv.predict(0.3).isApprox(Eigen::Vector3d(3, 0, 0)));  // no measurement
  EXPECT_TRUE(cv.position().isApprox(Eigen::Vector3d(3, 0, 0)));
  EXPECT_TRUE(cv.predict(0.4).isApprox(Eigen::Vector3d(4, 0, 0)));
  cv.update({4.2, 0, 0});  // velocity over the whole gap since the last measurement
  EXPECT_NEAR(cv.velocity().x(), 3.2 / 0.3, 1e-12);
}

TEST(ConstantVelocity, HoldKeepsTheCentre) {
  ConstantVelocityTracker cv(0.0, {0, 0, 0});
  cv.predict(0.1);
  cv.update({1, 0, 0});
  detail::MissHold hold(MissPolicy::hold);  // the loop's (lane.hpp)
  hold.before_predict(cv);
  cv.predict(0.2);
  hold.missed(cv);
  EXPECT_EQ(cv.position(), Eigen::Vector3d(1, 0, 0));
  // The next extrapolation starts from the held position.
  EXPECT_TRUE(cv.predict(0.3).isApprox(Eigen::Vector3d(2, 0, 0)));
}

}  // namespace
}  // namespace uavtrack
