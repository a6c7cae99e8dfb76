// The robust tracker's parts, each on a scene made to defeat the paper's loop.
#include <gtest/gtest.h>

#include <filesystem>

#include "track/floor_run.hpp"
#include "track/floor_scene.hpp"
#include "track/synthetic.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/track/profile.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

using test::FloorRun;
using test::FloorScene;

std::filesystem::path datasets() {
  return std::filesystem::path(UAVTRACK_SOURCE_DIR) / "datasets";
}

TrackerConfig profile(const std::string& name, int scans = 2) {
  TrackerConfig c = tracker_profile(name, datasets());
  c.integration.scans_per_frame = scans;
  return c;
}

TEST(RobustTracker, PaperLoopStaysOnTheFloorAtTakeOff) {
  // The scene is hard for the paper's loop: it is what the robust tracker is for.
  const FloorRun run{FloorScene{}};
  const auto frames = track(run.scans, run.start(), profile("paper"));
  EXPECT_GT(run.error(frames.back()), 1.0);
}

class RobustKeepsTheTargetAtTakeOff : public testing::TestWithParam<int> {};

TEST_P(RobustKeepsTheTargetAtTakeOff, EveryFrameNearTheTarget) {
  const FloorRun run{FloorScene{}};
  const auto frames = track(run.scans, run.start(), profile("robust", GetParam()));
  for (const FrameResult& f : frames) EXPECT_TRUE(f.tracked) << f.stamp_s;
  // The centroid of the facing half sits r/2 in front of the centre.
  EXPECT_LT(run.max_error_after(frames, 0), 0.3);
}

INSTANTIATE_TEST_SUITE_P(N, RobustKeepsTheTargetAtTakeOff, testing::Values(2, 5, 10));

TEST(RobustTracker, BackgroundAloneExcludesTheFloor) {
  const FloorRun run{FloorScene{}};
  TrackerConfig c = profile("paper");
  c.background.enabled = true;
  const auto frames = track(run.scans, run.start(), c);
  EXPECT_LT(run.max_error_after(frames, 0), 0.35);
}

TEST(RobustTracker, LostTrackOutputsNothingAndIsReacquired) {
  FloorScene s;
  s.hidden_from_s = 3.0;  // in flight: 1.5 s of climb behind it
  s.hidden_to_s = 4.5;
  // During the occlusion the target turns back, so a coasting prediction runs off.
  s.path = [](const FloorScene& scene, double t) {
    const double rest = scene.floor_z + 0.3;
    if (t < 1.5) return Eigen::Vector3d(8.0, 0.0, rest);
    const double u = std::min(t - 1.5, 2.0);
    const double back = std::max(0.0, t - 3.5);
    return Eigen::Vector3d(8.0, 0.8 * u - 1.6 * back, rest + std::min(t - 1.5, 1.0));
  };
  const FloorRun run{s};
  TrackerConfig c = profile("robust");
  ASSERT_EQ(c.loss.max_unseen_s, 1.0);
  // The profile's max_sigma_m (2.5 m) is passed about when max_unseen_s is: out of the way,
  // the loss is max_unseen_s's alone.
  c.loss.max_sigma_m = 100;
  const auto frames = track(run.scans, run.start(), c);
  double first_lost_s = -1, last_lost_s = -1, reacquired_s = -1;
  for (const FrameResult& f : frames) {
    const double t = f.stamp_s - s.start_s();
    if (!f.tracked && first_lost_s < 0) first_lost_s = t;
    if (!f.tracked) last_lost_s = t;
    if (t >= 4.5 && f.tracked && reacquired_s < 0 && run.error(f) < 0.3) reacquired_s = t;
  }
  // Lost at the first frame more than max_unseen_s after the last sight (just before 3.0 s; a
  // frame every 20 ms): a threshold 0.05 s off either way moves it out of this window.
  EXPECT_GT(first_lost_s, 3.0 + 1.0 - 0.03);
  EXPECT_LT(first_lost_s, 3.0 + 1.0 + 0.03);
  ASSERT_GE(reacquired_s, 0) << "never re-acquired";
  EXPECT_LT(reacquired_s - 4.5, 1.0);
  EXPECT_LT(last_lost_s, reacquired_s);
  EXPECT_LT(run.max_error_after(frames, reacquired_s), 0.3);
  // Every frame from the loss to the re-acquisition is lost: no estimate is output meanwhile.
  for (const FrameResult& f : frames) {
    const double t = f.stamp_s - s.start_s();
    EXPECT_EQ(f.tracked, t < first_lost_s || t > last_lost_s) << t;
  }
}

