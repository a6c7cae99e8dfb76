// cv-ekf is the EKF's machinery with the KF's model: with a linear model the two are one filter.
#include <gtest/gtest.h>

#include "track/synthetic.hpp"
#include "uavtrack/track/cv_ekf.hpp"
#include "uavtrack/track/kf.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

TEST(CvEkf, MotionJacobianIsTheKalmanTransition) {
  CvExtendedKalmanFilter::State x;
  x << 1, 2, 3, -0.5, 0.25, 4;
  const double dt = 0.037;
  EXPECT_LT((CvExtendedKalmanFilter::motion(x, dt) - KalmanFilter::transition(dt) * x).norm(),
            1e-15);
  EXPECT_EQ(CvExtendedKalmanFilter::jacobian(dt), KalmanFilter::transition(dt));
}

struct Windows {
  int scans;
  bool sliding;
  int slice_scans = 0;  // > 0: sliced windows (measurement.slice_scans, the robust lane)
};

class CvEkfEqualsKf : public testing::TestWithParam<Windows> {};

TEST_P(CvEkfEqualsKf, OnEveryFrame) {
  const test::SyntheticTarget target;
  const auto buffers = target.make();
  const auto scans = test::views(buffers);
  const TrackStart start{target.start_s(), target.centre(target.start_s())};
  TrackerConfig kf;
  kf.integration = {GetParam().scans, GetParam().sliding};
  if (GetParam().slice_scans > 0) {  // each slice's step scales the motion noise
    kf.measurement.point_time = true;
    kf.measurement.slice_scans = GetParam().slice_scans;
  }
  TrackerConfig cv_ekf = kf;
  cv_ekf.filter = FilterKind::cv_ekf;
  const auto a = track(scans, start, kf);
  const auto b = track(scans, start, cv_ekf);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 3u);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_LT((a[k].estimate - b[k].estimate).norm(), 1e-9) << k;
    EXPECT_LT((a[k].search_centre - b[k].search_centre).norm(), 1e-9) << k;
    EXPECT_EQ(a[k].points, b[k].points) << k;
  }
}

INSTANTIATE_TEST_SUITE_P(Windows, CvEkfEqualsKf,
                         testing::Values(Windows{2, false}, Windows{10, false},
                                         Windows{5, true}, Windows{20, false, 5}));

TEST(CvEkf, IsNamedCvEkf) {
  EXPECT_EQ(parse_filter("cv-ekf"), FilterKind::cv_ekf);
  EXPECT_EQ(to_string(FilterKind::cv_ekf), "cv-ekf");
}

}  // namespace
}  // namespace uavtrack
