// The robust tracker beside another mover: a second UAV flying the target's line ahead of it
// passes through every voxel the target reaches later. It must not be learned as scene there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "track/floor_run.hpp"
#include "track/floor_scene.hpp"
#include "uavtrack/track/background.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

using test::FloorRun;
using test::FloorScene;

// The target rests on the floor for 1 s, climbs 0.9 m in 1 s and flies across the view at
// 0.8 m/s; a leader of its size flies the same line 1.6 m ahead of it at the same speed from the
// start, so the target reaches each of the leader's voxels 2 s after the leader. A 0.5 m body at
// 0.8 m/s returns into a 0.1 m voxel for (0.5 + 0.1) / 0.8 = 0.75 s: between the 0.3 s and 1 s
// persistences.
FloorScene leader_ahead() {
  FloorScene s;
  s.path = [](const FloorScene& scene, double t) {
    const double rest = scene.floor_z + 0.3;
    if (t < 1.0) return Eigen::Vector3d(9.0, -1.0, rest);
    if (t < 2.0) return Eigen::Vector3d(9.0, -1.0, rest + 0.9 * (t - 1.0));
    return Eigen::Vector3d(9.0, -1.0 + 0.8 * (t - 2.0), rest + 0.9);
  };
  s.others.push_back([](double t) { return Eigen::Vector3d(9.0, -1.0 + 0.8 * t, 0.0); });
  return s;
}

// The worst error once the target flies where the leader was (3-4.6 s; it leaves the view at
// 4.9 s), and whether the track was lost there.
struct AfterTheLeader {
  double worst_error_m = 0;
  bool lost = false;
};
AfterTheLeader after_the_leader(const FloorRun& run, const FrameResults& frames) {
  AfterTheLeader a;
  for (const FrameResult& f : frames) {
    const double t = f.stamp_s - run.scene.start_s();
    if (t < 3.0 || t > 4.6) continue;
    if (!f.tracked)
      a.lost = true;
    else
      a.worst_error_m = std::max(a.worst_error_m, run.error(f));
  }
  return a;
}

// robust keeps the target behind the leader (without mistaking the leader for it).
TEST(RobustAmongMovers, KeepsTheTargetFlyingBehindALeader) {
  const FloorRun run{leader_ahead()};
  for (const int scans : {2, 10}) {
    const AfterTheLeader a =
        after_the_leader(run, track(run.scans, run.start(), test::robust_profile(scans)));
    EXPECT_FALSE(a.lost) << "N = " << scans;
    EXPECT_LT(a.worst_error_m, 0.3) << "N = " << scans;
  }
}

// The returns of a 0.5 m body flying at 0.8 m/s past a scene model, 30 a scan at 100 Hz on the
// side facing the sensor, for 3 s: how many voxels become scene with `persist_s`.
std::size_t scene_voxels_a_pass_leaves(double persist_s) {
  BackgroundModel model(0.1, persist_s);
  for (int k = 0; k < 300; ++k) {
    const float t = 0.01f * static_cast<float>(k);
    const Eigen::Vector3d centre(9.0, -1.0 + 0.8 * t, 0.0);
    for (int i = 0; i < 30; ++i) {  // a spiral over the hemisphere facing the origin
      const double z = 1.0 - (i + 0.5) / 30.0, r = std::sqrt(1.0 - z * z), a = 2.39996 * i;
      const Eigen::Vector3d facing(-z, r * std::cos(a), r * std::sin(a));
      const Eigen::Vector3d p = centre + 0.25 * facing;
      model.observe(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                    t);
    }
  }
  return model.scene_voxels();
}

// Why robust learns the scene at 1 s: a body passing keeps returning into a 0.1 m voxel for
// (0.5 + 0.1) / 0.8 = 0.75 s, so with the 0.3 s robust had its path became scene (where the
// target, following it, then had its returns dropped); with 1 s none of it does.
TEST(RobustAmongMovers, APassingBodyBecomesSceneOnlyWithAPersistenceShorterThanItsPass) {
  EXPECT_GT(scene_voxels_a_pass_leaves(0.3), 50u);
  EXPECT_EQ(scene_voxels_a_pass_leaves(1.0), 0u);
  const TrackerConfig c = test::robust_profile(2);
  EXPECT_EQ(scene_voxels_a_pass_leaves(c.background.persist_s), 0u);
}

}  // namespace
}  // namespace uavtrack
