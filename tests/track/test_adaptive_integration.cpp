// Adaptive integration (adaptive_integration.hpp): the choice of N, the windows, and the tracker
// running on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "track/synthetic.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/track/adaptive_integration.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

constexpr double kPeriod = 0.01;

AdaptiveIntegration params() {
  AdaptiveIntegration p;
  p.min_scans = 2;
  p.max_scans = 20;
  p.max_distance_m = 25;
  p.max_smear_m = 0.3;
  p.min_points = 8;
  p.history_frames = 5;
  return p;
}

TEST(AdaptiveScans, NGrowsWithDistance) {
  const AdaptiveScans a(params(), kPeriod);
  EXPECT_EQ(a.choose(0, 0), 2);
  EXPECT_EQ(a.choose(12.5, 0), 11);  // 2 + 18 / 2
  EXPECT_EQ(a.choose(25, 0), 20);
  EXPECT_EQ(a.choose(80, 0), 20);  // bounded
  int last = 0;
  for (double d = 0; d <= 25; d += 1) {
    EXPECT_GE(a.choose(d, 0), last);
    last = a.choose(d, 0);
  }
}

TEST(AdaptiveScans, NShrinksWithSpeed) {
  const AdaptiveScans a(params(), kPeriod);
  EXPECT_EQ(a.choose(25, 1.0), 20);  // 0.3 m / (1 m/s x 10 ms) = 30 scans: the distance's 20
  EXPECT_EQ(a.choose(25, 2.0), 15);
  EXPECT_EQ(a.choose(25, 4.0), 8);  // 7.5
  EXPECT_EQ(a.choose(25, 100.0), 2);  // bounded
}

TEST(AdaptiveScans, FewPointsLengthenTheWindowUpToTheSpeedLimit) {
  AdaptiveScans a(params(), kPeriod);
  EXPECT_EQ(a.choose(2, 0), 3);  // 2 + 18 * 2 / 25 = 3.44
  for (int k = 0; k < 5; ++k) a.record(4, 2);  // half a point per scan: 16 scans for 8 points
  EXPECT_EQ(a.choose(2, 0), 16);
  EXPECT_EQ(a.choose(2, 3.0), 10);  // 0.3 / 0.03: the smear wins
  for (int k = 0; k < 5; ++k) a.record(4, 100);  // plenty: back to the distance's N
  EXPECT_EQ(a.choose(2, 0), 3);
  for (int k = 0; k < 5; ++k) a.record(4, 0);  // nothing found lately: the longest
  EXPECT_EQ(a.choose(2, 0), 20);
}

TEST(AdaptiveScans, ThePointsPerScanAreThoseOfTheLastHistoryFrames) {
  // history_frames 5, min_points 8, 2 m away (the distance alone: 3 scans). A frame without
  // points, then frames of one point per scan: while the empty one is among the last five the
  // rate is 16 / 20 = 0.8 a scan (10 scans for 8 points); the sixth frame evicts it (1 a scan:
  // 8 scans). A history one frame short or long gives 8 then 8, or 10 then 10.
  AdaptiveScans a(params(), kPeriod);
  a.record(4, 0);
  for (int k = 0; k < 4; ++k) a.record(4, 4);
  EXPECT_EQ(a.choose(2, 0), 10);
  a.record(4, 4);
  EXPECT_EQ(a.choose(2, 0), 8);
}

TEST(AdaptiveScans, WindowsTumbleAndGrowOverEmptyFrames) {
  const AdaptiveScans a(params(), kPeriod);
  const int n = a.choose(0, 0);  // 2
  ScanWindow w = a.next({}, true, 0, 0);
  EXPECT_EQ(w, (ScanWindow{0, 2}));
  w = a.next(w, true, 0, 0);
  EXPECT_EQ(w, (ScanWindow{2, 4}));
  // Empty frames: the same first scan, n more scans each, then the oldest dropped at max_scans.
  for (int k = 1; k <= 12; ++k) {
    w = a.next(w, false, 0, 0);
    EXPECT_EQ(w.end, 4u + static_cast<std::size_t>(k * n));
    EXPECT_EQ(w.size(), std::min<std::size_t>(2 + static_cast<std::size_t>(k * n), 20));
  }
  w = a.next(w, true, 0, 0);  // found: a fresh window after the grown one
  EXPECT_EQ(w, (ScanWindow{28, 30}));
  AdaptiveIntegration fixed = params();
  fixed.grow_on_miss = false;
  EXPECT_EQ(AdaptiveScans(fixed, kPeriod).next({2, 4}, false, 0, 0), (ScanWindow{4, 6}));
}