TEST(RobustTracker, AcquiresWithoutAStartPosition) {
  FloorScene s;
  s.path = [](const FloorScene& scene, double t) {  // flying from the start: never static
    return Eigen::Vector3d(7.0 + 0.4 * t, -1.0 + 0.5 * t, scene.floor_z + 1.5);
  };
  const FloorRun run{s};
  const TrackerConfig c = profile("robust");
  const auto frames = track(run.scans, run.start(false), c);
  double first_tracked = -1;
  for (const FrameResult& f : frames) {
    if (f.tracked) {
      first_tracked = f.stamp_s - s.start_s();
      break;
    }
  }
  ASSERT_GE(first_tracked, 0);
  // Not before the scene could be learned (persist_s, then 0.7 s of margin), and soon after.
  const double learning_s = c.background.persist_s + 0.7;
  EXPECT_GE(first_tracked, learning_s);
  EXPECT_LT(first_tracked, learning_s + 0.1);
  EXPECT_LT(run.max_error_after(frames, first_tracked), 0.3);
}

TEST(RobustTracker, NoStartPositionNeedsLossHandling) {
  const FloorRun run{FloorScene{}};
  EXPECT_THROW(track(run.scans, run.start(false), profile("paper")), UsageError);
}

TEST(RobustTracker, NeedsAnExactBackend) {
  const FloorRun run{FloorScene{}};
  TrackerConfig c = profile("robust");
  c.backend = "pcl-voxelgrid";
  EXPECT_THROW(track(run.scans, run.start(), c), UsageError);
}

TEST(RobustTracker, EachOptionOffIsThePaperLoop) {
  // The robust lane with every option off computes what the paper's lane computes.
  const test::SyntheticTarget target;
  const auto buffers = target.make();
  const auto scans = test::views(buffers);
  const TrackStart start{target.start_s(), target.centre(target.start_s())};
  TrackerConfig paper;
  TrackerConfig robust_off = paper;
  robust_off.gate.adaptive = true;  // a robust lane ...
  robust_off.gate.k_sigma = 1e-9;   // ... whose gate never leaves radius_m
  robust_off.gate.max_radius_m = paper.radius_m;
  const auto a = track(scans, start, paper);
  const auto b = track(scans, start, robust_off);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].detected, b[k].detected);
    EXPECT_EQ(a[k].points, b[k].points);
    EXPECT_LT((a[k].estimate - b[k].estimate).norm(), 1e-6) << k;
  }
}

TEST(RobustTracker, Deterministic) {
  const FloorRun run{FloorScene{}};
  const auto a = track(run.scans, run.start(), profile("robust", 5));
  const auto b = track(run.scans, run.start(), profile("robust", 5));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].estimate, b[k].estimate);
    EXPECT_EQ(a[k].tracked, b[k].tracked);
  }
}

TEST(TrackerProfiles, ShippedProfilesReadAndUnknownNamesAreRejected) {
  const auto names = list_tracker_profiles(datasets());
  EXPECT_NE(std::find(names.begin(), names.end(), "paper"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "robust"), names.end());
  for (const std::string& n : names) EXPECT_NO_THROW(tracker_profile(n, datasets())) << n;
  EXPECT_EQ(profile("paper").loop(), TrackerLoop::paper);
  EXPECT_EQ(profile("robust").loop(), TrackerLoop::robust);
  EXPECT_THROW(tracker_profile("no-such-profile", datasets()), UsageError);
}

}  // namespace
}  // namespace uavtrack

namespace uavtrack {
namespace {

TEST(RobustTracker, ABackgroundRecordingIsSceneFromTheFirstFrame) {
  // The same hall recorded empty (the target hidden all along), passed as the background: the
  // floor under the resting target is scene before anything could be learned, so the very first
  // frame measures the target alone. Without it (and without the support plane, which would
  // otherwise cover that floor) the first frame takes floor returns near the target too.
  FloorScene empty_hall;
  empty_hall.hidden_from_s = 0;
  empty_hall.hidden_to_s = 1e9;
  const FloorRun hall{FloorScene{}}, empty{empty_hall};
  TrackerConfig c = profile("robust");
  c.background.support_plane = false;
  TrackStart with = hall.start();
  with.background = empty.scans;
  const auto plain = track(hall.scans, hall.start(), c);
  const auto seeded = track(hall.scans, with, c);
  ASSERT_FALSE(plain.empty());
  ASSERT_EQ(plain.size(), seeded.size());
  EXPECT_LT(seeded.front().points, plain.front().points);
  EXPECT_LT(hall.max_error_after(seeded, 0.0), 0.4);
}

}  // namespace
}  // namespace uavtrack

