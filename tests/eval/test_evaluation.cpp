#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <limits>

#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

const RecordingMeta identity;  // sensor frame = world frame

// Ground truth at 100 Hz from t = 0 to 10 s along x; frames at 10 Hz.
Trajectory ground_truth() {
  Trajectory gt;
  for (int i = 0; i <= 1000; ++i) gt.push_back(0.01 * i, {0.01 * i, 0, 0});
  return gt;
}

FrameResults frames_with_error(const std::function<double(double)>& error) {
  FrameResults frames;
  for (int k = 0; k < 100; ++k) {
    FrameResult f;
    f.stamp_s = 0.1 * k + 0.05;
    f.estimate = {f.stamp_s, error(f.stamp_s), 0};
    f.detected = k % 4 != 0;
    f.points = f.detected ? 10 : 0;
    frames.push_back(f);
  }
  return frames;
}

TEST(TrackQuality, PerfectTrackCoversEverything) {
  const auto frames = frames_with_error([](double) { return 0.0; });
  const RecordingMeta meta;
  const auto q = track_quality(frames, estimate_in_world(frames, meta), ground_truth());
  // The held estimate lags the truth by at most 0.1 s * 1 m/s: within D.
  EXPECT_DOUBLE_EQ(q.coverage, 1.0);
  EXPECT_EQ(q.loss_events, 0u);
  EXPECT_EQ(q.time_to_first_loss_s, -1.0);
  EXPECT_DOUBLE_EQ(q.detection_rate, 0.75);
  EXPECT_DOUBLE_EQ(q.points_per_detection, 10.0);
}

TEST(TrackQuality, LossEventsNeedToLastLongerThanTheMinimum) {
  // 2 m off during [3, 4) s (a loss) and during [6, 6.3) s (too short to count).
  const auto frames = frames_with_error(
      [](double t) { return (t >= 3 && t < 4) || (t >= 6 && t < 6.3) ? 2.0 : 0.0; });
  const auto q = track_quality(frames, estimate_in_world(frames, identity), ground_truth());
  EXPECT_EQ(q.loss_events, 1u);
  // Evaluation starts at the first frame (0.05 s); the first bad frame is at 3.05 s.
  EXPECT_NEAR(q.time_to_first_loss_s, 3.05 - 0.05, 1e-9);
  // Off for 1.0 + 0.3 s of 9.96 s evaluated (0.05 to 10 s, the last sample standing for 10 ms).
  EXPECT_NEAR(q.coverage, 1.0 - 1.3 / 9.96, 1e-9);
}

TEST(TrackQuality, ALossRunningToTheEndCounts) {
  const auto frames = frames_with_error([](double t) { return t > 9 ? 2.0 : 0.0; });
  const auto q = track_quality(frames, estimate_in_world(frames, identity), ground_truth());
  EXPECT_EQ(q.loss_events, 1u);
}

TEST(TrackQuality, ANanEstimateIsALossNotAHang) {
  // Issue 25 #5: a NaN error was neither within nor beyond D, and the loss loop stood still.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto frames = frames_with_error([&](double t) { return t >= 3 && t < 4 ? nan : 0.0; });
  const auto q = track_quality(frames, estimate_in_world(frames, identity), ground_truth());
  EXPECT_EQ(q.loss_events, 1u);
  EXPECT_NEAR(q.time_to_first_loss_s, 3.05 - 0.05, 1e-9);
  EXPECT_NEAR(q.coverage, 1.0 - 1.0 / 9.96, 1e-9);
}

TEST(Evaluation, EstimatesGoThroughTheExtrinsic) {
  RecordingMeta meta;
  Eigen::Affine3d T =
      Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ());
  meta.sensor_to_world = T.matrix();
  FrameResult f;
  f.stamp_s = 1.5;
  f.estimate = {1, 0, 0};
  const Trajectory w = estimate_in_world({f}, meta);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w.stamps[0], 1.5);
  EXPECT_TRUE(w.positions[0].isApprox(Eigen::Vector3d(1, 3, 3), 1e-12));
}

TEST(Evaluation, RunEvaluationUsesTheWorldFrame) {
  RecordingMeta meta;
  meta.sensor_to_world.block<3, 1>(0, 3) = Eigen::Vector3d(0, 0, 1);
  // Sensor-frame estimates 1 m below the truth: exactly on it in the world frame.
  auto frames = frames_with_error([](double) { return 0.0; });
  for (FrameResult& f : frames) f.estimate.z() -= 1;
  ApeOptions options;
  options.t_max_diff = 0.006;  // frame stamps are 0.05 off the 10 ms grid: within 6 ms
  const RunEvaluation e = evaluate_run(frames, meta, ground_truth(), options);
  EXPECT_EQ(e.ape.matched, 100u);
  EXPECT_LT(e.ape.max, 1e-9);
  EXPECT_DOUBLE_EQ(e.quality.coverage, 1.0);
  const nlohmann::json j = to_json(e);
  EXPECT_EQ(j["ape"]["matched"], 100);
  EXPECT_TRUE(j["quality"].contains("coverage"));
  EXPECT_TRUE(j["latency"]["total_s"].contains("p99"));
}

TEST(Evaluation, NoGroundTruthIsAnError) {
  const auto frames = frames_with_error([](double) { return 0.0; });
  EXPECT_THROW(evaluate_run(frames, identity, Trajectory{}), std::invalid_argument);
  EXPECT_THROW(evaluate_run({}, identity, ground_truth()), std::invalid_argument);
}

TEST(Latency, PercentilesInterpolateLikeNumpy) {
  FrameResults frames(101);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    frames[i].search_s = static_cast<double>(100 - i);  // 0 .. 100, in any order
    frames[i].filter_s = 1;
  }
  const LatencyStats l = latency_stats(frames);
  EXPECT_DOUBLE_EQ(l.search.p50, 50);
  EXPECT_DOUBLE_EQ(l.search.p95, 95);
  EXPECT_DOUBLE_EQ(l.search.p99, 99);
  EXPECT_DOUBLE_EQ(l.search.max, 100);
  EXPECT_DOUBLE_EQ(l.total.p50, 51);
  EXPECT_DOUBLE_EQ(l.integrate.max, 0);
  FrameResults two(2);
  two[1].search_s = 1;
  EXPECT_DOUBLE_EQ(latency_stats(two).search.p95, 0.95);
}

TEST(PositionAt, InterpolatesInsideTheSpanOnly) {
  const Trajectory gt = ground_truth();
  EXPECT_NEAR(position_at(gt, 0.015)->x(), 0.015, 1e-12);
  EXPECT_NEAR(position_at(gt, 10.0)->x(), 10.0, 1e-12);
  EXPECT_FALSE(position_at(gt, -0.1));
  EXPECT_FALSE(position_at(gt, 10.01));
}

}  // namespace
}  // namespace uavtrack
