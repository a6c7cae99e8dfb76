// The background model's octomap store: free-space rays clear what moved away, and leave what
// stays (a floor seen at a grazing angle) in the scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>

#include "track/floor_scene.hpp"
#include "track/synthetic.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/track/background.hpp"
#include "uavtrack/track/profile.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

using test::FloorScene;

TrackerConfig robust(SceneStore store, int scans = 2) {
  TrackerConfig c =
      tracker_profile("robust", std::filesystem::path(UAVTRACK_SOURCE_DIR) / "datasets");
  c.integration.scans_per_frame = scans;
  c.background.store = store;
  return c;
}

// One scan of `shots` returns at `end` (the same direction each time).
ScanBuffer shots_at(const Eigen::Vector3f& end, int shots) {
  ScanBuffer scan;
  for (int i = 0; i < shots; ++i) scan.push_back({end.x(), end.y(), end.z(), 10, 0, 0, 0});
  return scan;
}

TEST(OctomapStore, RaysThroughASceneVoxelClearItButNotNearTheirReturn) {
  BackgroundModel octomap(0.1, 0.3), voxels(0.1, 0.3);
  octomap.use_octomap(OctomapSceneConfig{});
  for (BackgroundModel* m : {&octomap, &voxels}) {
    m->mark_scene(8.55f, 0.05f, 0.05f, 0);  // in the way of the rays below
    m->mark_scene(9.75f, 0.05f, 0.05f, 0);  // within the margin (1 m) before their return
  }
  const ScanBuffer scan = shots_at({10.05f, 0.05f, 0.05f}, 1);
  const Eigen::Vector3d track(9.0, 0.5, 0.0);  // the rays pass 0.5 m from it
  // A scene voxel starts at the clamp (0.97): OctoMap's miss (0.4) takes 9 rays to clear it.
  for (int k = 0; k < 8; ++k) octomap.free_space(scan.view(), track, 0.2, 0.01f * k);
  EXPECT_TRUE(octomap.is_scene_voxel(8.55f, 0.05f, 0.05f));
  EXPECT_EQ(octomap.occupancy_leaves(), 1u);
  octomap.free_space(scan.view(), track, 0.2, 0.08f);
  EXPECT_FALSE(octomap.is_scene_voxel(8.55f, 0.05f, 0.05f));
  EXPECT_TRUE(octomap.is_scene_voxel(9.75f, 0.05f, 0.05f));
  EXPECT_EQ(octomap.scene_voxels(), 1u);
  // The voxel store keeps what it learned.
  for (int k = 0; k < 9; ++k) voxels.free_space(scan.view(), track, 0.2, 0.01f * k);
  EXPECT_TRUE(voxels.is_scene_voxel(8.55f, 0.05f, 0.05f));
}

TEST(OctomapStore, ReturnsInASceneVoxelKeepItAgainstRays) {
  BackgroundModel m(0.1, 0.3);
  m.use_octomap(OctomapSceneConfig{});
  m.mark_scene(5.05f, 0.05f, 0.05f, 0);
  const ScanBuffer through = shots_at({10.05f, 0.05f, 0.05f}, 1);
  const ScanBuffer on = shots_at({5.05f, 0.05f, 0.05f}, 1);
  const Eigen::Vector3d track(5.0, 0.5, 0.0);
  // One return (0.7: +0.85) for every two rays (2 x -0.41): the voxel stays.
  for (int k = 0; k < 40; ++k) {
    m.free_space((k % 3 == 2 ? on : through).view(), track, 0.2, 0.01f * k);
    ASSERT_TRUE(m.is_scene_voxel(5.05f, 0.05f, 0.05f)) << k;
  }
}

TEST(OctomapStore, OnlyRaysNearTheTrackAreTraced) {
  BackgroundModel m(0.1, 0.3);
  m.use_octomap(OctomapSceneConfig{});
  m.mark_scene(5.05f, 0.05f, 0.05f, 0);
  const ScanBuffer scan = shots_at({10.05f, 0.05f, 0.05f}, 1);
  for (int k = 0; k < 20; ++k) m.free_space(scan.view(), {5.0, 3.0, 0.0}, 0.2, 0.01f * k);
  EXPECT_TRUE(m.is_scene_voxel(5.05f, 0.05f, 0.05f));  // 3 m away: beyond focus_m
  EXPECT_EQ(m.occupancy_leaves(), 0u);
}