namespace uavtrack {
namespace {

TEST(RobustTracker, ASmallTargetHiddenInItsFloorRestsAtItsStart) {
  // A Tello-sized target sits in the floor's noise band (its returns within the support plane's
  // thickness): nothing can be seen of it until it takes off. It is held at its known start,
  // not declared lost (which would stop the scene learning and send the detector to unlearned
  // floor), and followed once it climbs.
  FloorScene s;
  s.target_radius_m = 0.05;
  s.path = [](const FloorScene& scene, double t) {
    if (t < 2.5) return Eigen::Vector3d(8.0, 0.0, scene.floor_z);
    const double u = t - 2.5;  // climbs at 1 m/s to 1.2 m, drifting sideways
    return Eigen::Vector3d(8.0 + 0.2 * u, 0.4 * u, scene.floor_z + std::min(u, 1.2));
  };
  const FloorRun run{s};
  const auto frames = track(run.scans, run.start(), profile("robust", 5));
  for (const FrameResult& f : frames) {
    const double t = f.stamp_s - s.start_s();
    if (t >= 2.5) continue;
    EXPECT_TRUE(f.tracked) << t;
    EXPECT_LT(run.error(f), 0.05) << t;
  }
  ASSERT_FALSE(frames.empty());
  EXPECT_TRUE(frames.back().tracked);
  EXPECT_LT(run.max_error_after(frames, 3.5), 0.2);
}

// A target crossing at 6 m/s, integrated over 20 scans (0.2 s: 1.2 m of smear).
test::SyntheticRun fast_crossing() {
  test::SyntheticTarget target;
  target.scans = 400;
  target.path = [](double s) { return Eigen::Vector3d(10.0, -6.0 + 6.0 * s, 1.0); };
  return test::SyntheticRun(std::move(target));
}

TEST(RobustTracker, DeskewGathersASmearedWindow) {
  // Without de-skew the mode seeking keeps the target-sized part of the smear; moved to one
  // time by the predicted velocity, the window's target points are one target-sized cluster.
  const test::SyntheticRun run = fast_crossing();
  TrackerConfig plain = profile("robust", 20);
  plain.background.enabled = false;   // the clutter is far from the target
  plain.loss.early_search_s = 0;      // it runs only with the scene model (refused without)
  plain.measurement.slice_scans = 0;  // each slice is target-sized: no smear to gather
  TrackerConfig deskewed = plain;
  deskewed.measurement.deskew = true;
  const auto a = track(run.scans, run.start(), plain);
  const auto b = track(run.scans, run.start(), deskewed);
  ASSERT_EQ(a.size(), b.size());
  auto mean_points = [](const FrameResults& frames) {
    double sum = 0, n = 0;
    for (const FrameResult& f : frames)
      if (f.detected) sum += static_cast<double>(f.points), ++n;
    return n > 0 ? sum / n : 0.0;
  };
  auto mean_error = [&](const FrameResults& frames) {
    double sum = 0, n = 0;
    for (const FrameResult& f : frames)
      if (f.tracked) sum += (f.estimate - run.target.centre(f.stamp_s)).norm(), ++n;
    return n > 0 ? sum / n : 1e9;
  };
  for (const FrameResult& f : b) EXPECT_TRUE(f.tracked) << f.stamp_s;
  EXPECT_GT(mean_points(b), 1.5 * mean_points(a));
  EXPECT_LT(mean_error(b), 0.2);
}

TEST(RobustTracker, DeskewIsOffAndUnwrittenByDefault) {
  // Configurations without it keep their bytes (and so their sweep identities).
  EXPECT_FALSE(profile("paper").measurement.deskew);
  EXPECT_FALSE(to_json(profile("robust")).at("measurement").contains("deskew"));
  TrackerConfig c = profile("robust");
  c.measurement.deskew = true;
  const nlohmann::json j = to_json(c);
  EXPECT_TRUE(j.at("measurement").at("deskew").get<bool>());
  EXPECT_TRUE(config_from_json(j).measurement.deskew);
}

}  // namespace
}  // namespace uavtrack

