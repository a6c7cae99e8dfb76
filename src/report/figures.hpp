#pragma once
// The report's figures, each a PNG in memory with its file name and caption.
#include <optional>
#include <string>
#include <vector>

#include "sweep_data.hpp"

namespace uavtrack::report {

struct Png {
  std::string file;  // relative to the report folder
  std::string title, caption;
  std::vector<unsigned char> bytes;
};

std::string upper(std::string s);  // ASCII: "kf" -> "KF"
std::string run_label(const std::string& filter, int scans);  // "KF I2"

/// APE boxplot like the paper's figure: KF I2..I50, EKF I2..I50, CV ..., one row per mode.
/// `recording` empty: every recording's errors pooled.
Png boxplot_figure(const SweepData& data, const std::string& recording, double radius);
Png trajectory_figure(const SweepData& data, const RunData& run, const RecordingData& recording);
Png error_over_time_figure(const SweepData& data, const RecordingData& recording, double radius);
/// Per-frame latency p50 / p95 / p99 against N per backend (log-log), from the timing pass.
std::optional<Png> latency_figure(const SweepData& data, const std::string& recording);
/// Mean APE of each approximate backend minus the reference backend's, against N.
std::optional<Png> backend_accuracy_figure(const SweepData& data, const std::string& recording,
                                           double radius,
                                           const std::vector<std::string>& approximate);

/// Frame indices where a loss event starts: error above `distance` for longer than `min_s`.
std::vector<std::size_t> loss_starts(const RunData& run, double distance, double min_s);

}  // namespace uavtrack::report
