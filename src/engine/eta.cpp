#include "uavtrack/engine/eta.hpp"

#include <algorithm>
#include <functional>
#include <queue>

namespace uavtrack::engine {

TaskEta::TaskEta(std::vector<EtaTask> tasks, int threads)
    : tasks_(std::move(tasks)), state_(tasks_.size()), threads_(std::max(threads, 1)) {}

void TaskEta::started(std::size_t task, double now_s) {
  state_.at(task).start = now_s;
  next_ = std::max(next_, task + 1);
}

void TaskEta::finished(std::size_t task, double now_s) {
  State& s = state_.at(task);
  if (!s.start) started(task, now_s);
  s.end = now_s;
}

double TaskEta::estimate_s(std::size_t task) const {
  const EtaTask& t = tasks_.at(task);
  // Seconds per unit of prior over the finished tasks that `like` accepts.
  auto rate = [&](const std::function<bool(const EtaTask&)>& like) -> std::optional<double> {
    double seconds = 0, prior = 0;
    for (std::size_t k = 0; k < tasks_.size(); ++k) {
      if (!state_[k].end || !like(tasks_[k])) continue;
      seconds += *state_[k].end - *state_[k].start;
      prior += tasks_[k].prior;
    }
    if (prior <= 0) return std::nullopt;
    return seconds / prior;
  };
  const auto same_kind = rate([&](const EtaTask& o) {
    return o.backend == t.backend && o.scans_per_frame == t.scans_per_frame &&
           o.sliding == t.sliding;
  });
  if (same_kind) return *same_kind * t.prior;
  for (const auto& like : std::vector<std::function<bool(const EtaTask&)>>{
           [&](const EtaTask& o) { return o.backend == t.backend; },
           [&](const EtaTask& o) {
             return o.scans_per_frame == t.scans_per_frame && o.sliding == t.sliding;
           },
           [](const EtaTask&) { return true; }})
    if (const auto r = rate(like)) return *r * t.prior;
  return 0;
}

std::optional<double> TaskEta::remaining_s(double now_s) const {
  if (std::none_of(state_.begin(), state_.end(), [](const State& s) { return s.end.has_value(); }))
    return std::nullopt;
  // When each thread is free again: the running tasks' remaining estimates, then the queue
  // taken in order by whichever thread frees first (what the runner's shared counter does).
  std::priority_queue<double, std::vector<double>, std::greater<>> free_at;
  for (std::size_t k = 0; k < next_; ++k)
    if (state_[k].start && !state_[k].end)
      free_at.push(std::max(estimate_s(k) - (now_s - *state_[k].start), 0.0));
  while (free_at.size() < static_cast<std::size_t>(threads_)) free_at.push(0);
  double last = 0;
  for (std::size_t k = next_; k < tasks_.size(); ++k) {
    const double end = free_at.top() + estimate_s(k);
    free_at.pop();
    free_at.push(end);
  }
  while (!free_at.empty()) {
    last = std::max(last, free_at.top());
    free_at.pop();
  }
  return last;
}

}  // namespace uavtrack::engine
