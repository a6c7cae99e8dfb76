// Coverage while observable, on hand-made cases: the sensor at the world origin looking along x
// (identity extrinsic), the target flying along y across the field of view.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "uavtrack/eval/evaluation.hpp"

namespace uavtrack {
namespace {

// 100 Hz for 10 s: 10 m ahead, crossing from y = -20 to y = +20 at 4 m/s. The Horizon sees
// |azimuth| <= 40.85 deg: |y| <= 10 * tan(40.85 deg) = 8.64 m, i.e. t in [2.84, 7.16] s.
Trajectory crossing() {
  Trajectory gt;
  for (int i = 0; i <= 1000; ++i) gt.push_back(0.01 * i, {10, -20 + 0.04 * i, 0});
  return gt;
}

// An estimate at 10 Hz: the truth, or 2 m off where `off(t)` says so; none where `gap(t)`.
Trajectory estimate(
    const Trajectory& gt, const std::function<bool(double)>& off,
    const std::function<bool(double)>& gap = [](double) { return false; }) {
  Trajectory est;
  for (std::size_t i = 0; i < gt.size(); i += 10) {
    const double t = gt.stamps[i];
    if (gap(t)) continue;
    est.push_back(t, gt.positions[i] + Eigen::Vector3d(0, 0, off(t) ? 2.0 : 0.0));
  }
  return est;
}

TEST(InFieldOfView, FollowsTheHorizonsAngles) {
  const RecordingMeta meta;
  EXPECT_TRUE(in_field_of_view(meta, {10, 0, 0}));
  EXPECT_TRUE(in_field_of_view(meta, {10, 8.6, 2.2}));
  EXPECT_FALSE(in_field_of_view(meta, {10, 8.7, 0}));  // 41.0 deg
  EXPECT_FALSE(in_field_of_view(meta, {10, 0, 2.3}));  // 12.97 deg
  EXPECT_FALSE(in_field_of_view(meta, {-10, 0, 0}));   // behind
  RecordingMeta turned;                                // the sensor yawed 90 deg: looks along +y
  turned.sensor_to_world.topLeftCorner<3, 3>() =
      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(in_field_of_view(turned, {0, 10, 0}));
  EXPECT_FALSE(in_field_of_view(turned, {10, 0, 0}));
}

// A Mid-360: all round, its band -7 to +52 deg above the boresight plane, not +-29.5.
TEST(InFieldOfView, AnAllRoundSensorWithABandOffCentre) {
  RecordingMeta meta;
  meta.sensor.fov_horizontal_deg = 360;
  meta.sensor.fov_vertical_deg = 59;
  meta.sensor.elevation_range_deg = std::array<double, 2>{-7, 52};
  EXPECT_TRUE(in_field_of_view(meta, {-10, 0, 0}));    // behind: a spinning head sees it
  EXPECT_TRUE(in_field_of_view(meta, {0, -10, 1}));    // beside
  const double up = 10 * std::tan(50 * M_PI / 180), down = 10 * std::tan(6 * M_PI / 180);
  EXPECT_TRUE(in_field_of_view(meta, {10, 0, up}));     // 50 deg up: beyond +29.5
  EXPECT_TRUE(in_field_of_view(meta, {-10, 0, -down}));  // 6 deg down
  EXPECT_FALSE(in_field_of_view(meta, {10, 0, -10 * std::tan(8 * M_PI / 180)}));   // 8 down
  EXPECT_FALSE(in_field_of_view(meta, {10, 0, 10 * std::tan(53 * M_PI / 180)}));  // 53 up
  // Without the band the same height is centred: +-29.5 deg.
  meta.sensor.elevation_range_deg.reset();
  EXPECT_FALSE(in_field_of_view(meta, {10, 0, up}));
  EXPECT_TRUE(in_field_of_view(meta, {10, 0, -10 * std::tan(20 * M_PI / 180)}));
}

TEST(ObservableCoverage, CountsOnlyTheTimeInView) {
  const Trajectory gt = crossing();
  const RecordingMeta meta;
  // Wrong whenever the target is out of view: does not matter.
  const auto est = estimate(gt, [&](double t) { return t < 2.8 || t > 7.2; });
  const ObservableCoverage o = observable_coverage(est, gt, meta);
  EXPECT_DOUBLE_EQ(o.coverage, 1.0);
  EXPECT_NEAR(o.observable_s, 7.16 - 2.84, 0.02);
  EXPECT_EQ(o.reacquisitions, 0u);
}

TEST(ObservableCoverage, ALossInViewAndItsReacquisition) {
  const Trajectory gt = crossing();
  const RecordingMeta meta;
  // 2 m off during [4, 5) s in view: 1 s of the 4.32 s observable is not covered.
  const auto est = estimate(gt, [](double t) { return t >= 4 && t < 5; });
  const ObservableCoverage o = observable_coverage(est, gt, meta);
  EXPECT_NEAR(o.coverage, 1 - 1.0 / 4.32, 0.01);
  EXPECT_EQ(o.reacquisitions, 1u);
  EXPECT_NEAR(o.max_reacquire_s, 1.0, 0.02);
  EXPECT_DOUBLE_EQ(o.lost_output_s, 0.0);
  EXPECT_NEAR(o.false_track_s, 1.0, 0.02);  // the 2 m offset was output all along
}

TEST(ObservableCoverage, NoOutputWhileLostIsChargedAsUncovered) {
  const Trajectory gt = crossing();
  const RecordingMeta meta;
  // No estimate during [4, 5) s: the last one before the gap ages past max_age (0.6 s).
  const auto est = estimate(
      gt, [](double) { return false; }, [](double t) { return t >= 4 && t < 5; });
  const ObservableCoverage o = observable_coverage(est, gt, meta);
  // The estimate at 3.9 s is within D (0.5 m at 4 m/s) only until ~4.02 s, and fresh until 4.5.
  EXPECT_LT(o.coverage, 1 - 0.9 / 4.32);
  EXPECT_NEAR(o.lost_output_s, 1.1 - 0.6, 0.02);
  EXPECT_EQ(o.reacquisitions, 1u);
  // The stale estimate is output, off target, from ~4.02 s until it ages out at 4.5 s.
  EXPECT_NEAR(o.false_track_s, 0.5, 0.05);
}

TEST(TargetSightings, AHitBetweenTwoTimes) {
  const TargetSightings none;
  EXPECT_FALSE(none.hit_between(0, 100));
  // Spans in scan order; the second reaches past the third (offsets may exceed a period).
  const TargetSightings s({{1.00, 1.02}, {2.00, 2.50}, {2.10, 2.20}, {5.0, 5.0}});
  EXPECT_TRUE(s.hit_between(0.9, 1.0));    // touches the first's start
  EXPECT_TRUE(s.hit_between(1.01, 1.01));  // inside it
  EXPECT_FALSE(s.hit_between(1.03, 1.99));
  EXPECT_TRUE(s.hit_between(2.40, 2.45));  // inside the second, after the third began and ended
  EXPECT_TRUE(s.hit_between(4.9, 5.0));
  EXPECT_FALSE(s.hit_between(5.01, 9.0));
  EXPECT_FALSE(s.hit_between(0.0, 0.99));
}

TEST(ObservableCoverage, WithSightingsOnlyTheTimeJustAfterAHitCounts) {
  const Trajectory gt = crossing();  // in view for t in [2.84, 7.16] s
  const RecordingMeta meta;
  // Rays hit the target only during [4, 5] s (a 1 ms burst 3 ms into every 10 ms): observable
  // at the 110 samples from 4.01 s to 5.10 s (a hit in the last 100 ms), 1.1 s. The estimate is
  // wrong during [3, 3.5) s (in view, but not seen: not charged) and during [4.5, 4.6) s (seen:
  // charged).
  std::vector<std::pair<double, double>> spans;
  for (int k = 0; k <= 100; ++k) spans.emplace_back(4.003 + 0.01 * k, 4.004 + 0.01 * k);
  const TargetSightings sightings(spans);
  const auto est =
      estimate(gt, [](double t) { return (t >= 3 && t < 3.5) || (t >= 4.5 && t < 4.6); });

  const ObservableCoverage fov = observable_coverage(est, gt, meta);
  EXPECT_EQ(fov.observability, Observability::field_of_view);
  EXPECT_NEAR(fov.observable_s, 4.32, 0.02);
  EXPECT_NEAR(fov.coverage, 1 - 0.6 / 4.32, 0.01);

  const ObservableCoverage seen = observable_coverage(est, gt, meta, {}, &sightings);
  EXPECT_EQ(seen.observability, Observability::field_of_view_and_hits);
  EXPECT_NEAR(seen.observable_s, 1.1, 0.001);
  EXPECT_NEAR(seen.coverage, 1 - 0.1 / 1.1, 0.001);
  EXPECT_EQ(seen.reacquisitions, 0u);  // 0.1 s uncovered is shorter than a loss (0.5 s)
  // What is counted regardless of observability does not change.
  EXPECT_DOUBLE_EQ(seen.false_track_s, fov.false_track_s);
  EXPECT_DOUBLE_EQ(seen.lost_output_s, fov.lost_output_s);

  // Hits outside the field of view do not make the target observable.
  const TargetSightings everywhere({{0.0, 10.0}});
  EXPECT_DOUBLE_EQ(observable_coverage(est, gt, meta, {}, &everywhere).observable_s,
                   fov.observable_s);
  // The window decides: each sample comes 6-7 ms after the last burst.
  QualityOptions window;
  window.hit_window_s = 0.005;
  EXPECT_DOUBLE_EQ(observable_coverage(est, gt, meta, window, &sightings).observable_s, 0.0);
  window.hit_window_s = 0.007;  // 4.01 to 5.01 s: 101 samples
  EXPECT_NEAR(observable_coverage(est, gt, meta, window, &sightings).observable_s, 1.01, 0.001);
}

TEST(ObservableCoverage, ObservabilityIsNamedInTheJson) {
  ObservableCoverage o;
  const auto json = [&] { return results::write(o, results::Form::summary); };
  EXPECT_EQ(json().at("observability"), "fov");
  o.observability = Observability::field_of_view_and_hits;
  EXPECT_EQ(json().at("observability"), "fov+hits");
}

// The target hovering 10 m ahead (always in view), ground truth at the given stamps.
Trajectory hover_at(const std::vector<double>& stamps) {
  Trajectory gt;
  for (const double t : stamps) gt.push_back(t, {10, 0, 0});
  return gt;
}

// The estimate exactly on the truth at every ground-truth stamp from `from_s` on.
Trajectory exact_from(const Trajectory& gt, double from_s) {
  Trajectory est;
  for (std::size_t i = 0; i < gt.size(); ++i)
    if (gt.stamps[i] >= from_s) est.push_back(gt.stamps[i], gt.positions[i]);
  return est;
}

std::vector<double> stamps_from(int first, int last) {  // first..last centiseconds, 100 Hz
  std::vector<double> out;
  for (int i = first; i <= last; ++i) out.push_back(0.01 * i);
  return out;
}

TEST(ObservableCoverage, APoseBeforeAGapStandsForATenthOfASecondAtMost) {
  // Poses at 0, 0.01, 0.02 s, a motion-capture gap, then 2.00 ... 2.10 s: the pose at 0.02 s
  // stands for 0.1 s, not for the 1.98 s to the next; the last pose for nothing.
  std::vector<double> stamps = {0.0, 0.01, 0.02};
  for (const double t : stamps_from(200, 210)) stamps.push_back(t);
  const Trajectory gt = hover_at(stamps);
  const ObservableCoverage o = observable_coverage(exact_from(gt, 0.0), gt, RecordingMeta{});
  EXPECT_NEAR(o.observable_s, 0.01 + 0.01 + 0.1 + 10 * 0.01, 1e-9);
  EXPECT_DOUBLE_EQ(o.coverage, 1.0);
}

TEST(ObservableCoverage, CountsFromThePoseAtTheFirstEstimate) {
  // Truth over 0 ... 2 s, estimates from 1 s on: the first second is no one's to cover, and the
  // pose at exactly 1 s (the first estimate's time) is counted.
  const Trajectory gt = hover_at(stamps_from(0, 200));
  const ObservableCoverage o = observable_coverage(exact_from(gt, 1.0), gt, RecordingMeta{});
  EXPECT_NEAR(o.observable_s, 1.0, 1e-9);  // poses 1.00 ... 1.99, 0.01 s each
  EXPECT_DOUBLE_EQ(o.coverage, 1.0);
  EXPECT_DOUBLE_EQ(o.lost_output_s, 0.0);
}

TEST(ObservableCoverage, AnEstimateAtAPosesTimeIsTheOneThatPoseSees) {
  // With max_age 5 ms only the estimate at a pose's own time is fresh for it (the one before is
  // 10 ms old): coverage is 1 exactly when an estimate at t counts for the pose at t.
  const Trajectory gt = hover_at(stamps_from(0, 100));
  QualityOptions q;
  q.max_age_s = 0.005;
  const ObservableCoverage o = observable_coverage(exact_from(gt, 0.0), gt, RecordingMeta{}, q);
  EXPECT_DOUBLE_EQ(o.coverage, 1.0);
  EXPECT_DOUBLE_EQ(o.lost_output_s, 0.0);
}

}  // namespace
}  // namespace uavtrack
