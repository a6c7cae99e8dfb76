#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "uavtrack/sim/simulator.hpp"

namespace uavtrack::sim {
namespace {

namespace fs = std::filesystem;

UavModel bar_uav(double thickness_m, double reflectivity) {
  // A horizontal bar 1 m wide: thin in the footprint's tall (vertical) direction.
  Primitive bar;
  bar.shape = Shape::box;
  bar.size = {0.05, 0.5, 0.5 * thickness_m};
  bar.reflectivity = reflectivity;
  bar.finalize();
  UavModel model;
  model.name = "bar";
  model.size_m = 1.0;
  model.parts = {bar};
  model.bounding_radius_m = bar.bounding_radius;
  return model;
}

Knot knot(double t, const Eigen::Vector3d& p, const Eigen::Vector3d& v = Eigen::Vector3d::Zero()) {
  return Knot{t, p, v, Eigen::Vector3d::Zero()};
}

Flight hover_at(const Eigen::Vector3d& p) {
  return Flight({knot(0.0, p), knot(100.0, p)});
}

SimulationConfig quiet(double duration_s) {
  SimulationConfig c;
  c.duration_s = duration_s;
  c.returns.false_alarm_rate = 0.0;
  return c;
}

struct Counts {
  std::size_t points = 0, returns = 0, target = 0;
  double target_reflectivity_sum = 0.0;
};

Counts count(const Simulator& sim) {
  Counts c;
  ScanBuffer scan;
  std::vector<std::uint8_t> on_target;
  for (std::size_t k = 0; k < sim.scan_count(); ++k) {
    sim.scan(k, scan, &on_target);
    c.points += scan.size();
    for (std::size_t i = 0; i < scan.size(); ++i) {
      const bool zero = scan.x[i] == 0.0f && scan.y[i] == 0.0f && scan.z[i] == 0.0f;
      c.returns += zero ? 0 : 1;
      if (on_target[i]) {
        ++c.target;
        c.target_reflectivity_sum += scan.reflectivity[i];
      }
    }
  }
  return c;
}

TEST(Simulator, MaximumRangeFollowsReflectivity) {
  for (auto [radius, expect_returns] : {std::pair{85.0, true}, std::pair{95.0, false}}) {
    World world;
    world.scene = sphere_scene(radius, 0.10);  // normal incidence everywhere
    const Simulator sim(world, quiet(0.01));
    const Counts c = count(sim);
    EXPECT_EQ(c.points, expect_returns ? 2400u : 0u) << radius;
  }
  World bright;
  bright.scene = sphere_scene(250.0, 0.80);
  EXPECT_EQ(count(Simulator(bright, quiet(0.01))).points, 2400u);
}

TEST(Simulator, NoReturnPolicy) {
  World world;
  world.scene = sphere_scene(400.0, 0.5);  // out of reach: nothing returns
  SimulationConfig config = quiet(0.02);
  EXPECT_EQ(count(Simulator(world, config)).points, 0u);
  config.no_return = NoReturnPolicy::flagged;
  const Simulator flagged(world, config);
  ScanBuffer scan;
  flagged.scan(1, scan);
  ASSERT_EQ(scan.size(), 2400u);  // every shot kept, in firing order
  for (std::size_t i = 0; i < scan.size(); ++i) {
    EXPECT_EQ(scan.x[i], 0.0f);
    EXPECT_EQ(scan.line[i], i % 6);
    EXPECT_EQ(scan.reflectivity[i], 0);
  }
  EXPECT_EQ(scan.start_ns, 10'000'000);
  EXPECT_EQ(scan.offset_ns[1], 4167u);
  EXPECT_EQ(scan.offset_ns.back(), 9'995'833u);
}

TEST(Simulator, FalseAlarmsAboutOneInTenThousand) {
  World world;  // sky only
  SimulationConfig config;
  config.duration_s = 4.0;
  const Counts c = count(Simulator(world, config));
  // 240 000 shots a second x 1e-4 x 4 s = 96 expected, Poisson sigma 9.8: within 3 sigma. A
  // rate of half or twice as much (48 or 192 expected) is far outside.
  EXPECT_GE(c.points, 67u);
  EXPECT_LE(c.points, 125u);
}

TEST(Simulator, RangeNoiseAboutTwoCentimetres) {
  World world;
  world.scene = sphere_scene(20.0, 0.5);
  const Simulator sim(world, quiet(0.01));
  ScanBuffer scan;
  sim.scan(0, scan);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < scan.size(); ++i) {
    const double r = Eigen::Vector3d(scan.x[i], scan.y[i], scan.z[i]).norm() - 20.0;
    sum += r;
    sum2 += r * r;
  }
  const double n = static_cast<double>(scan.size());
  EXPECT_NEAR(sum / n, 0.0, 0.003);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.002);
}

