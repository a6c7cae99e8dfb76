// The robust lane's measurement from the points its gate found (target_points.hpp), on
// hand-made points: the mean, mode seeking, de-skew, the surface offset and the slices.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>
#include <vector>

#include "target_points.hpp"
#include "track/synthetic.hpp"

namespace uavtrack::detail {
namespace {

// `n` points within 0.05 m of `centre`, taken in scan `scan` at times t0, t0 + 1 ms, ...
std::vector<TimedPoint> cluster(const Eigen::Vector3d& centre, int n, double t0,
                                std::size_t scan = 0) {
  std::vector<TimedPoint> out;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d jitter(0.05 * ((i % 3) - 1), 0.03 * ((i % 2) * 2 - 1), 0.01 * (i % 4));
    out.push_back({centre + jitter, t0 + 1e-3 * i, scan});
  }
  return out;
}

std::vector<TimedPoint> joined(std::vector<TimedPoint> a, const std::vector<TimedPoint>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

bool same_points(const std::vector<TimedPoint>& a, const std::vector<TimedPoint>& b) {
  auto key = [](const TimedPoint& q) { return q.t; };  // the times tell the hand-made points apart
  std::vector<double> ka, kb;
  std::transform(a.begin(), a.end(), std::back_inserter(ka), key);
  std::transform(b.begin(), b.end(), std::back_inserter(kb), key);
  std::sort(ka.begin(), ka.end());
  std::sort(kb.begin(), kb.end());
  return ka == kb;
}

TEST(TargetPoints, SummariseIsTheMeanPositionAndTime) {
  const std::vector<TimedPoint> points{{{1, 2, 3}, 0.1}, {{3, 2, 1}, 0.2}, {{2, 5, 2}, 0.6}};
  const Found f = summarise(points);
  EXPECT_EQ(f.points, 3u);
  EXPECT_TRUE(f.position.isApprox(Eigen::Vector3d(2, 3, 2)));
  EXPECT_NEAR(f.time_s, 0.3, 1e-12);
  const Found none = summarise({});
  EXPECT_EQ(none.points, 0u);
  EXPECT_EQ(none.position, Eigen::Vector3d::Zero());
  EXPECT_EQ(none.time_s, 0.0);
}

TEST(TargetPoints, ModeSeekingKeepsTheClusterItStartsNear) {
  const auto near = cluster({5, 0, 1}, 5, 1.0);
  const auto far = cluster({7, 0, 1}, 8, 2.0);  // the larger one, 2 m off
  const auto all = joined(near, far);
  EXPECT_TRUE(same_points(densest_target(all, {5.1, 0, 1}, 0.25), near));
  EXPECT_TRUE(same_points(densest_target(all, {6.9, 0.1, 1}, 0.25), far));
  // Nothing within the target's size of the start: from the nearest point's cluster.
  EXPECT_TRUE(same_points(densest_target(all, {5.0, 0, 2.0}, 0.25), near));
  EXPECT_TRUE(densest_target({}, {5, 0, 1}, 0.25).empty());
}

TEST(TargetPoints, ModeSeekingDropsAStrayTheFirstBallHeld) {
  // The ball of 0.35 m around the start holds the stray at 5.5 and the cluster; its mean is
  // drawn to the cluster, whose ball no longer holds the stray.
  const auto target = cluster({5, 0, 1}, 6, 1.0);
  const auto all = joined(target, {{{5.5, 0, 1}, 9.0}});
  EXPECT_TRUE(same_points(densest_target(all, {5.3, 0, 1}, 0.25), target));
}

TEST(TargetPoints, DeskewMovesEachPointByTheVelocityToTheReferenceTime) {
  std::vector<TimedPoint> points{{{1, 0, 0}, 0.1}, {{1, 1, 0}, 0.3}, {{0, 0, 2}, 0.2}};
  deskew(points, {1, 2, 0}, 0.2);
  EXPECT_TRUE(points[0].p.isApprox(Eigen::Vector3d(1.1, 0.2, 0)));
  EXPECT_TRUE(points[1].p.isApprox(Eigen::Vector3d(0.9, 0.8, 0)));
  EXPECT_EQ(points[2].p, Eigen::Vector3d(0, 0, 2));
  for (const TimedPoint& q : points) EXPECT_EQ(q.t, 0.2);
}

TEST(TargetPoints, CentreBehindMovesAwayFromTheSensorByTheOffset) {
  const Eigen::Vector3d centroid(3, 4, 0);  // 5 m from the sensor
  const Eigen::Vector3d c = centre_behind(centroid, 0.5);
  EXPECT_NEAR(c.norm(), 5.5, 1e-12);
  EXPECT_TRUE(c.normalized().isApprox(centroid.normalized()));
  EXPECT_EQ(centre_behind(centroid, 0.0), centroid);
  EXPECT_EQ(centre_behind(Eigen::Vector3d::Zero(), 0.5), Eigen::Vector3d::Zero());
}

TEST(TargetPoints, SlicesAreRunsOfConsecutiveScans) {
  std::vector<TimedPoint> points;
  for (std::size_t scan = 10; scan-- > 0;) points.push_back({{0, 0, 0}, 0.01 * scan, scan});
  const auto parts = split_slices(points, 10, 2);
  ASSERT_EQ(parts.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    ASSERT_EQ(parts[k].size(), 5u);
    for (const TimedPoint& q : parts[k]) EXPECT_EQ(q.scan / 5, k);
  }
  EXPECT_EQ(split_slices({}, 10, 4).size(), 4u);
}

// The measurement of slice k (its points) and its time (its scans' span) must be of the same
// scans, also when the slices do not divide the window (N = 13 in 2, 17 in 3, ...).
TEST(TargetPoints, EachPointIsInTheSliceWhoseScansHoldIt) {
  for (const std::size_t scans : {10u, 13u, 17u, 23u, 50u}) {
    for (const std::size_t slices : {1u, 2u, 3u, 4u, 10u}) {
      if (slices > scans) continue;
      std::vector<TimedPoint> points;
      for (std::size_t scan = 0; scan < scans; ++scan) points.push_back({{0, 0, 0}, 0.0, scan});
      const auto parts = split_slices(points, scans, slices);
      std::size_t next = 0;  // the slices tile the window, in order
      for (std::size_t k = 0; k < slices; ++k) {
        const std::size_t first = slice_first_scan(scans, slices, k);
        const std::size_t end = slice_first_scan(scans, slices, k + 1);
        EXPECT_EQ(first, next) << scans << " in " << slices;
        ASSERT_EQ(parts[k].size(), end - first) << scans << " in " << slices << ", slice " << k;
        for (const TimedPoint& q : parts[k]) {
          EXPECT_GE(q.scan, first);
          EXPECT_LT(q.scan, end);
        }
        next = end;
      }
      EXPECT_EQ(next, scans);
    }
  }
}

TEST(TargetPoints, ASlicesMiddleIsBetweenItsFirstStartAndItsLastEnd) {
  std::vector<ScanBuffer> buffers(4);
  for (std::size_t k = 0; k < buffers.size(); ++k) {
    buffers[k].start_ns = 1'000'000'000 + static_cast<std::int64_t>(k) * 10'000'000;
    test::SyntheticTarget::push(buffers[k], {5, 0, 1}, 9'000'000);  // each scan ends 9 ms in
  }
  const auto window = test::views(buffers);
  EXPECT_NEAR(slice_middle_s(window, 2, 0), (1.000 + 1.019) / 2, 1e-9);
  EXPECT_NEAR(slice_middle_s(window, 2, 1), (1.020 + 1.039) / 2, 1e-9);
  EXPECT_NEAR(slice_middle_s(window, 1, 0), (1.000 + 1.039) / 2, 1e-9);
}

}  // namespace
}  // namespace uavtrack::detail
