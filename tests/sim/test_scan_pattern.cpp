// The scan pattern against the real Horizon's table (../shared/data/livox-horizon.md), with the
// tolerances of issue 3.
#include <gtest/gtest.h>

#include <cmath>

#include "uavtrack/sim/pattern_stats.hpp"
#include "uavtrack/sim/scan_pattern.hpp"

namespace uavtrack::sim {
namespace {

const PatternStats& half_second() {
  static const PatternStats stats = [] {
    const auto beams = HorizonScanPattern().beams(0.0, 0.5);
    return pattern_statistics(beams);
  }();
  return stats;
}

TEST(ScanPattern, PointRateAndTiming) {
  const HorizonScanPattern pattern;
  EXPECT_NEAR(half_second().point_rate_hz, 240000.0, 1.0);
  EXPECT_EQ(half_second().points, 120000u);
  EXPECT_NEAR(pattern.time_s(1) * 1e6, 4.1667, 1e-3);
  EXPECT_EQ(pattern.index_at(0.01), 2400u);
  // Lasers fired in turn: the index cycles through them.
  for (std::uint64_t i = 0; i < 12; ++i) EXPECT_EQ(pattern.beam(i).laser, static_cast<int>(i % 6));
}

TEST(ScanPattern, ExtentsMatchRealFrames) {
  const PatternStats& s = half_second();
  EXPECT_NEAR(s.azimuth_min_deg, -41.0, 0.5);
  EXPECT_NEAR(s.azimuth_max_deg, 41.0, 0.5);
  EXPECT_NEAR(s.elevation_min_deg, -14.0, 0.5);
  EXPECT_NEAR(s.elevation_max_deg, 14.0, 0.5);
}

TEST(ScanPattern, LaserStackBottomToTop) {
  const PatternStats& s = half_second();
  EXPECT_TRUE(s.fired_bottom_to_top);
  for (int l = 0; l < 6; ++l)
    EXPECT_NEAR(s.laser_offsets_deg[static_cast<std::size_t>(l)], 0.89 * l, 0.05) << "laser " << l;
}

TEST(ScanPattern, AngularSteps) {
  const PatternStats& s = half_second();
  EXPECT_NEAR(s.consecutive_step_median_deg, 0.90, 0.09);
  // 0.39 to 0.42 measured; 10 % around the middle of that range.
  EXPECT_NEAR(s.same_laser_step_median_deg, 0.405, 0.0405);
}

TEST(ScanPattern, FlatLoops) {
  const PatternStats& s = half_second();
  EXPECT_GE(s.loop_width_deg, 55.0);
  EXPECT_LE(s.loop_width_deg, 60.0);
  EXPECT_NEAR(s.half_loop_ms, 4.1, 0.2);
  EXPECT_NEAR(s.half_loop_points, 990.0, 50.0);
}

TEST(ScanPattern, TenMillisecondBandWanders) {
  const PatternStats& s = half_second();
  EXPECT_EQ(s.scan_count, 50u);
  EXPECT_NEAR(s.band_width_deg, 59.0, 1.5);
  EXPECT_NEAR(s.band_height_deg, 9.5, 1.0);
  // Over the whole elevation range, about +-10 deg of azimuth.
  EXPECT_LT(s.band_centre_el_min_deg, -8.0);
  EXPECT_GT(s.band_centre_el_max_deg, 8.0);
  EXPECT_NEAR(s.band_centre_az_min_deg, -10.0, 2.5);
  EXPECT_NEAR(s.band_centre_az_max_deg, 10.0, 2.5);
  EXPECT_GE(s.band_return_ms, 80.0);
  EXPECT_LE(s.band_return_ms, 100.0);
}

TEST(ScanPattern, CoverageGrowsTowardTheWholeFieldOfView) {
  const HorizonScanPattern pattern;
  // Anywhere in the stream, not only at its start: the pattern never repeats.
  for (double start : {0.0, 0.37, 2.11, 47.5}) {
    const auto beams = pattern.beams(start, 0.5);
    const PatternStats s = pattern_statistics(beams);
    EXPECT_GE(s.coverage_100ms, 0.80) << "start " << start;
    EXPECT_LE(s.coverage_100ms, 0.90) << "start " << start;
    EXPECT_GE(s.coverage, 0.95) << "start " << start;
    // And the first 10 ms see only a band.
    EXPECT_LT(coverage(std::span<const Beam>(beams).subspan(0, 2400)), 0.2);
  }
}

TEST(ScanPattern, NotARepeatingPattern) {
  const HorizonScanPattern pattern;
  // The band comes back every ~90 ms, but its lines land elsewhere: two passes together
  // cover clearly more than one.
  const auto first = pattern.beams(0.0, 0.09);
  const auto both = pattern.beams(0.0, 0.18);
  EXPECT_GT(coverage(both), coverage(first) + 0.05);
}

TEST(ScanPattern, BeamsArePureFunctionsOfTheIndex) {
  const HorizonScanPattern pattern;
  const Beam late = pattern.beam(12'345'678);
  pattern.beam(3);
  const Beam again = pattern.beam(12'345'678);
  EXPECT_EQ(late.azimuth_deg, again.azimuth_deg);
  EXPECT_EQ(late.elevation_deg, again.elevation_deg);
  const Eigen::Vector3d d = direction_from_angles(30.0, 10.0);
  EXPECT_NEAR(d.norm(), 1.0, 1e-12);
  EXPECT_GT(d.y(), 0.0);  // positive azimuth is to the left (y)
  EXPECT_GT(d.z(), 0.0);
}

TEST(PatternStats, TableNamesEveryRow) {
  const std::string table = format_pattern_stats(half_second());
  for (const char* row :
       {"azimuth extent", "elevation extent", "laser stack", "consecutive-point", "same-laser",
        "loop width", "band width", "band centre", "returns after", "coverage"})
    EXPECT_NE(table.find(row), std::string::npos) << row;
}

TEST(PatternStats, EmptyAndTinySpans) {
  EXPECT_EQ(pattern_statistics({}).points, 0u);
  const auto beams = HorizonScanPattern().beams(0.0, 0.002);
  const PatternStats s = pattern_statistics(beams);
  EXPECT_EQ(s.scan_count, 0u);
  EXPECT_TRUE(std::isnan(s.coverage_100ms));
}

}  // namespace
}  // namespace uavtrack::sim
