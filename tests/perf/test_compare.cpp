// Regression flags: instructions beyond +2 %, significant slowdowns beyond 10 %, and time
// normalised by the reference kernel so a slower machine flags nothing.
#include <gtest/gtest.h>

#include <vector>

#include "uavtrack/perf/compare.hpp"
#include "uavtrack/perf/markdown.hpp"

namespace uavtrack::perf {
namespace {

/// Nine repetitions around `centre` with a +-1 % spread (the same shape every time).
TimeStat nine_around(double centre) {
  std::vector<double> samples;
  for (int k = -4; k <= 4; ++k) samples.push_back(centre * (1 + 0.0025 * k));
  return time_stat(samples);
}

Record run(double bench_ns, double reference_ns, std::uint64_t instructions) {
  Record r;
  r.commit = "0123456789abcdef";
  r.date = "2026-12-13T16:00:00Z";
  r.reference = kReferenceKernel;
  r.times[kReferenceKernel] = nine_around(reference_ns);
  r.times["Search/brute/tumbling/N:10/Q:1"] = nine_around(bench_ns);
  r.instructions["Replay/brute"] = instructions;
  return r;
}

const Delta& delta(const Comparison& c, const std::string& name) {
  for (const Delta& d : c.deltas)
    if (d.name == name) return d;
  throw std::out_of_range(name);
}

TEST(PerfCompare, IdenticalRunsFlagNothing) {
  const Comparison c = compare(run(1000, 500, 1'000'000), run(1000, 500, 1'000'000));
  EXPECT_FALSE(c.regression());
  EXPECT_TRUE(c.normalised);
  const TimeDelta& t = *delta(c, "Search/brute/tumbling/N:10/Q:1").time;
  EXPECT_DOUBLE_EQ(t.ratio, 1);
  ASSERT_TRUE(t.p_value);
  EXPECT_DOUBLE_EQ(*t.p_value, 1);
}

TEST(PerfCompare, InstructionsThreePercentUpFlaggedOnePercentNot) {
  const Record old_run = run(1000, 500, 1'000'000);
  const Comparison up3 = compare(old_run, run(1000, 500, 1'030'000));
  EXPECT_TRUE(delta(up3, "Replay/brute").instructions->regression);
  EXPECT_TRUE(up3.regression());
  const Comparison up1 = compare(old_run, run(1000, 500, 1'010'000));
  EXPECT_FALSE(delta(up1, "Replay/brute").instructions->regression);
  EXPECT_FALSE(up1.regression());
  const Comparison down3 = compare(old_run, run(1000, 500, 970'000));
  EXPECT_TRUE(delta(down3, "Replay/brute").instructions->improvement);
  EXPECT_FALSE(down3.regression());
}

TEST(PerfCompare, SignificantTwentyPercentSlowdownFlagged) {
  const Comparison c = compare(run(1000, 500, 1'000'000), run(1200, 500, 1'000'000));
  const TimeDelta& t = *delta(c, "Search/brute/tumbling/N:10/Q:1").time;
  EXPECT_NEAR(t.ratio, 1.2, 1e-9);
  EXPECT_NEAR(t.normalised_ratio, 1.2, 1e-9);
  ASSERT_TRUE(t.p_value);
  EXPECT_LT(*t.p_value, 0.001);  // 9 vs 9, fully separated
  EXPECT_TRUE(t.regression);
  EXPECT_TRUE(c.regression());
}

TEST(PerfCompare, SlowdownExplainedByTheReferenceKernelNotFlagged) {
  // The whole machine is 20 % slower: benchmark and reference alike.
  const Comparison c = compare(run(1000, 500, 1'000'000), run(1200, 600, 1'000'000));
  EXPECT_NEAR(c.reference_ratio, 1.2, 1e-9);
  const TimeDelta& t = *delta(c, "Search/brute/tumbling/N:10/Q:1").time;
  EXPECT_NEAR(t.ratio, 1.2, 1e-9);
  EXPECT_NEAR(t.normalised_ratio, 1.0, 1e-9);
  EXPECT_FALSE(t.regression);
  EXPECT_FALSE(delta(c, kReferenceKernel).time->regression);  // the yardstick is never flagged
  EXPECT_FALSE(c.regression());
}

TEST(PerfCompare, SlowdownWithoutSignificanceNotFlagged) {
  // 20 % slower medians, but the repetitions overlap completely: the U test cannot tell.
  Record old_run = run(1000, 500, 1'000'000), new_run = run(1200, 500, 1'000'000);
  old_run.times["Search/brute/tumbling/N:10/Q:1"] =
      time_stat({500, 700, 900, 1000, 1000, 1100, 1300, 1500, 1700});
  new_run.times["Search/brute/tumbling/N:10/Q:1"] =
      time_stat({600, 800, 1000, 1150, 1200, 1250, 1400, 1600, 1800});
  const Comparison c = compare(old_run, new_run);  // owns what `t` refers to
  const TimeDelta& t = *delta(c, "Search/brute/tumbling/N:10/Q:1").time;
  EXPECT_GT(t.normalised_ratio, 1.1);
  ASSERT_TRUE(t.p_value);
  EXPECT_GT(*t.p_value, 0.05);
  EXPECT_FALSE(t.regression);
}

TEST(PerfCompare, SmallSignificantSlowdownNotFlagged) {
  // 5 % slower and significant, but under the 10 % threshold.
  const Comparison c = compare(run(1000, 500, 1'000'000), run(1050, 500, 1'000'000));
  const TimeDelta& t = *delta(c, "Search/brute/tumbling/N:10/Q:1").time;
  EXPECT_LT(*t.p_value, 0.05);
  EXPECT_FALSE(t.regression);
}

TEST(PerfCompare, OneRepetitionGetsNoUTestAndNoFlag) {
  Record old_run = run(1000, 500, 1'000'000), new_run = run(2000, 500, 1'000'000);
  old_run.times["Search/brute/tumbling/N:10/Q:1"] = time_stat({1000});
  new_run.times["Search/brute/tumbling/N:10/Q:1"] = time_stat({2000});
  const Comparison c = compare(old_run, new_run);
  const TimeDelta& t = *delta(c, "Search/brute/tumbling/N:10/Q:1").time;
  EXPECT_FALSE(t.p_value);
  EXPECT_FALSE(t.regression);
}

TEST(PerfCompare, NoReferenceMeansRawTimes) {
  Record old_run = run(1000, 500, 1'000'000), new_run = run(1200, 600, 1'000'000);
  new_run.times.erase(kReferenceKernel);
  new_run.reference.clear();
  const Comparison c = compare(old_run, new_run);
  EXPECT_FALSE(c.normalised);
  EXPECT_TRUE(delta(c, "Search/brute/tumbling/N:10/Q:1").time->regression);
  EXPECT_EQ(c.removed, std::vector<std::string>{kReferenceKernel});
}

TEST(PerfCompare, DifferentClocksAreNotCompared) {
  Record old_run = run(1000, 500, 1'000'000), new_run = run(2000, 500, 1'030'000);
  new_run.clock = "real";
  const Comparison c = compare(old_run, new_run);
  EXPECT_FALSE(c.same_clock);
  EXPECT_FALSE(delta(c, "Replay/brute").time);
  EXPECT_TRUE(delta(c, "Replay/brute").instructions->regression);  // counts still are
}

TEST(PerfCompare, TimesOnOtherDataAreNotCompared) {
  // Twice as slow, but on another recording (or none recorded): no verdict either way.
  Record old_run = run(1000, 500, 1'000'000), new_run = run(2000, 500, 1'000'000);
  const std::string name = "Search/brute/tumbling/N:10/Q:1";
  old_run.data[name] = "synthetic";
  new_run.data[name] = "open-field-paper-0123abcd";
  const Comparison c = compare(old_run, new_run);
  EXPECT_FALSE(c.regression());
  EXPECT_EQ(c.other_data, std::vector<std::string>{name});
  EXPECT_FALSE(delta(c, "Replay/brute").time);  // instructions still compared
  EXPECT_TRUE(delta(c, "Replay/brute").instructions);
  EXPECT_NE(format_markdown({old_run, new_run}, {c}, {}).find("other data"), std::string::npos);
  new_run.data[name] = "synthetic";
  EXPECT_TRUE(compare(old_run, new_run).regression());
}

TEST(PerfCompare, MarkdownNamesTheRegression) {
  std::vector<Record> history{run(1000, 500, 1'000'000), run(1000, 500, 1'030'000)};
  Comparison c = compare(history[0], history[1]);
  c.label = "previous";
  c.old_index = 0;
  c.new_index = 1;
  const std::string md = format_markdown(history, {c}, Thresholds{});
  EXPECT_NE(md.find("| Replay/brute | 1,000,000 | 1,030,000 | 1.030 | **REGRESSION** |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("**1 regression(s).**"), std::string::npos) << md;
}

}  // namespace
}  // namespace uavtrack::perf