namespace uavtrack {
namespace {

TEST(RobustTracker, ATargetStartingInTheAirIsMeasuredAtOnce) {
  // No surface around the start (the floor 1.5 m below): nothing to wait for before the first
  // sight, which would hold a target that sets off at once on its start for a second.
  FloorScene s;
  s.path = [](const FloorScene& scene, double t) {
    return Eigen::Vector3d(8.0 + 0.8 * t, 0.5 * t, scene.floor_z + 1.5);
  };
  const FloorRun run{s};
  const auto frames = track(run.scans, run.start(), profile("robust", 5));
  ASSERT_FALSE(frames.empty());
  EXPECT_TRUE(frames.front().detected);
  EXPECT_LT(run.max_error_after(frames, 0), 0.3);
}

}  // namespace
}  // namespace uavtrack

namespace uavtrack {
namespace {

// In flight from the start; hidden for 0.4 s (less than max_unseen_s), during which it moves
// 2.5 m sideways: it reappears outside the gate of a track that is not lost yet.
FloorScene side_step_scene() {
  FloorScene s;
  s.hidden_from_s = 2.0;
  s.hidden_to_s = 2.4;
  s.path = [](const FloorScene& scene, double t) {
    const double side = t < 2.2 ? 0.0 : 2.5;
    return Eigen::Vector3d(8.0 + 0.4 * t, side, scene.floor_z + 1.5);
  };
  return s;
}

// Seconds from the target's reappearance to the first frame within 0.3 m of it.
double time_to_reacquire(const FloorRun& run, const FrameResults& frames) {
  const double back = run.scene.start_s() + run.scene.hidden_to_s;
  for (const FrameResult& f : frames)
    if (f.stamp_s >= back && f.tracked && run.error(f) < 0.3) return f.stamp_s - back;
  return 1e9;
}

TEST(RobustTracker, EarlySearchMovesAnUnseenTrackBeforeItIsLost) {
  const FloorRun run{side_step_scene()};
  TrackerConfig waiting = profile("robust");
  waiting.loss.early_search_s = 0;
  TrackerConfig early = waiting;
  early.loss.early_search_s = 0.2;
  const auto a = track(run.scans, run.start(), waiting);
  const auto b = track(run.scans, run.start(), early);
  // Waiting, the track is found again only once it is declared lost, 1 s after the last sight.
  EXPECT_GT(time_to_reacquire(run, a), 0.5);
  EXPECT_LT(time_to_reacquire(run, b), 0.1);
  // It moved without being lost: every frame of the early-search run outputs an estimate.
  for (const FrameResult& f : b) EXPECT_TRUE(f.tracked) << f.stamp_s;
  EXPECT_LT(run.max_error_after(b, 2.5), 0.3);
}

TEST(RobustTracker, EarlySearchNeedsTheSceneModel) {
  // Without it every target-sized patch of floor would be a candidate: the search would not
  // run, so asking for it is refused rather than ignored.
  const FloorRun run{side_step_scene()};
  TrackerConfig waiting = profile("robust");
  waiting.background.enabled = false;
  waiting.loss.early_search_s = 0;
  EXPECT_NO_THROW(track(run.scans, run.start(), waiting));
  TrackerConfig early = waiting;
  early.loss.early_search_s = 0.2;
  EXPECT_THROW(track(run.scans, run.start(), early), UsageError);
}

TEST(RobustTracker, EarlySearchIsOffAndUnwrittenWhenZero) {
  TrackerConfig c = profile("paper");
  EXPECT_EQ(c.loss.early_search_s, 0);
  EXPECT_FALSE(to_json(c).at("loss").contains("early_search_s"));
  c.loss.early_search_s = 0.3;
  EXPECT_EQ(config_from_json(to_json(c)).loss.early_search_s, 0.3);
  EXPECT_THROW(config_from_json(nlohmann::json::parse(R"({"loss": {"early_search_s": -1}})")),
               InputError);
}

}  // namespace
}  // namespace uavtrack