// A synthetic stream of a target on `path` (s seconds from the start -> centre).
struct Stream {
  explicit Stream(std::function<Eigen::Vector3d(double)> path, int scans = 400) {
    target.path = std::move(path);
    target.scans = scans;
    target.miss_every = 0;
    target.points_per_hit = 30;
    target.clutter_per_scan = 20;
    buffers = target.make();
    scans_ = test::views(buffers);
    start = {target.start_s(), target.centre(target.start_s())};
  }
  test::SyntheticTarget target;
  std::vector<ScanBuffer> buffers;
  std::vector<ScanView> scans_;
  TrackStart start;
};

// Frame k's N from the stamps: each frame ends about N scan periods after the previous one.
std::vector<int> frame_lengths(const FrameResults& frames) {
  std::vector<int> n;
  for (std::size_t k = 1; k < frames.size(); ++k)
    n.push_back(static_cast<int>(std::lround((frames[k].stamp_s - frames[k - 1].stamp_s) / kPeriod)));
  return n;
}

TrackerConfig adaptive_config(FilterKind filter) {
  TrackerConfig c;
  c.filter = filter;
  c.integration.adaptive = params();
  c.integration.adaptive->min_points = 0;  // distance and speed alone
  return c;
}

TEST(AdaptiveIntegration, TheTrackerLengthensFramesAsTheTargetRecedes) {
  // From 3 m to 23 m along x at 1 m/s (slow: the speed limit is 30 scans).
  const Stream s([](double t) { return Eigen::Vector3d(3 + t, 0.5, 0.2); }, 2000);
  for (FilterKind filter : {FilterKind::kf, FilterKind::cv}) {
    const auto frames = track(s.scans_, s.start, adaptive_config(filter));
    const std::vector<int> n = frame_lengths(frames);
    ASSERT_GT(n.size(), 20u);
    EXPECT_LE(n.front(), 5) << to_string(filter);
    EXPECT_GE(n.back(), 17) << to_string(filter);
    for (std::size_t k = 1; k < n.size(); ++k) EXPECT_GE(n[k] + 2, n[k - 1]);  // +-1: stamps
    for (const FrameResult& f : frames) EXPECT_LT((f.estimate - s.target.centre(f.stamp_s)).norm(), 0.5);
  }
}

TEST(AdaptiveIntegration, TheTrackerShortensFramesWhenTheTargetIsFast) {
  // 20 m away, 0.5 m/s and 4 m/s across the line of sight.
  const Stream slow([](double t) { return Eigen::Vector3d(20, -1 + 0.5 * t, 0); });
  const Stream fast([](double t) { return Eigen::Vector3d(20, -4 + 4.0 * t, 0); }, 200);
  const auto slow_frames = track(slow.scans_, slow.start, adaptive_config(FilterKind::kf));
  const auto fast_frames = track(fast.scans_, fast.start, adaptive_config(FilterKind::kf));
  const std::vector<int> a = frame_lengths(slow_frames), b = frame_lengths(fast_frames);
  ASSERT_GT(b.size(), 10u);
  EXPECT_GE(a.back(), 16);  // 2 + 18 * 0.8
  EXPECT_LE(b.back(), 9);   // 0.3 m / (4 m/s x 10 ms) = 7.5, once the KF knows the speed
}

TEST(AdaptiveIntegration, RunsAloneAndTumblingOnly) {
  const Stream s([](double t) { return Eigen::Vector3d(5 + t, 0, 0); }, 50);
  TrackerConfig adaptive = adaptive_config(FilterKind::kf), fixed;
  const std::vector<TrackerConfig> two{adaptive, adaptive};
  EXPECT_THROW(track_group(s.scans_, s.start, two), UsageError);
  const std::vector<TrackerConfig> mixed{fixed, adaptive};
  EXPECT_THROW(track_group(s.scans_, s.start, mixed), UsageError);
  adaptive.integration.sliding = true;
  EXPECT_THROW(track(s.scans_, s.start, adaptive), UsageError);
  adaptive.integration.sliding = false;
  adaptive.integration.adaptive->min_scans = 30;
  EXPECT_THROW(track(s.scans_, s.start, adaptive), UsageError);  // min above max
}

TEST(AdaptiveIntegration, TheRobustLaneRunsOnAdaptiveFrames) {
  const Stream s([](double t) { return Eigen::Vector3d(4 + 3 * t, 1, 0.5); }, 300);
  TrackerConfig c = adaptive_config(FilterKind::kf);
  c.gate.adaptive = true;
  c.measurement.point_time = true;
  c.measurement.mode_seeking = true;
  c.loss.enabled = true;
  const auto frames = track(s.scans_, s.start, c);
  const std::vector<int> n = frame_lengths(frames);
  ASSERT_GT(n.size(), 20u);
  EXPECT_GT(*std::max_element(n.begin(), n.end()), *std::min_element(n.begin(), n.end()));
  for (const FrameResult& f : frames) {
    EXPECT_TRUE(f.tracked);
    EXPECT_LT((f.estimate - s.target.centre(f.stamp_s)).norm(), 0.5);
  }
}

}  // namespace
}  // namespace uavtrack
