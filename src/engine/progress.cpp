#include "uavtrack/engine/progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace uavtrack::engine {
namespace {

ProgressMode resolve(std::ostream& out, ProgressMode mode) {
  if (mode != ProgressMode::automatic) return mode;
  const int fd = &out == &std::cout ? 1 : (&out == &std::cerr || &out == &std::clog) ? 2 : -1;
  return fd >= 0 && ::isatty(fd) ? ProgressMode::bar : ProgressMode::lines;
}

}  // namespace

Progress::Progress(std::ostream& out, ProgressMode mode, std::string label, std::size_t total,
                   double line_period_s)
    : out_(out),
      mode_(resolve(out, mode)),
      label_(std::move(label)),
      total_(total),
      line_period_s_(line_period_s),
      start_(Clock::now()),
      last_draw_(start_) {}

Progress::~Progress() {
  finish();
}

void Progress::set_label(std::string label, std::size_t total) {
  std::lock_guard lock(mutex_);
  if (mode_ == ProgressMode::bar && !finished_ && done_ > 0) out_ << "\n";
  label_ = std::move(label);
  total_ = total;
  done_ = 0;
  drawn_ = static_cast<std::size_t>(-1);
  finished_ = false;
  tasks_.reset();
  start_ = last_draw_ = Clock::now();
}

void Progress::plan_tasks(std::vector<EtaTask> tasks, int threads) {
  std::lock_guard lock(mutex_);
  tasks_ = std::make_unique<TaskEta>(std::move(tasks), threads);
}

void Progress::task_started(std::size_t task) {
  std::lock_guard lock(mutex_);
  if (tasks_) tasks_->started(task, seconds_since_start());
}

void Progress::task_finished(std::size_t task) {
  std::lock_guard lock(mutex_);
  if (tasks_) tasks_->finished(task, seconds_since_start());
}

double Progress::seconds_since_start() const {
  return std::chrono::duration<double>(Clock::now() - start_).count();
}

std::string Progress::eta(double elapsed_s) const {
  if (done_ >= total_) return "done";
  if (tasks_) {
    const auto remaining = tasks_->remaining_s(elapsed_s);
    return remaining ? format_duration(*remaining) : "--";
  }
  if (done_ == 0) return "--";
  const double share = static_cast<double>(done_) / static_cast<double>(total_);
  return format_duration(elapsed_s * (1 - share) / share);
}

std::string Progress::format_duration(double s) {
  char buffer[32];
  if (s < 60)
    std::snprintf(buffer, sizeof buffer, "%.1fs", s);
  else if (s < 3600)
    std::snprintf(buffer, sizeof buffer, "%dm%02ds", static_cast<int>(s) / 60,
                  static_cast<int>(s) % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%dh%02dm", static_cast<int>(s) / 3600,
                  static_cast<int>(s) % 3600 / 60);
  return buffer;
}

void Progress::advance(std::size_t done) {
  std::lock_guard lock(mutex_);
  done_ += done;
  draw(false);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  draw(true);
  if (mode_ == ProgressMode::bar) out_ << "\n";
  out_.flush();
  finished_ = true;
}

void Progress::draw(bool force) {
  if (mode_ == ProgressMode::quiet) return;
  const auto now = Clock::now();
  const double since_draw = std::chrono::duration<double>(now - last_draw_).count();
  const double period = mode_ == ProgressMode::bar ? 0.1 : line_period_s_;
  if (!force && since_draw < period && done_ < total_) return;
  if (mode_ == ProgressMode::lines && done_ == drawn_) return;  // nothing new to say
  drawn_ = done_;
  last_draw_ = now;
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double share = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  char counts[96];
  std::snprintf(counts, sizeof counts, "%zu/%zu %3.0f%%  %s elapsed, ETA %s", done_, total_,
                share * 100, format_duration(elapsed).c_str(), eta(elapsed).c_str());
  if (mode_ == ProgressMode::bar) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(share * kWidth);
    out_ << "\r" << label_ << " [" << std::string(filled, '#') << std::string(kWidth - filled, '.')
         << "] " << counts << "\x1b[K" << std::flush;
  } else {
    out_ << label_ << ": " << counts << "\n" << std::flush;
  }
}

}  // namespace uavtrack::engine
