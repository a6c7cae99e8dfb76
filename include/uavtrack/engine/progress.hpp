#pragma once
// Progress of a long sweep: a redrawn bar with ETA on a terminal, a plain line every few
// seconds otherwise (logs of a cluster job), nothing with --quiet. Thread-safe.
#include <chrono>
#include <cstddef>
#include <iosfwd>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "uavtrack/engine/eta.hpp"

namespace uavtrack::engine {

enum class ProgressMode { automatic, bar, lines, quiet };

class Progress {
 public:
  /// automatic: bar when `out` is stderr/stdout on a terminal, else lines.
  Progress(std::ostream& out, ProgressMode mode, std::string label, std::size_t total,
           double line_period_s = 5.0);
  ~Progress();

  void set_label(std::string label, std::size_t total);  // a new phase
  void advance(std::size_t done = 1);
  /// The phase's tasks, in queue order: the ETA then comes from their measured durations
  /// (TaskEta) instead of the share of units done. Until then, and without it, from the share.
  void plan_tasks(std::vector<EtaTask> tasks, int threads);
  void task_started(std::size_t task);
  void task_finished(std::size_t task);
  void finish();  // final line (a bar ends with a newline)

  ProgressMode mode() const { return mode_; }
  /// "1m05s", "12.3s": for ETA and summaries.
  static std::string format_duration(double seconds);

 private:
  void draw(bool force);
  std::string eta(double elapsed_s) const;
  using Clock = std::chrono::steady_clock;
  double seconds_since_start() const;

  std::ostream& out_;
  ProgressMode mode_;
  std::string label_;
  std::size_t total_ = 0, done_ = 0, drawn_ = static_cast<std::size_t>(-1);
  double line_period_s_;
  Clock::time_point start_, last_draw_;
  bool finished_ = false;
  std::unique_ptr<TaskEta> tasks_;
  std::mutex mutex_;
};

}  // namespace uavtrack::engine
