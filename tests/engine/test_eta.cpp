// TaskEta against a played-out schedule: tasks queued costliest first, taken in order by two
// threads, each lasting a backend-dependent multiple of the scheduler's guess (which knows N and
// the mode but not the backend), as in the sweep's accuracy pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>

#include "uavtrack/engine/eta.hpp"

namespace uavtrack::engine {
namespace {

struct Event {
  double at;
  std::size_t task;
  bool finish;
};

// The paper's grid: 3 backends x N x both modes, queued by prior, costliest first.
std::vector<EtaTask> grid() {
  std::vector<EtaTask> tasks;
  for (const char* backend : {"brute+exact", "octomap", "pcl-voxelgrid"})
    for (int n : {2, 5, 10, 20, 50})
      for (bool sliding : {false, true})
        tasks.push_back({backend, n, sliding,
                         (sliding ? n : 1.0) * (std::string(backend) == "brute+exact" ? 0.5 : 1)});
  std::stable_sort(tasks.begin(), tasks.end(),
                   [](const EtaTask& a, const EtaTask& b) { return a.prior > b.prior; });
  return tasks;
}

// Real seconds per unit of the guess, which misses the backend's speed...
double backend_factor(const EtaTask& t) {
  static const std::map<std::string, double> factor{
      {"brute+exact", 0.4}, {"octomap", 3.0}, {"pcl-voxelgrid", 1.5}};
  return factor.at(t.backend) * t.prior;
}
// ... and every task by up to 20 % (fixed, not random: the test is deterministic).
double truth(const EtaTask& t) {
  return backend_factor(t) * (1 + 0.2 * std::sin(3.0 * t.scans_per_frame + (t.sliding ? 7 : 0) +
                                                 static_cast<double>(t.backend.size())));
}

// Starts and finishes of the queue worked in order by `threads` threads.
std::vector<Event> schedule(const std::vector<EtaTask>& tasks, int threads,
                            double (*duration)(const EtaTask&) = truth) {
  std::vector<double> free_at(static_cast<std::size_t>(threads), 0.0);
  std::vector<Event> events;
  for (std::size_t k = 0; k < tasks.size(); ++k) {
    auto first = std::min_element(free_at.begin(), free_at.end());
    events.push_back({*first, k, false});
    *first += duration(tasks[k]);
    events.push_back({*first, k, true});
  }
  std::stable_sort(events.begin(), events.end(), [](const Event& a, const Event& b) {
    return a.at < b.at || (a.at == b.at && a.finish && !b.finish);
  });
  return events;
}

// Feeds the events to `eta`; `on_finish(event)` after each finish, until it returns false.
void replay(const std::vector<Event>& events, TaskEta& eta,
            const std::function<bool(const Event&)>& on_finish) {
  for (const Event& e : events) {
    if (!e.finish) {
      eta.started(e.task, e.at);
      continue;
    }
    eta.finished(e.task, e.at);
    if (!on_finish(e)) return;
  }
}

TEST(TaskEta, NothingFinishedMeansNoEstimate) {
  TaskEta eta(grid(), 2);
  EXPECT_FALSE(eta.remaining_s(0));
  eta.started(0, 0);
  EXPECT_FALSE(eta.remaining_s(5));
}

TEST(TaskEta, FarCloserThanARateOverFinishedTasks) {
  const auto tasks = grid();
  const auto events = schedule(tasks, 2);
  const double end = events.back().at;
  TaskEta eta(tasks, 2);
  std::map<std::string, bool> measured;  // backends with a finished task
  std::size_t done = 0, checked = 0;
  replay(events, eta, [&](const Event& e) {
    measured[tasks[e.task].backend] = true;
    ++done;
    const double left = end - e.at;
    if (left < 0.1 * end) return false;  // the tail: a few seconds either way
    const double rate = e.at * static_cast<double>(tasks.size() - done) / static_cast<double>(done);
    const double ratio = *eta.remaining_s(e.at) / left;
    EXPECT_GT(rate / left, 5.0) << "after " << done << " tasks the plain rate overshoots";
    if (measured.size() < 3) {
      EXPECT_GT(ratio, 0.4) << "after " << done << " tasks";
      EXPECT_LT(ratio, 2.5) << "after " << done << " tasks";
    } else {
      EXPECT_NEAR(ratio, 1, 0.25) << "after " << done << " tasks";
    }
    ++checked;
    return true;
  });
  EXPECT_GE(checked, 5u);
}

TEST(TaskEta, ExactOnceEveryBackendHasBeenMeasured) {
  // Durations proportional to the guess within a backend: once each backend finished a task,
  // the played-out queue is the real one.
  const auto tasks = grid();
  TaskEta eta(tasks, 2);
  const auto events = schedule(tasks, 2, backend_factor);
  const double end = events.back().at;
  std::map<std::string, bool> seen;
  std::size_t compared = 0;
  replay(events, eta, [&](const Event& e) {
    seen[tasks[e.task].backend] = true;
    if (seen.size() < 3) return true;
    EXPECT_NEAR(*eta.remaining_s(e.at), end - e.at, 1e-9 * end);
    ++compared;
    return true;
  });
  EXPECT_GT(compared, tasks.size() / 2);
}

TEST(TaskEta, AnUnmeasuredKindBorrowsItsBackendsRateFirst) {
  std::vector<EtaTask> tasks{
      {"octomap", 50, true, 50}, {"brute", 50, true, 10}, {"octomap", 10, true, 10}};
  TaskEta eta(tasks, 1);
  eta.started(0, 0);
  eta.finished(0, 100);  // octomap: 2 s per unit of prior
  eta.started(1, 100);
  eta.finished(1, 101);  // brute: 0.1 s per unit
  EXPECT_DOUBLE_EQ(eta.estimate_s(2), 20);
  EXPECT_DOUBLE_EQ(*eta.remaining_s(101), 20);
}

}  // namespace
}  // namespace uavtrack::engine
