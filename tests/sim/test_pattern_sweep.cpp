// The sweep's angles decide whether a shot is surely in the sky; the decision is exact only if
// they are within error_deg() of beam()'s, wherever in a recording the run starts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "uavtrack/sim/pattern_sweep.hpp"

namespace uavtrack::sim {
namespace {

double worst_error(const HorizonScanPattern& pattern, std::uint64_t first, std::uint64_t count,
                   double& bound) {
  PatternSweep sweep(pattern, first, count);
  bound = sweep.error_deg();
  double worst = 0.0;
  for (std::uint64_t i = first; i < first + count; ++i) {
    double az = 0.0, el = 0.0;
    sweep.next(az, el);
    const Beam b = pattern.beam(i);
    worst = std::max({worst, std::abs(az - b.azimuth_deg), std::abs(el - b.elevation_deg)});
  }
  return worst;
}

TEST(PatternSweep, WithinItsBoundOfTheExactAngles) {
  ScanPatternConfig shifted;
  shifted.phase_offset_s = 0.37;
  shifted.lasers = 4;
  for (const ScanPatternConfig& config : {ScanPatternConfig{}, shifted}) {
    const HorizonScanPattern pattern(config);
    // A scan at the start, one at 90 s (the default recording's end) and runs an hour in.
    for (const std::uint64_t first : {0ull, 21597600ull, 864000000ull + 7}) {
      for (const std::uint64_t count : {2400ull, 24000ull}) {
        double bound = 0.0;
        const double worst = worst_error(pattern, first, count, bound);
        EXPECT_LE(worst, bound) << first << " " << count;
        EXPECT_GT(worst, 0.0);  // not beam()'s bits: what the bound is for
      }
    }
  }
}

TEST(PatternSweep, TheBoundIsFarBelowACullingCell) {
  // A sky decision is given up within error_deg() of a cell's border (1 deg): it must stay rare.
  double bound = 0.0;
  worst_error(HorizonScanPattern(), 21597600, 2400, bound);
  EXPECT_LT(bound, 1e-7);
  EXPECT_GT(bound, 1e-12);
}

}  // namespace
}  // namespace uavtrack::sim
