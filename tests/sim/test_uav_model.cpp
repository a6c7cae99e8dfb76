// parts_near() may drop only parts no sub-ray of the shot can meet: every part whose bounding
// sphere passes_near() accepts for a ray within the spread (from the origin or further along
// it, as a sub-ray passing through a propeller) must be listed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>

#include "uavtrack/sim/uav_model.hpp"

namespace uavtrack::sim {
namespace {

Eigen::Vector3d random_unit(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

// A unit direction at an angle of at most `spread` from `d`.
Eigen::Vector3d turned(const Eigen::Vector3d& d, double spread, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(0.0, spread);
  const Eigen::Vector3d axis = d.cross(random_unit(rng)).normalized();
  return Eigen::AngleAxisd(angle(rng), axis) * d;
}

TEST(UavModel, PartsNearListsEveryPartASubRayMayMeet) {
  const UavModel uav = load_uav_model(std::filesystem::path(UAVTRACK_SOURCE_DIR) /
                                      "datasets/uavs/holybro-x500.json");
  ASSERT_GT(uav.parts.size(), 10u);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> distance(1.0, 30.0), offset(-0.6, 0.6), along(0, 40);
  constexpr double kSpread = 0.0027;  // the Horizon's: half of 0.28 + 0.03 deg
  std::vector<std::uint32_t> listed(uav.parts.size());
  std::size_t met = 0, total_listed = 0;
  for (int i = 0; i < 20000; ++i) {
    // From a sensor `distance` away, aimed near the body (the shots that get sub-rays).
    const Eigen::Vector3d origin = distance(rng) * random_unit(rng);
    const Eigen::Vector3d aim(offset(rng), offset(rng), offset(rng) / 3);
    const Ray beam{origin, (aim - origin).normalized()};
    const std::size_t n = uav.parts_near(beam, kSpread, listed);
    ASSERT_TRUE(std::is_sorted(listed.begin(), listed.begin() + static_cast<long>(n)));
    total_listed += n;
    for (int s = 0; s < 8; ++s) {
      Ray sub{beam.origin, turned(beam.direction, kSpread, rng)};
      if (s % 2 == 1) sub.origin += along(rng) * sub.direction;  // past a partial surface
      for (std::uint32_t k = 0; k < uav.parts.size(); ++k) {
        if (!passes_near(sub, uav.parts[k].centre, uav.parts[k].bounding_radius, 300)) continue;
        ++met;
        ASSERT_TRUE(std::binary_search(listed.begin(), listed.begin() + static_cast<long>(n), k))
            << "part " << k << " dropped, shot " << i << " sub-ray " << s;
      }
    }
  }
  EXPECT_GT(met, 10000u);
  // And it culls: most parts are dropped for a typical shot.
  EXPECT_LT(static_cast<double>(total_listed) / 20000, 0.5 * static_cast<double>(uav.parts.size()));
}

}  // namespace
}  // namespace uavtrack::sim
