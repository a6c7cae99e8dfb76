#pragma once
#include <cmath>
// A sweep folder read back for reporting (see engine/store.hpp for the layout).
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/engine/plan.hpp"

namespace uavtrack::report {

struct Series {
  std::vector<double> t, x, y, z;
};

struct RecordingData {
  std::string id, name;
  double duration_s = 0;
  std::size_t scan_count = 0;
  std::uint64_t points = 0;
  Series ground_truth;
};

/// A row of the tables and a line or panel of the figures: a filter, under its tracker profile
/// when profiles were swept (--trackers).
struct TrackerFilter {
  std::string tracker;  // the profile's name; "" without --trackers
  std::string filter;   // "kf", "ekf", "cv", "cv-ekf"
  /// "robust kf" beside "paper kf"; "kf" alone without profiles.
  std::string label() const { return tracker.empty() ? filter : tracker + " " + filter; }
  friend bool operator==(const TrackerFilter&, const TrackerFilter&) = default;
};

struct RunData {
  std::string hash, recording, tracker, filter, mode, backend;  // tracker: as TrackerFilter's
  int scans_per_frame = 0;
  double radius_m = 0;
  double ape_mean = 0, ape_median = 0, ape_rmse = 0, ape_std = 0, ape_max = 0;
  std::size_t matched = 0;
  double coverage = 0, time_to_first_loss_s = -1, detection_rate = 0, points_per_detection = 0;
  double coverage_in_view = NAN, max_reacquire_s = NAN,
         false_track_s = NAN;         // NaN: a run file from before they were
  std::string observability = "fov";  // what coverage_in_view counted: "fov" or "fov+hits"
  std::size_t reacquisitions = 0;     // recorded
  std::size_t loss_events = 0;
  Series estimate;
  std::vector<double> error;  // per frame; NaN without a ground-truth match
  std::vector<bool> detected;
  // The exact-backend shortcut (engine/runner.hpp): frames the run's own backend computed and,
  // of those, compared with brute force; the others are brute force's.
  std::size_t frames = 0, frames_computed = 0, frames_compared = 0;

  TrackerFilter tracker_filter() const { return {tracker, filter}; }
};

struct LatencyData {
  double p50 = 0, p95 = 0, p99 = 0, max = 0;  // seconds
};

struct TimingData {
  std::string recording, mode, backend, filter;
  std::string run;  // the one run an adaptive group timed ("" for a shared window stream)
  int scans_per_frame = 0;
  std::size_t frames = 0;
  LatencyData integrate, search, filter_update, total;
};

/// The radius of a sweep that kept each configuration's own (its manifest's "radii" is
/// empty): it matches every run, since each run's profile fixes its radius.
inline constexpr double kOwnRadius = 0;
bool radius_matches(double run_radius_m, double radius);  // radius is kOwnRadius or equal
std::string radius_text(double radius);  // "radius 0.50 m" or "each profile's radius"

struct SweepData {
  nlohmann::json manifest, info;
  std::vector<TrackerFilter> filters;  // each swept profile's filters side by side
  std::vector<std::string> modes, backends;
  std::vector<int> scans_per_frame;  // the N axis
  std::vector<double> radii;
  double loss_distance_m = 0.5, loss_min_s = 0.5;
  std::vector<RecordingData> recordings;
  std::vector<RunData> runs;  // plan order, finished ones only
  std::size_t missing = 0;
  std::vector<TimingData> timings;

  /// The run of one combination, if finished.
  const RunData* find(const std::string& recording, const TrackerFilter& filter,
                      int scans_per_frame, const std::string& mode, const std::string& backend,
                      double radius) const;
  const TimingData* timing(const std::string& recording, int scans_per_frame,
                           const std::string& mode, const std::string& backend) const;
  /// The latency of a run: its own timing for adaptive integration, its group's otherwise.
  const TimingData* timing_of(const RunData& run) const;
  /// brute when swept, else the first backend: the one accuracy tables and figures use.
  std::string reference_backend() const;
  std::vector<std::string> filter_labels() const;  // TrackerFilter::label() of each
};

SweepData load_sweep(const std::filesystem::path& dir);

}  // namespace uavtrack::report