TEST(Simulator, FootprintPartialHitsOnThinParts) {
  // At 10 m the 0.28 deg footprint is 4.9 cm tall: a 1 cm bar fills a fifth of it and
  // reports a fifth of its reflectivity; a 20 cm bar fills it all.
  // Median reflectivity byte of the points on the bar, and their number.
  auto target_reflectivity = [](double thickness, double distance, double reflectivity) {
    World world;
    world.uav = bar_uav(thickness, reflectivity);
    world.flight = hover_at({distance, 0, 0});
    const Simulator sim(world, quiet(0.5));
    std::vector<int> bytes;
    ScanBuffer scan;
    std::vector<std::uint8_t> on_target;
    for (std::size_t k = 0; k < sim.scan_count(); ++k) {
      sim.scan(k, scan, &on_target);
      for (std::size_t i = 0; i < scan.size(); ++i)
        if (on_target[i]) bytes.push_back(scan.reflectivity[i]);
    }
    std::sort(bytes.begin(), bytes.end());
    return std::pair{bytes.size(), bytes.empty() ? 0 : bytes[bytes.size() / 2]};
  };
  const auto [thick_hits, thick_reflectivity] = target_reflectivity(0.2, 10.0, 0.8);
  const auto [thin_hits, thin_reflectivity] = target_reflectivity(0.01, 10.0, 0.8);
  ASSERT_GT(thick_hits, 0u);
  ASSERT_GT(thin_hits, 0u);
  EXPECT_NEAR(thick_reflectivity, 0.8 * 150, 2.0);
  // The 1 cm bar covers one or two of the eight 0.6 cm rows of the footprint.
  EXPECT_GE(thin_reflectivity, 0.8 * 150 / 8 - 2);
  EXPECT_LE(thin_reflectivity, 0.8 * 150 * 2 / 8 + 2);
  EXPECT_LT(thin_hits, thick_hits);
  // A thin dim bar far away is too weak to return at all (2 of 8 sub-rays at 10 % reach
  // 45 m), a thick one is seen.
  EXPECT_EQ(target_reflectivity(0.01, 60.0, 0.1).first, 0u);
  EXPECT_GT(target_reflectivity(0.5, 60.0, 0.1).first, 0u);
}

TEST(Simulator, EachPointIsCastAtItsOwnTime) {
  // A target crossing at 20 m/s: integrated over 0.1 s its points smear over 2 m, yet each
  // lies on the target where it was at that point's own microsecond.
  World world;
  world.uav = bar_uav(0.4, 0.8);
  world.flight = Flight({knot(0.0, {8, -1, 0}, {0, 20, 0}), knot(0.1, {8, 1, 0}, {0, 20, 0})});
  const Simulator sim(world, quiet(0.1));
  ScanBuffer scan;
  std::vector<std::uint8_t> on_target;
  double y_min = 1e9, y_max = -1e9;
  std::size_t hits = 0;
  for (std::size_t k = 0; k < sim.scan_count(); ++k) {
    sim.scan(k, scan, &on_target);
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!on_target[i]) continue;
      ++hits;
      const double t = (scan.start_ns + scan.offset_ns[i]) * 1e-9;
      const Eigen::Vector3d p(scan.x[i], scan.y[i], scan.z[i]);
      const Eigen::Vector3d centre = sim.uav_pose(t).position;
      EXPECT_LT(std::abs(p.y() - centre.y()), 0.5 + 0.03) << "t " << t;
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
  }
  ASSERT_GT(hits, 20u);
  EXPECT_GT(y_max - y_min, 1.5);
}