namespace uavtrack {
namespace {

// The mean error along the line of sight (the sensor is the origin): negative is in front of
// the target's centre, toward the sensor.
double mean_error_along_sight(const FloorRun& run, const FrameResults& frames) {
  double sum = 0, n = 0;
  for (const FrameResult& f : frames) {
    if (!f.tracked) continue;
    const Eigen::Vector3d c = run.scene.centre_at(f.stamp_s);
    sum += (f.estimate - c).dot(c.normalized());
    ++n;
  }
  return n > 0 ? sum / n : 1e9;
}

TEST(RobustTracker, SurfaceOffsetPutsTheCentreBehindTheVisibleSide) {
  // The scene's target returns lie on the half of its sphere facing the sensor: their centroid
  // is about half a radius in front of the centre.
  FloorScene s;
  s.path = [](const FloorScene& scene, double t) {
    return Eigen::Vector3d(8.0 + 0.8 * t, 0.5 * t, scene.floor_z + 1.5);
  };
  const FloorRun run{s};
  TrackerConfig centroid = profile("robust", 5);
  centroid.measurement.surface_offset = 0;
  TrackerConfig behind = centroid;
  behind.measurement.surface_offset = 0.5;
  const double r = s.target_radius_m;
  EXPECT_LT(mean_error_along_sight(run, track(run.scans, run.start(), centroid)), -0.3 * r);
  EXPECT_LT(std::abs(mean_error_along_sight(run, track(run.scans, run.start(), behind))), 0.1 * r);
}

TEST(RobustTracker, SurfaceOffsetIsUnwrittenWhenZeroAndAFraction) {
  TrackerConfig c = profile("paper");
  EXPECT_FALSE(to_json(c).at("measurement").contains("surface_offset"));
  c.measurement.surface_offset = 0.1;
  EXPECT_EQ(config_from_json(to_json(c)).measurement.surface_offset, 0.1);
  EXPECT_EQ(c.loop(), TrackerLoop::robust);
  EXPECT_THROW(
      config_from_json(nlohmann::json::parse(R"({"measurement": {"surface_offset": 1.5}})")),
      InputError);
}

}  // namespace
}  // namespace uavtrack

