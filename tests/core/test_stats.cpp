// The order statistics every layer shares, against numpy's values.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "uavtrack/core/stats.hpp"

namespace uavtrack {
namespace {

TEST(Median, MiddleValueOrMeanOfTheTwoMiddleValues) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(median({7}), 7);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(Median, InPlaceGivesTheSameValueReorderingItsInput) {
  std::vector<double> values{5, 3, 9, 1, 7, 2};
  EXPECT_DOUBLE_EQ(median_in_place(values), 4);
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(sorted, (std::vector<double>{1, 2, 3, 5, 7, 9}));  // the same values, reordered
  EXPECT_TRUE(std::isnan(median_in_place({})));
}

// numpy.quantile([1, 2, 4, 8], q): linear interpolation between the ranks around q * (n - 1).
TEST(Quantile, InterpolatesLinearlyBetweenRanks) {
  const std::vector<double> sorted{1, 2, 4, 8};
  EXPECT_DOUBLE_EQ(quantile_sorted(sorted, 0.0), 1);
  EXPECT_DOUBLE_EQ(quantile_sorted(sorted, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(quantile_sorted(sorted, 0.5), 3);
  EXPECT_DOUBLE_EQ(quantile_sorted(sorted, 0.95), 7.4);
  EXPECT_DOUBLE_EQ(quantile_sorted(sorted, 1.0), 8);
  EXPECT_DOUBLE_EQ(quantile_sorted(std::vector<double>{5}, 0.99), 5);
  EXPECT_DOUBLE_EQ(quantile_sorted(std::vector<double>{}, 0.5), 0);
}

}  // namespace
}  // namespace uavtrack