TEST(Simulator, GroundTruthAt100Hz) {
  World world;
  world.uav = bar_uav(0.2, 0.5);
  world.flight = hover_at({5, 0, 1});
  SimulationConfig config = quiet(1.0);
  config.clock_start_s = 50.0;
  const Trajectory gt = Simulator(world, config).ground_truth();
  ASSERT_EQ(gt.size(), 101u);
  EXPECT_NEAR(gt.stamps[1] - gt.stamps[0], 0.01, 1e-12);
  EXPECT_NEAR(gt.stamps[0], 50.0, 1e-12);
  EXPECT_NEAR(gt.positions[7].x(), 5.0, 1e-12);
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Simulator, ByteIdenticalForAnyThreadCount) {
  World world;
  world.scene = sphere_scene(30.0, 0.4);
  world.uav = bar_uav(0.05, 0.6);
  world.flight = Flight({knot(0.0, {6, -2, 0}), knot(1.5, {6, 2, 0.5})});
  SimulationConfig config;
  config.duration_s = 1.5;  // more than one batch of scans
  config.seed = 42;
  const Simulator sim(world, config);
  const fs::path root = fs::path(testing::TempDir()) / "uavtrack-sim-determinism";
  fs::remove_all(root);
  fs::create_directories(root);
  const RecordingMeta meta;
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<std::size_t>(threads));
    write_recording(sim, root / ("t" + std::to_string(threads)), meta);
  }
  std::size_t compared = 0;
  for (const auto& entry : fs::directory_iterator(root / "t1")) {
    const fs::path other = root / "t2" / entry.path().filename();
    ASSERT_TRUE(fs::exists(other)) << other;
    EXPECT_EQ(slurp(entry.path()), slurp(other)) << entry.path().filename();
    ++compared;
  }
  EXPECT_GE(compared, 2u);
  // A different seed changes the noise.
  SimulationConfig reseeded = config;
  reseeded.seed = 43;
  ScanBuffer a, b;
  sim.scan(3, a);
  Simulator(world, reseeded).scan(3, b);
  EXPECT_NE(a.x, b.x);
  fs::remove_all(root);
}

TEST(Simulator, TheRecordingKnowsWhichScansHitTheTarget) {
  World world;
  world.scene = sphere_scene(30.0, 0.4);
  world.uav = bar_uav(0.05, 0.6);
  world.flight = hover_at({6, 0, 0});
  const Simulator sim(world, quiet(0.3));
  const fs::path root = fs::path(testing::TempDir()) / "uavtrack-sim-target-hits";
  fs::remove_all(root);
  const RecordingMeta meta;
  write_recording(sim, root / "with", meta);
  // What the simulator says of each scan, point by point.
  std::vector<TargetHitScan> expected;
  ScanBuffer scan;
  std::vector<std::uint8_t> on_target;
  for (std::size_t k = 0; k < sim.scan_count(); ++k) {
    sim.scan(k, scan, &on_target);
    TargetHitScan row{k, 0, 0, 0};
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (!on_target[i]) continue;
      if (row.points++ == 0) row.first_offset_ns = scan.offset_ns[i];
      row.last_offset_ns = scan.offset_ns[i];
    }
    if (row.points > 0) expected.push_back(row);
  }
  ASSERT_FALSE(expected.empty());
  ASSERT_LT(expected.size(), sim.scan_count());  // the band misses the bar in some scans
  const Recording rec = Recording::open(root / "with");
  ASSERT_TRUE(rec.target_hits().has_value());
  EXPECT_EQ(*rec.target_hits(), expected);
  // The scene alone: nothing to be hit, no file.
  world.uav.reset();
  const Simulator scene_only(world, quiet(0.3));
  write_recording(scene_only, root / "scene", meta);
  EXPECT_FALSE(fs::exists(root / "scene" / "target_hits.csv"));
  EXPECT_FALSE(Recording::open(root / "scene").target_hits().has_value());
  fs::remove_all(root);
}

}  // namespace
}  // namespace uavtrack::sim
