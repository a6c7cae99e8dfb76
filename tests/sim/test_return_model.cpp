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

ReturnModelConfig strongest() {
  ReturnModelConfig config;
  config.mode = ReturnMode::strongest;
  return config;
}

TEST(ReturnModel, StrongestEchoOfAMixedFootprint) {
  const ReturnModelConfig config = strongest();
  // Two of eight sub-rays on a near bright part, six on a dim wall far behind.
  std::vector<SubHit> hits = {{10.0, 0.8, true}, {10.05, 0.8, true}};
  for (int k = 0; k < 6; ++k) hits.push_back({40.0, 0.3, false});
  Echo echo;
  ASSERT_TRUE(reported_echo(hits, 8, config, echo));
  EXPECT_TRUE(echo.target);  // 0.2 / 100 beats 0.225 / 1600
  EXPECT_NEAR(echo.range, 10.025, 1e-9);
  EXPECT_NEAR(echo.reflectivity, 0.2, 1e-12);  // footprint-averaged
}

// The case that decides how many returns a small UAV gives: a thin dark arm in front of a
// bright wall. Strongest mode reports the wall, first mode the arm (the Livox default).
TEST(ReturnModel, FirstModeReportsTheNearPartialHitThatStrongestLoses) {
  std::vector<SubHit> hits = {{12.0, 0.08, true}, {12.01, 0.08, true}};
  for (int k = 0; k < 6; ++k) hits.push_back({25.0, 0.6, false});
  Echo echo;
  ASSERT_TRUE(reported_echo(hits, 8, strongest(), echo));
  EXPECT_FALSE(echo.target);  // 0.45 / 625 beats 0.02 / 144
  EXPECT_NEAR(echo.range, 25.0, 1e-9);
  ASSERT_TRUE(reported_echo(hits, 8, ReturnModelConfig{}, echo));
  EXPECT_EQ(ReturnModelConfig{}.mode, ReturnMode::first);
  EXPECT_TRUE(echo.target);
  EXPECT_NEAR(echo.range, 12.005, 1e-9);
  EXPECT_NEAR(echo.reflectivity, 0.02, 1e-12);
}

// First means the first DETECTABLE echo: one too weak for its range gives way to the next.
TEST(ReturnModel, FirstModeSkipsANearEchoTooWeakToDetect) {
  std::vector<SubHit> hits = {{40.0, 0.1, true}};  // 1.25 % effective: undetectable at 40 m
  for (int k = 0; k < 7; ++k) hits.push_back({60.0, 0.5, false});
  Echo echo;
  ASSERT_TRUE(reported_echo(hits, 8, ReturnModelConfig{}, echo));
  EXPECT_FALSE(echo.target);
  EXPECT_NEAR(echo.range, 60.0, 1e-9);
}

TEST(ReturnModel, PartialHitTooWeakForItsRange) {
  const ReturnModelConfig config;
  // One sub-ray in eight on a 10 % surface: 1.25 % effective reaches 90 m x sqrt(0.0125 / 0.1)
  // = 31.82 m (below 10 % the published range scales with the square root): just inside
  // returns, just beyond does not.
  std::vector<SubHit> near = {{31.8, 0.1, true}};
  std::vector<SubHit> far = {{31.85, 0.1, true}};
  Echo echo;
  EXPECT_TRUE(reported_echo(near, 8, config, echo));
  EXPECT_FALSE(reported_echo(far, 8, config, echo));
  std::vector<SubHit> whole(8, SubHit{40.0, 0.1, true});
  EXPECT_TRUE(reported_echo(whole, 8, config, echo));
}

TEST(ReturnModel, MinimumRange) {
  std::vector<SubHit> hits = {{0.3, 0.8, false}};
  Echo echo;
  EXPECT_FALSE(reported_echo(hits, 1, ReturnModelConfig{}, echo));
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
