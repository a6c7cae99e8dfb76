// The beam culling may skip only primitives a ray cannot meet: every primitive whose bounding
// sphere a ray of the beam (its sub-rays included) passes near must be a candidate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "uavtrack/sim/beam_culling.hpp"
#include "uavtrack/sim/scan_pattern.hpp"

namespace uavtrack::sim {
namespace {

std::vector<Primitive> random_primitives(std::mt19937& rng) {
  std::uniform_real_distribution<double> coordinate(-60, 60), size(0.05, 4);
  std::vector<Primitive> out;
  for (int k = 0; k < 60; ++k) {
    Primitive p;
    p.shape = k % 3 == 0 ? Shape::sphere : k % 3 == 1 ? Shape::box : Shape::cylinder;
    p.centre = {coordinate(rng), coordinate(rng), coordinate(rng) / 6};
    p.size = {size(rng), size(rng), size(rng)};
    p.finalize();
    out.push_back(p);
  }
  Primitive around;  // the sensor inside its bounding sphere: always a candidate
  around.shape = Shape::sphere;
  around.size = Eigen::Vector3d::Constant(5);
  around.finalize();
  out.push_back(around);
  Primitive room;  // tested from inside, without a bounding sphere
  room.shape = Shape::room;
  room.centre = {500, 0, 0};
  room.size = {1, 1, 1};
  room.finalize();
  out.push_back(room);
  return out;
}

TEST(BeamCulling, NeverSkipsAPrimitiveARayCanMeet) {
  std::mt19937 rng(7);
  const std::vector<Primitive> primitives = random_primitives(rng);
  Eigen::Isometry3d sensor = Eigen::Isometry3d::Identity();
  sensor.translation() = Eigen::Vector3d(1, -2, 1.2);
  sensor.linear() = (Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(-0.05, Eigen::Vector3d::UnitY()))
                        .toRotationMatrix();
  constexpr double kMarginDeg = 0.2;
  const BeamCulling culling(primitives, sensor, kMarginDeg);
  std::uniform_real_distribution<double> azimuth(-50, 50), elevation(-22, 22),
      turn(-kMarginDeg, kMarginDeg);
  std::size_t met = 0, listed = 0;
  for (int i = 0; i < 100000; ++i) {
    const double az = azimuth(rng), el = elevation(rng);
    const auto candidates = culling.candidates(az, el);
    ASSERT_TRUE(std::is_sorted(candidates.begin(), candidates.end()));
    listed += candidates.size();
    const Ray ray{sensor.translation(),
                  sensor.linear() * direction_from_angles(az + turn(rng), el + turn(rng))};
    for (std::uint32_t k = 0; k < primitives.size(); ++k) {
      const Primitive& p = primitives[k];
      if (p.shape == Shape::room || !passes_near(ray, p.centre, p.bounding_radius, 300)) continue;
      ++met;
      ASSERT_TRUE(std::binary_search(candidates.begin(), candidates.end(), k))
          << "primitive " << k << " skipped for the beam at " << az << ", " << el;
    }
    // Rooms are always tested.
    ASSERT_TRUE(std::binary_search(candidates.begin(), candidates.end(),
                                   static_cast<std::uint32_t>(primitives.size() - 1)));
  }
  EXPECT_GT(met, 100000u);  // the enclosing sphere alone is met by every ray
  // And it does cull: far fewer candidates than primitives on average.
  EXPECT_LT(static_cast<double>(listed) / 100000, 0.4 * static_cast<double>(primitives.size()));
}

// The simulator's sky cells rest on this: every beam of a cell is within cell_spread_rad() of
// the cell's axis, and candidates() is the cell's list.
TEST(BeamCulling, EveryBeamIsWithinTheSpreadOfItsCellsAxis) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> azimuth(-50, 50), elevation(-22, 22);
  const std::vector<Primitive> primitives = random_primitives(rng);
  const BeamCulling culling(primitives, Eigen::Isometry3d::Identity(), 0.2);
  std::size_t on_grid = 0;
  double widest = 0.0;
  for (int i = 0; i < 100000; ++i) {
    const double a = azimuth(rng), e = elevation(rng);
    const std::size_t cell = culling.cell(a, e);
    if (cell == BeamCulling::kOffGrid) continue;
    ++on_grid;
    const double angle = std::acos(
        std::clamp(direction_from_angles(a, e).dot(culling.cell_axis(cell)), -1.0, 1.0));
    widest = std::max(widest, angle);
    ASSERT_LE(angle, BeamCulling::cell_spread_rad()) << a << " " << e;
    const auto listed = culling.candidates(a, e);
    ASSERT_EQ(listed.data(), culling.cell_candidates(cell).data());
  }
  EXPECT_GT(on_grid, 50000u);
  EXPECT_GT(widest, 0.5 * BeamCulling::cell_spread_rad());  // the bound is not a loose one
}

// The simulator skips a shot's exact angles when approximate ones, known within a margin, put
// it surely in a cell: cell_around() must then be what cell() says of every angle that near.
TEST(BeamCulling, CellAroundHoldsForEveryAngleWithinTheMargin) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> azimuth(-50, 50), elevation(-22, 22), unit(-1, 1);
  const std::vector<Primitive> primitives = random_primitives(rng);
  const BeamCulling culling(primitives, Eigen::Isometry3d::Identity(), 0.2);
  std::size_t decided = 0, undecided_on_grid = 0;
  for (int i = 0; i < 200000; ++i) {
    const double margin = i % 2 == 0 ? 1e-3 : 0.2;
    const double a = azimuth(rng), e = elevation(rng);
    const std::size_t around = culling.cell_around(a, e, margin);
    if (around == BeamCulling::kOffGrid) {
      undecided_on_grid += culling.cell(a, e) != BeamCulling::kOffGrid;
      continue;
    }
    ++decided;
    ASSERT_EQ(culling.cell(a, e), around);
    for (const double fa : {-1.0, 1.0, unit(rng)})
      for (const double fe : {-1.0, 1.0, unit(rng)})
        ASSERT_EQ(culling.cell(a + fa * margin, e + fe * margin), around) << a << " " << e;
  }
  EXPECT_GT(decided, 100000u);
  // Near a border it gives up: about 2 x 0.2 of the cells' width on each axis for the wide margin.
  EXPECT_GT(undecided_on_grid, 20000u);
}

}  // namespace
}  // namespace uavtrack::sim
