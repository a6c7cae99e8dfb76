#include <gtest/gtest.h>

#include <sstream>

#include "uavtrack/engine/progress.hpp"

namespace uavtrack::engine {
namespace {

TEST(Progress, LinesModePrintsCountsAndAFinalLine) {
  std::ostringstream out;
  {
    Progress p(out, ProgressMode::lines, "accuracy", 3, 1000.0);
    p.advance();
    p.advance(2);
  }
  const std::string text = out.str();
  EXPECT_NE(text.find("accuracy: 3/3 100%"), std::string::npos) << text;
  EXPECT_EQ(text.find('\r'), std::string::npos);
}

TEST(Progress, BarModeRedrawsOneLine) {
  std::ostringstream out;
  Progress p(out, ProgressMode::bar, "sweep", 4);
  p.advance(2);
  p.finish();
  const std::string text = out.str();
  EXPECT_NE(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("2/4"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(Progress, QuietPrintsNothingAndNonTerminalsGetLines) {
  std::ostringstream quiet, automatic;
  {
    Progress p(quiet, ProgressMode::quiet, "x", 2);
    p.advance(2);
  }
  EXPECT_TRUE(quiet.str().empty());
  Progress p(automatic, ProgressMode::automatic, "x", 2);
  EXPECT_EQ(p.mode(), ProgressMode::lines);  // a string stream is no terminal
}

TEST(Progress, PlannedTasksEstimateOnlyOnceOneHasFinished) {
  const std::vector<EtaTask> tasks{{"octomap", 50, true, 50}, {"brute", 2, false, 0.2}};
  std::ostringstream before, after;
  {
    Progress p(before, ProgressMode::lines, "accuracy", 4, 1000.0);
    p.plan_tasks(tasks, 2);
    p.task_started(0);
    p.advance();  // a combination stored, but no task measured: nothing to go by
  }
  EXPECT_NE(before.str().find("1/4  25%"), std::string::npos) << before.str();
  EXPECT_NE(before.str().find("ETA --"), std::string::npos) << before.str();
  {
    Progress p(after, ProgressMode::lines, "accuracy", 4, 1000.0);
    p.plan_tasks(tasks, 2);
    p.task_started(0);
    p.task_finished(0);
    p.advance(3);
  }
  EXPECT_EQ(after.str().find("ETA --"), std::string::npos) << after.str();
  EXPECT_NE(after.str().find("ETA "), std::string::npos) << after.str();
}

TEST(Progress, FormatsDurations) {
  EXPECT_EQ(Progress::format_duration(12.34), "12.3s");
  EXPECT_EQ(Progress::format_duration(65), "1m05s");
  EXPECT_EQ(Progress::format_duration(3700), "1h01m");
}

}  // namespace
}  // namespace uavtrack::engine