// The hall with a box above the resting target for its first 0.3 s, then taken away; the target
// climbs into where the box's face was, 0.2 m behind it, and hovers there. Only the face was
// ever seen, and the target's returns fall in its voxels or next to them.
FloorScene box_scene() {
  FloorScene s;
  s.box = Eigen::AlignedBox3d(Eigen::Vector3d(7.85, -0.5, s.floor_z + 1.0),
                              Eigen::Vector3d(8.6, 0.5, s.floor_z + 1.8));
  s.box_until_s = 0.3;
  s.path = [](const FloorScene& scene, double t) {
    const double rest = scene.floor_z + 0.3;
    return Eigen::Vector3d(7.97, 0.0, rest + std::clamp(t - 3.0, 0.0, 1.1));
  };
  return s;
}

FrameResults frames_of(const FloorScene& scene, const TrackerConfig& c) {
  const std::vector<ScanBuffer> buffers = scene.make();
  TrackStart start{scene.start_s(), scene.centre_at(scene.start_s())};
  start.target_radius_m = scene.target_radius_m;
  return track(test::views(buffers), start, c);
}

// The worst error over the frames (infinite for a frame with no estimate).
double worst_error(const FloorScene& scene, const TrackerConfig& c) {
  double worst = 0;
  for (const FrameResult& f : frames_of(scene, c))
    worst = std::max(worst, f.tracked ? (f.estimate - scene.centre_at(f.stamp_s)).norm()
                                      : std::numeric_limits<double>::infinity());
  return worst;
}

TEST(OctomapStore, AnObjectThatMovesAwayIsClearedAndTheTargetInItsSpaceTracked) {
  const FloorScene scene = box_scene();
  // The voxel store keeps the box's face as scene: the target's returns there are dropped, the
  // track is lost and cannot be found again.
  EXPECT_GT(worst_error(scene, robust(SceneStore::voxels)), 1.0);
  for (const int n : {2, 10}) {
    EXPECT_LT(worst_error(scene, robust(SceneStore::octomap, n)), 0.35) << n;
  }
  // Too few rays do not clear the face before the target reaches it.
  TrackerConfig few = robust(SceneStore::octomap);
  few.background.octomap.rays_per_scan = 8;
  EXPECT_GT(worst_error(scene, few), 1.0);
}

TEST(OctomapStore, ATargetOnTheFloorIsStillExcludedFromTheScene) {
  // No support plane: the floor under and around the resting target is scene only through the
  // voxels, which rays grazing the floor must not clear.
  const FloorScene scene{};
  TrackerConfig c = robust(SceneStore::octomap);
  c.background.support_plane = false;
  EXPECT_LT(worst_error(scene, c), 0.35);
  c.background.octomap.rays_per_scan = 256;
  EXPECT_LT(worst_error(scene, c), 0.35);
  // Without the margin the rays grazing the floor (7 deg at 8 m) clear it, under the target too.
  c.background.octomap.margin_m = 0;
  c.background.octomap.margin_ratio = 0;
  EXPECT_GT(worst_error(scene, c), 1.0);
}

TEST(OctomapStore, Deterministic) {
  const FloorScene scene = box_scene();
  const auto a = frames_of(scene, robust(SceneStore::octomap, 5));
  const auto b = frames_of(scene, robust(SceneStore::octomap, 5));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].estimate, b[k].estimate);
    EXPECT_EQ(a[k].points, b[k].points);
  }
}

TEST(OctomapStore, TheStoreIsAnOptionWrittenOnlyWhenChosen) {
  TrackerConfig c;
  EXPECT_FALSE(to_json(c)["background"].contains("store"));  // the voxel store keeps its bytes
  c = config_from_json(nlohmann::json::parse(
      R"({"background": {"store": "octomap", "octomap": {"rays_per_scan": 8}}})"));
  EXPECT_EQ(c.background.store, SceneStore::octomap);
  EXPECT_EQ(c.background.octomap.rays_per_scan, 8);
  EXPECT_EQ(c.background.octomap.focus_m, OctomapSceneConfig{}.focus_m);
  EXPECT_EQ(to_json(config_from_json(to_json(c))), to_json(c));
  try {
    config_from_json(nlohmann::json::parse(R"({"background": {"store": "octree"}})"), "c.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(),
                 "c.json: background.store: expected one of \"voxels\", \"octomap\", found "
                 "\"octree\"");
  }
  c.background.octomap.prob_miss = 0.6;  // a ray through a voxel would make it more occupied
  EXPECT_THROW(validate(c), UsageError);
}

}  // namespace
}  // namespace uavtrack
