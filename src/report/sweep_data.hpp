#pragma once
// A sweep folder read back for reporting (see engine/store.hpp for the layout).
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/engine/plan.hpp"
#include "uavtrack/eval/evaluation.hpp"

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
  // From the recording's metadata (recordings/<id>.json): the target's model ("holybro-x500")
  // and the simulated scene ("mocap-hall"; "" for an import): what the dataset tables group by.
  std::string target, scene;
  // The sensor model ("livox-horizon"), whether it is an approximation of the real one, and the
  // flight (trajectory, scene and target: "" for an import): the sensor comparison's keys.
  std::string sensor{}, flight{};
  bool sensor_approximate = false;
  // The returns on the target of each scan with any (simulated recordings: target_hits.csv),
  // the first scan's time and the sensor's position in the world: the points on the target per
  // frame against range (target_points.hpp). Absent for an import or an older sweep folder.
  bool has_target_points = false;
  double first_scan_s = 0, scan_period_s = 0;
  std::array<double, 3> sensor_position{};
  std::vector<std::uint64_t> hit_scans{};
  std::vector<std::uint32_t> hit_points{};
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

/// Coverage while observable, its longest re-acquisition and its false-track time NaN: what a
/// run file from before they were recorded shows.
TrackQuality unrecorded_quality();

struct RunData {
  std::string hash, recording, tracker, filter, mode, backend;  // tracker: as TrackerFilter's
  ScanCount scans_per_frame;
  double radius_m = 0;
  ApeFigures ape;  // the run file's, by their field lists
  TrackQuality quality = unrecorded_quality();
  Series estimate;
  std::vector<double> error;  // per frame; NaN without a ground-truth match
  std::vector<bool> detected;
  // The exact-backend shortcut (engine/runner.hpp): frames the run's own backend computed and,
  // of those, compared with brute force; the others are brute force's.
  std::size_t frames = 0, frames_computed = 0, frames_compared = 0;

  TrackerFilter tracker_filter() const { return {tracker, filter}; }
};

struct TimingData {
  std::string recording, mode, backend, filter;
  std::string run;  // the one run an adaptive group timed ("" for a shared window stream)
  ScanCount scans_per_frame;
  std::size_t frames = 0;
  LatencyStats latency;
};

/// One run of an all-targets sweep (engine SweepSpec::all_targets): every target tracked at
/// once; its headline multi-target figures (the run file's "summary", MOTP from its CLEAR
/// metrics: TrackEval's mean similarity of the matches, not metres).
struct AllTargetsRunData {
  std::string hash, recording, recording_name, tracker, filter, mode;
  ScanCount scans_per_frame;
  double mota = 0, motp = 0, idf1 = 0, hota = 0, det_a = 0, ass_a = 0;
  std::size_t id_switches = 0, fragmentations = 0;
  std::size_t tracks = 0;  // confirmed tracks (identities handed out)
  std::size_t targets = 0, frames = 0;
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
  std::vector<ScanCount> scans_per_frame;  // the N axis
  std::vector<double> radii;
  QualityOptions quality;  // the sweep's D and loss duration
  std::vector<RecordingData> recordings;
  std::vector<RunData> runs;  // plan order, finished ones only
  std::size_t missing = 0;
  std::vector<TimingData> timings;
  /// The runs of all-targets sweeps, plan order (their folders add no recording, run or axis
  /// to the single-target ones above).
  std::vector<AllTargetsRunData> all_targets_runs;

  /// The run of one combination, if finished.
  const RunData* find(const std::string& recording, const TrackerFilter& filter,
                      ScanCount scans_per_frame, const std::string& mode,
                      const std::string& backend,
                      double radius) const;
  const TimingData* timing(const std::string& recording, ScanCount scans_per_frame,
                           const std::string& mode, const std::string& backend) const;
  /// The latency of a run: its own timing for adaptive integration, its group's otherwise.
  const TimingData* timing_of(const RunData& run) const;
  /// brute when swept, else the first backend: the one accuracy tables and figures use.
  std::string reference_backend() const;
  std::vector<std::string> filter_labels() const;  // TrackerFilter::label() of each
};

SweepData load_sweep(const std::filesystem::path& dir);
/// Several sweep folders reported as one (make bench: the backend comparison on one recording
/// and the flights on brute force): their recordings and runs side by side, each axis the union
/// of theirs in order of appearance; the summary, settings and machine are the first folder's.
/// A recording in two folders is listed once.
SweepData load_sweeps(const std::vector<std::filesystem::path>& dirs);

}  // namespace uavtrack::report