namespace uavtrack {
namespace {

// In flight 1.5 m up from the start; hidden from 3.0 to 3.4 s, during which it moves `side_m`
// sideways: it reappears that far from where the track last saw it.
FloorScene jump_scene(double side_m) {
  FloorScene s;
  s.hidden_from_s = 3.0;
  s.hidden_to_s = 3.4;
  s.path = [side_m](const FloorScene& scene, double t) {
    return Eigen::Vector3d(8.0 + 0.4 * t, t < 3.2 ? 0.0 : side_m, scene.floor_z + 1.5);
  };
  return s;
}

// The robust profile, lost soon after the occlusion starts and searching only once lost.
TrackerConfig searching(double speed_mps, double all_after_s) {
  TrackerConfig c = profile("robust");
  c.loss.early_search_s = 0;
  c.loss.max_unseen_s = 0.3;
  c.loss.search_speed_mps = speed_mps;
  c.loss.search_all_after_s = all_after_s;
  return c;
}

// Seconds after the start of the first frame at or after `from_s` that tracks within 0.3 m.
double first_on_target(const FloorRun& run, const FrameResults& frames, double from_s) {
  for (const FrameResult& f : frames) {
    const double t = f.stamp_s - run.scene.start_s();
    if (t >= from_s && f.tracked && run.error(f) < 0.3) return t;
  }
  return 1e9;
}

TEST(RobustLoss, TheSearchRegionGrowsAtTheSearchSpeed) {
  // The region's radius is the target's radius + the gate's largest (0.25 + 1.5 m) + speed x
  // the time since the last sight (3.0 s). The target is back 4 m sideways at 3.4 s: its
  // nearest returns, 3.75 m away, are inside from (3.75 - 1.75) / speed on.
  const FloorRun run{jump_scene(4.0)};
  for (const double speed : {2.0, 4.0}) {
    SCOPED_TRACE(speed);
    const auto frames = track(run.scans, run.start(), searching(speed, 10.0));
    EXPECT_NEAR(first_on_target(run, frames, 3.4), 3.0 + 2.0 / speed, 0.06);
  }
}

TEST(RobustLoss, AfterSearchAllAfterTheWholeViewIsSearched) {
  // A region that hardly grows (0.01 m/s) never reaches the target 4 m away: it is found when
  // the whole view is searched, search_all_after_s after the last sight (3.0 s).
  const FloorRun run{jump_scene(4.0)};
  for (const double all_after : {0.8, 1.2}) {
    SCOPED_TRACE(all_after);
    const auto frames = track(run.scans, run.start(), searching(0.01, all_after));
    EXPECT_NEAR(first_on_target(run, frames, 3.4), 3.0 + all_after, 0.06);
  }
}

// The first frame that outputs no estimate, seconds after the start (1e9: none).
double first_lost(const FloorRun& run, const FrameResults& frames) {
  for (const FrameResult& f : frames)
    if (!f.tracked) return f.stamp_s - run.scene.start_s();
  return 1e9;
}

// In flight, hidden from 3.0 s to the end.
FloorScene hidden_for_good() {
  FloorScene s = jump_scene(0.0);
  s.hidden_to_s = 1e9;
  return s;
}

TEST(RobustLoss, ATrackWhoseUncertaintyPassesMaxSigmaIsLost) {
  // Never lost for being unseen (max_unseen_s 100): the coasting filter's position sigma
  // (sqrt(trace(P) / 3)) passes max_sigma_m, the larger the later.
  const FloorRun run{hidden_for_good()};
  TrackerConfig c = searching(6.0, 2.0);  // the profile's search
  c.loss.max_unseen_s = 100;
  // Measured (frames every 20 ms, so +-15 ms is that frame alone): a threshold compared
  // otherwise, or a sigma other than sqrt(trace / 3), loses the track at another frame.
  const double expected_s[] = {3.34, 3.48};
  const double sigmas[] = {0.3, 0.6};
  for (int k = 0; k < 2; ++k) {
    SCOPED_TRACE(sigmas[k]);
    c.loss.max_sigma_m = sigmas[k];
    const auto frames = track(run.scans, run.start(), c);
    EXPECT_NEAR(first_lost(run, frames), expected_s[k], 0.015);
  }
}

TEST(RobustLoss, ATrackUnseenForMaxUnseenIsLost) {
  // Never lost for its uncertainty (max_sigma_m 100): lost at the first frame more than
  // max_unseen_s after the last sight (the window of scans up to 3.0 s).
  const FloorRun run{hidden_for_good()};
  TrackerConfig c = searching(6.0, 2.0);  // the profile's search
  c.loss.max_sigma_m = 100;
  for (const double unseen : {0.5, 0.8}) {
    SCOPED_TRACE(unseen);
    c.loss.max_unseen_s = unseen;
    EXPECT_NEAR(first_lost(run, track(run.scans, run.start(), c)), 3.0 + unseen, 0.015);
  }
}

TEST(RobustLoss, MinPointsIsTheFewestReturnsThatMakeADetection) {
  // Three returns on the target per scan, two scans a frame: six per window, none elsewhere
  // (the scene is learnt). With min_points 6 every frame after the first sees the target; with
  // 7 none does, and without a start position none ever tracks it.
  FloorScene s;
  s.target_points = 3;
  s.path = [](const FloorScene& scene, double t) {
    return Eigen::Vector3d(7.0 + 0.4 * t, -1.0 + 0.5 * t, scene.floor_z + 1.5);
  };
  const FloorRun run{s};
  TrackerConfig c = profile("robust");
  const auto detected_with = [&](int min_points) {
    c.loss.min_points = min_points;
    std::size_t detected = 0;
    for (const FrameResult& f : track(run.scans, run.start(true), c)) detected += f.detected;
    return detected;
  };
  const auto tracked_without_start = [&](int min_points) {
    c.loss.min_points = min_points;
    std::size_t tracked = 0;
    for (const FrameResult& f : track(run.scans, run.start(false), c)) tracked += f.tracked;
    return tracked;
  };
  EXPECT_GT(detected_with(6), 250u);  // of 300 frames
  EXPECT_EQ(detected_with(7), 0u);
  // Acquisition from nothing is held to one return of margin: at exactly six it depends on
  // rounding (the clang build's acquisition never starts at 6 while GCC's does; at 5 both do).
  EXPECT_GT(tracked_without_start(5), 150u);  // after the scene learning
  EXPECT_EQ(tracked_without_start(7), 0u);
}

}  // namespace
}  // namespace uavtrack
