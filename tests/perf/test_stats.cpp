// The Mann-Whitney U test against published values and brute-force enumeration.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "uavtrack/perf/stats.hpp"

namespace uavtrack::perf {
namespace {

TEST(PerfStats, MedianAbsoluteDeviation) {
  // |x - 3| = 2 1 0 1 7 -> median 1
  EXPECT_DOUBLE_EQ(median_absolute_deviation({1, 2, 3, 4, 10}), 1);
}

TEST(PerfStats, TimeStatRoundsSamplesButNotTheMedian) {
  const TimeStat s = time_stat({1234567.89, 1234501.0, 1000.0});
  EXPECT_DOUBLE_EQ(s.median_ns, 1234501.0);
  EXPECT_EQ(s.samples_ns, (std::vector<double>{1234600, 1234500, 1000}));
}

// scipy.stats.mannwhitneyu's documentation example (males vs females, U = 17): exact p 1/9.
TEST(PerfStats, UTestExactMatchesScipyDocumentation) {
  const std::vector<double> males{19, 22, 16, 29, 24}, females{20, 11, 17, 12};
  const auto t = mann_whitney_u(males, females);
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->exact);
  EXPECT_DOUBLE_EQ(t->u, 17);
  EXPECT_NEAR(t->p_value, 0.1111111111111111, 1e-12);
}

// Fully separated samples of 5: only 2 of the C(10, 5) = 252 orderings are as extreme.
TEST(PerfStats, UTestExactSeparated) {
  const std::vector<double> a{1, 2, 3, 4, 5}, b{6, 7, 8, 9, 10};
  const auto t = mann_whitney_u(a, b);
  ASSERT_TRUE(t);
  EXPECT_DOUBLE_EQ(t->u, 0);
  EXPECT_NEAR(t->p_value, 2.0 / 252.0, 1e-12);
  EXPECT_NEAR(mann_whitney_u(b, a)->p_value, 2.0 / 252.0, 1e-12);
}

// compare.py's own test data (BM_Two: [9, 8] vs [10, 7]): U equals its mean, so scipy >= 1.7
// answers 1 (older scipy's asymptotic formula printed 0.6985 there).
TEST(PerfStats, UTestAtTheMeanIsOne) {
  const std::vector<double> a{9, 8}, b{10, 7};
  EXPECT_DOUBLE_EQ(mann_whitney_u(a, b)->p_value, 1.0);
}

// Both samples above 8 values: the normal approximation with continuity correction,
// z = (81 - 40.5 - 0.5) / sqrt(9 * 9 * 19 / 12), p = erfc(z / sqrt 2) = 0.000412294802.
TEST(PerfStats, UTestAsymptoticNineVersusNine) {
  std::vector<double> a(9), b(9);
  std::iota(a.begin(), a.end(), 0.0);
  std::iota(b.begin(), b.end(), 9.0);
  const auto t = mann_whitney_u(a, b);
  ASSERT_TRUE(t);
  EXPECT_FALSE(t->exact);
  EXPECT_NEAR(t->p_value, 0.0004122948020616911, 1e-12);
}

// Ties force the normal approximation with the tie correction (scipy.stats.mannwhitneyu's
// method="asymptotic", use_continuity=True), derived here by hand. N = 19; the tied values are
// 2 (a twice, b once: t = 3), 3 (a once, b twice: t = 3) and 4 (t = 2), so the tie term is
// sum(t^3 - t) = 24 + 24 + 6 = 54. U1 = 26.5 (pairs with a > b, ties a half), mean 45,
// sigma = sqrt(90/12 * (20 - 54/342)) = 12.1990077, z = (18.5 - 0.5) / sigma = 1.4755298,
// p = erfc(z / sqrt 2) = 0.14007015006573514. The same with Python's standard library alone:
//   python3 -c "import math, collections; a=[1,2,2,3,4,5,6,7,8,9]; b=[2,3,3,4,10,11,12,13,14];
//     u=sum((x>y)+0.5*(x==y) for x in a for y in b); c=collections.Counter(a+b);
//     s=math.sqrt(90/12*(20-sum(t**3-t for t in c.values())/342));
//     print(u, math.erfc((abs(u-45)-0.5)/s/math.sqrt(2)))"    -> 26.5 0.14007015006573514
// (a tie term of 42, one group too few, would give 0.1404205: outside the tolerance).
TEST(PerfStats, UTestAsymptoticWithTies) {
  const std::vector<double> a{1, 2, 2, 3, 4, 5, 6, 7, 8, 9}, b{2, 3, 3, 4, 10, 11, 12, 13, 14};
  const auto t = mann_whitney_u(a, b);
  ASSERT_TRUE(t);
  EXPECT_FALSE(t->exact);
  EXPECT_DOUBLE_EQ(t->u, 26.5);
  EXPECT_NEAR(t->p_value, 0.14007015006573514, 1e-12);
}

// The exact distribution for unequal sizes (3 vs 12) against enumerating all C(15, 3) subsets.
TEST(PerfStats, UTestExactAgreesWithEnumeration) {
  const std::vector<double> a{2.5, 7.5, 11.5};
  std::vector<double> b(12);
  std::iota(b.begin(), b.end(), 0.0);
  double u1 = 0;  // pairs where the value of a is the larger
  for (double x : a)
    u1 += static_cast<double>(std::count_if(b.begin(), b.end(), [x](double y) { return y < x; }));
  ASSERT_EQ(u1, 3 + 8 + 12);
  const double u = std::max(u1, 36 - u1);
  int extreme = 0, total = 0;
  for (int i = 0; i < 15; ++i)
    for (int j = i + 1; j < 15; ++j)
      for (int k = j + 1; k < 15; ++k) {
        const double subset_u = (i + j + k + 3) - 6;  // rank sum - n(n+1)/2
        extreme += subset_u >= u ? 1 : 0;
        ++total;
      }
  const auto t = mann_whitney_u(a, b);
  ASSERT_TRUE(t);
  EXPECT_TRUE(t->exact);
  EXPECT_DOUBLE_EQ(t->u, u1);
  EXPECT_NEAR(t->p_value, std::min(1.0, 2.0 * extreme / total), 1e-12);
  EXPECT_NEAR(mann_whitney_u(b, a)->p_value, t->p_value, 1e-12);
}

TEST(PerfStats, UTestNeedsValuesOnBothSides) {
  const std::vector<double> a{1, 2}, none;
  EXPECT_FALSE(mann_whitney_u(a, none));
  const std::vector<double> same{3, 3, 3}, also_same{3, 3, 3};
  EXPECT_DOUBLE_EQ(mann_whitney_u(same, also_same)->p_value, 1.0);
}

}  // namespace
}  // namespace uavtrack::perf
