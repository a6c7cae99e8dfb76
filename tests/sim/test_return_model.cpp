#include <gtest/gtest.h>

#include "uavtrack/sim/random.hpp"
#include "uavtrack/sim/return_model.hpp"

namespace uavtrack::sim {
namespace {

TEST(ReturnModel, MaximumRangeByReflectivity) {
  EXPECT_NEAR(max_range_for_reflectivity(0.10), 90.0, 1e-9);
  EXPECT_NEAR(max_range_for_reflectivity(0.20), 130.0, 1e-9);
  EXPECT_NEAR(max_range_for_reflectivity(0.80), 260.0, 1e-9);
  EXPECT_NEAR(max_range_for_reflectivity(0.50), 195.0, 1e-9);  // interpolated
  EXPECT_NEAR(max_range_for_reflectivity(0.025), 45.0, 1e-9);  // sqrt law below 10 %
  EXPECT_EQ(max_range_for_reflectivity(0.0), 0.0);
  double last = 0.0;
  for (double r = 0.01; r <= 1.0; r += 0.01) {
    EXPECT_GT(max_range_for_reflectivity(r), last);
    last = max_range_for_reflectivity(r);
  }
}

TEST(ReturnModel, ReflectivityByte) {
  EXPECT_EQ(reflectivity_byte(0.0), 0);
  EXPECT_EQ(reflectivity_byte(1.0), 150);
  EXPECT_EQ(reflectivity_byte(2.0), 150);
}

TEST(ReturnModel, StrongestEchoOfAMixedFootprint) {
  const ReturnModelConfig config;
  // Two of eight sub-rays on a near bright part, six on a dim wall far behind.
  std::vector<SubHit> hits = {{10.0, 0.8, true}, {10.05, 0.8, true}};
  for (int k = 0; k < 6; ++k) hits.push_back({40.0, 0.3, false});
  Echo echo;
  ASSERT_TRUE(strongest_echo(hits, 8, config, echo));
  EXPECT_TRUE(echo.target);  // 0.2 / 100 beats 0.225 / 1600
  EXPECT_NEAR(echo.range, 10.025, 1e-9);
  EXPECT_NEAR(echo.reflectivity, 0.2, 1e-12);  // footprint-averaged
}

TEST(ReturnModel, PartialHitTooWeakForItsRange) {
  const ReturnModelConfig config;
  // One sub-ray in eight on a 10 % surface: 1.25 % effective reaches 90 m x sqrt(0.0125 / 0.1)
  // = 31.82 m (below 10 % the published range scales with the square root): just inside
  // returns, just beyond does not.
  std::vector<SubHit> near = {{31.8, 0.1, true}};
  std::vector<SubHit> far = {{31.85, 0.1, true}};
  Echo echo;
  EXPECT_TRUE(strongest_echo(near, 8, config, echo));
  EXPECT_FALSE(strongest_echo(far, 8, config, echo));
  std::vector<SubHit> whole(8, SubHit{40.0, 0.1, true});
  EXPECT_TRUE(strongest_echo(whole, 8, config, echo));
}

TEST(ReturnModel, MinimumRange) {
  std::vector<SubHit> hits = {{0.3, 0.8, false}};
  Echo echo;
  EXPECT_FALSE(strongest_echo(hits, 1, ReturnModelConfig{}, echo));
}

TEST(PointRandom, CounterBasedAndWellSpread) {
  const PointRandom a(7, 123), b(7, 123), c(7, 124), d(8, 123);
  EXPECT_EQ(a.bits(3), b.bits(3));
  EXPECT_NE(a.bits(3), c.bits(3));
  EXPECT_NE(a.bits(3), d.bits(3));
  double sum = 0.0, sum2 = 0.0;
  constexpr int kN = 20000;
  for (int i = 0; i < kN; ++i) {
    const double x = PointRandom(1, static_cast<std::uint64_t>(i)).normal(0);
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.03);
  EXPECT_NEAR(sum2 / kN, 1.0, 0.05);
}

}  // namespace
}  // namespace uavtrack::sim
