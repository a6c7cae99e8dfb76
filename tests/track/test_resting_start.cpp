// A small target resting at its known start next to another surface (a crate, a wall): the
// floor under it must still be found, and the other surface must not pass for the target once
// the track leaves (docs/tracking.md, "The far Tello").
#include <gtest/gtest.h>

#include <algorithm>

#include "track/floor_run.hpp"
#include "track/floor_scene.hpp"
#include "uavtrack/track/background.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

using test::FloorRun;
using test::FloorScene;

// A Tello-sized target (5 cm) on the floor 8 m ahead, hidden in the floor's noise band, with a
// crate 0.6 m beside it: outside the gate around the resting target, inside the learning guard
// (0.8 m) around its start, and among the floor returns the support plane is fitted to. It takes
// off at 2.5 s, fast and away from the crate, and is hidden for 0.5 s soon after it is first
// seen: the early search looks while the crate near the start may still be unlearned.
FloorScene crate_beside_start() {
  FloorScene s;
  s.target_radius_m = 0.05;
  s.target_points = 4;
  s.box = Eigen::AlignedBox3d(Eigen::Vector3d(7.6, 0.6, -1.2), Eigen::Vector3d(8.4, 1.2, -0.4));
  s.hidden_from_s = 2.75;
  s.hidden_to_s = 3.25;
  s.path = [](const FloorScene& scene, double t) {
    const Eigen::Vector3d rest(8.0, 0.0, scene.floor_z + 0.01);
    if (t < 2.5) return rest;
    const double u = std::min(t - 2.5, 1.0);  // 1 m up and 1 m away from the crate in 1 s
    return Eigen::Vector3d(rest.x(), -u, rest.z() + u);
  };
  return s;
}

// The known start 3 cm under the target's centre: where a motion capture puts a Tello's
// markers' origin, 2 cm below the floor it stands on (the shared flights' z = -0.02 m).
TrackStart mocap_start(const FloorRun& run) {
  TrackStart st = run.start();
  st.position_sensor.z() -= 0.03;
  return st;
}

// The largest error of the frames from `from_s` to `to_s` after the start; a frame without a
// track counts as lost (infinitely far).
double worst_error(const FloorRun& run, const FrameResults& frames, double from_s, double to_s) {
  double worst = 0;
  for (const FrameResult& f : frames) {
    const double t = f.stamp_s - run.scene.start_s();
    if (t < from_s || t > to_s) continue;
    worst = std::max(worst, f.tracked ? run.error(f) : 1e9);
  }
  return worst;
}

TEST(RestingStart, TheFloorIsFoundUnderACentreJustBelowItBesideACrate) {
  // The crate's face among the floor returns around the start: no plain plane fits, and the
  // floor is the plane the target stands on although its known centre is under the surface.
  const FloorRun run{crate_beside_start()};
  for (const int n : {5, 10}) {
    const auto frames = track(run.scans, mocap_start(run), test::robust_profile(n));
    // Resting: held at the start, not moved to floor returns around it.
    EXPECT_LT(worst_error(run, frames, 0, 2.5), 0.05) << n;
    // Climbing away, hidden and seen again: never taken off to the crate.
    EXPECT_LT(worst_error(run, frames, 3.5, 5.9), 0.2) << n;
  }
}

TEST(RestingStart, AWallBesideARestingTargetIsSceneOnceTheTrackLeaves) {
  // The same flight with the known start at the target's centre, above the floor: the floor is
  // its support without the noise band. What is left is the crate within the guard around the
  // start, unlearned while the target rests. Remembered since the first scans, it is scene at
  // its first return once the track has left, and the early search (the target hidden right
  // after take-off) finds nothing there; without it the track moves to the crate.
  const FloorRun run{crate_beside_start()};
  const auto frames = track(run.scans, run.start(), test::robust_profile(5));
  EXPECT_LT(worst_error(run, frames, 3.5, 5.9), 0.2);
}

TEST(BackgroundModel, ARememberedVoxelIsSceneAtItsFirstObservationAfterPersisting) {
  BackgroundModel remembered(0.1, 0.3), fresh(0.1, 0.3);
  remembered.remember(1.05f, 2.05f, 3.05f, 0.0f);
  remembered.remember(1.05f, 2.05f, 3.05f, 0.2f);                // keeps its first time
  EXPECT_FALSE(remembered.is_scene_voxel(1.05f, 2.05f, 3.05f));  // never scene by itself
  remembered.observe(1.05f, 2.05f, 3.05f, 0.35f);
  fresh.observe(1.05f, 2.05f, 3.05f, 0.35f);
  EXPECT_TRUE(remembered.is_scene_voxel(1.05f, 2.05f, 3.05f));
  EXPECT_FALSE(fresh.is_scene_voxel(1.05f, 2.05f, 3.05f));  // its 0.3 s starts now
  EXPECT_EQ(remembered.scene_voxels(), 1u);
}

}  // namespace
}  // namespace uavtrack
