// Scene::cast with an unseen-ground range may differ from the plain cast only by leaving out a
// ground hit at that range or beyond that would have been the nearest surface; the simulator's
// bytes rest on it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "uavtrack/sim/scan_pattern.hpp"
#include "uavtrack/sim/scene.hpp"

namespace uavtrack::sim {
namespace {

TEST(SceneCast, LeavesOutOnlyGroundHitsBeyondTheUnseenRange) {
  const Scene scene =
      load_scene(std::filesystem::path(UAVTRACK_SOURCE_DIR) / "datasets/scenes/open-field.json");
  ASSERT_TRUE(scene.ground);
  std::vector<std::uint32_t> all;
  for (std::uint32_t k = 0; k < scene.primitives.size(); ++k) all.push_back(k);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> azimuth(-45, 45), elevation(-12, 8), unseen(0, 120),
      along(0, 60);
  std::size_t same = 0, left_out = 0, primitive_first = 0;
  for (int i = 0; i < 100000; ++i) {
    Ray ray{{0, 0, 1.2}, direction_from_angles(azimuth(rng), elevation(rng))};
    if (i % 4 == 0) ray.origin += along(rng) * ray.direction;  // a pass beyond a crossed surface
    const double from = i % 10 == 0 ? std::numeric_limits<double>::infinity() : unseen(rng);
    const auto exact = scene.cast(ray, 300.0, all);
    const auto fast = scene.cast(ray, 300.0, all, from);
    if (fast) {
      ASSERT_TRUE(exact);
      ASSERT_EQ(fast->range, exact->range);
      ASSERT_EQ(fast->normal, exact->normal);
      ASSERT_EQ(fast->reflectivity, exact->reflectivity);
      ASSERT_EQ(fast->fill, exact->fill);
      ++same;
      primitive_first += fast->reflectivity != scene.ground->reflectivity;
      continue;
    }
    if (!exact) {
      ++same;
      continue;
    }
    // Left out: it must be the ground's own hit, and at the unseen range or beyond.
    const auto ground = scene.ground->intersect(ray, 300.0);
    ASSERT_TRUE(ground);
    ASSERT_EQ(ground->range, exact->range);
    ASSERT_GE(exact->range, from);
    ++left_out;
  }
  EXPECT_GT(left_out, 5000u);
  EXPECT_GT(primitive_first, 1000u);
  EXPECT_GT(same, 50000u);
}

}  // namespace
}  // namespace uavtrack::sim
