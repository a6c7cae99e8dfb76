#pragma once
// A recording: what a Horizon produced in one session. On disk it is a directory
//   recording.json    metadata (human-readable)
//   groundtruth.tum   ground truth, world frame (evo reads it as it is); absent when unknown
//   scans.utr         the scans: checksummed, indexed, memory-mappable blocks (see README)
//   target_hits.csv   optional: the scans' returns on the target, as a simulator knows them
// Writers stage everything in a temporary sibling directory and rename it into place at the
// end, so a recording that exists is complete; a writer that dies leaves only the staging
// directory, whose scans.utr has no footer and is rejected by the reader.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/io/scan.hpp"
#include "uavtrack/io/target_hits.hpp"
#include "uavtrack/io/trajectory.hpp"

namespace uavtrack {

inline constexpr int kRecordingFormatVersion = 1;

inline constexpr const char* kHorizonModel = "livox-horizon";

struct SensorInfo {
  std::string model = kHorizonModel;
  double fov_horizontal_deg = 81.7;
  double fov_vertical_deg = 25.1;
  double point_rate_hz = 240000.0;
  int lasers = 6;
  /// The elevation band [low, high] (degrees) when it is not centred on the boresight (the
  /// Mid-360's -7 to +52); absent: +-fov_vertical_deg / 2.
  std::optional<std::array<double, 2>> elevation_range_deg;
  nlohmann::json parameters = nlohmann::json::object();  // model-specific (noise, ranges, ...)
  // A simulated sensor model's version (datasets/sensors/*.json) and whether it is a documented
  // approximation (no published pattern formula); 0 / false: unstated (real data, the Horizon).
  int model_version = 0;
  bool approximate = false;
  // Where an import took the points from: the bag's message type and topic ("" otherwise).
  std::string message_type;
  std::string topic;
};

struct TargetInfo {
  std::string name = "uav";
  double size_m = 0.5;              // largest dimension (motor to motor for a quadrotor)
  double bounding_radius_m = 0.35;  // sphere around the centre holding the whole target
};

/// One of several movers of a recording (recording.json `targets`): what it is, where it
/// starts, and its ground truth, a TUM file beside scans.utr. A recording without the list has
/// one target, `target`, whose ground truth is groundtruth.tum. With it, the entry named as
/// `target` is the one scored by default and its ground truth is groundtruth.tum, so evo and
/// every reader that knows one target still read the scored one.
struct ActorInfo {
  std::string name;
  std::string model;  // a UAV model's name, "person", ...: shown, not interpreted
  double size_m = 0.5;
  double bounding_radius_m = 0.35;
  double start_time_s = 0.0;  // the known start of its track, as initial_time_s / _position_world
  Eigen::Vector3d start_position_world = Eigen::Vector3d::Zero();
  std::string ground_truth;  // a file name (no folder) ending in .tum
};

// flagged: kept as (0,0,0), as the Livox recorder does.
enum class NoReturnPolicy { dropped, flagged };
inline constexpr json_io::Name<NoReturnPolicy> kNoReturnNames[] = {
    {NoReturnPolicy::dropped, "dropped"}, {NoReturnPolicy::flagged, "flagged"}};
constexpr std::span<const json_io::Name<NoReturnPolicy>> names(NoReturnPolicy) {
  return kNoReturnNames;
}

// Which echo a single-return Livox reports when a footprint returns several (Livox SDK return
// modes 0x00 "single return first" and 0x01 "single return strongest"; the ROS driver's default
// configuration, return_mode 0, is first).
enum class ReturnMode { first, strongest };
inline constexpr json_io::Name<ReturnMode> kReturnModeNames[] = {
    {ReturnMode::first, "first"}, {ReturnMode::strongest, "strongest"}};
constexpr std::span<const json_io::Name<ReturnMode>> names(ReturnMode) {
  return kReturnModeNames;
}

/// sensor.parameters of a "livox-horizon" recording: the simulated Horizon's return model (the
/// simulator writes them from this list; imports of a real Horizon carry none). They are read
/// strictly, so a corrupted key is an error rather than a silently missing noise figure. Other
/// sensor models' parameters are model-specific and free-form (this reader cannot know them).
struct HorizonParameters {
  double range_noise_m = 0;
  double angular_noise_deg = 0;
  std::array<double, 2> divergence_deg{};  // vertical, horizontal
  int footprint_samples = 0;
  double min_range_m = 0;
  double false_alarm_rate = 0;
  // Absent in recordings of "uavtrack-sim 2" and earlier, which reported the strongest echo.
  ReturnMode return_mode = ReturnMode::strongest;
};

template <class V, json_io::Either<HorizonParameters> S>
void fields(V& v, S& p) {
  // Physical ranges (docs/recording-format.md, "Ranges"): a Horizon's are a few cm, 0.1 deg
  // and 0.5 m; these leave room for any simulated sensor, not for 1e308.
  v("range_noise_m", p.range_noise_m, json_io::within(0, 10));
  v("angular_noise_deg", p.angular_noise_deg, json_io::within(0, 10));
  v("divergence_deg", p.divergence_deg, json_io::within(0, 10));
  v("footprint_samples", p.footprint_samples, json_io::within(0, 1024));
  v("min_range_m", p.min_range_m, json_io::within(0, 1000));
  v("false_alarm_rate", p.false_alarm_rate, json_io::within(0, 1));
  v("return_mode", p.return_mode);
}

/// One standard error of each calibrated quantity (a delete-a-block jackknife over the track).
struct CalibrationUncertainty {
  double clock_offset_s = 0;
  double rotation_deg = 0;
  double translation_m = 0;
};

template <class V, json_io::Either<CalibrationUncertainty> S>
void fields(V& v, S& u) {
  v("clock_offset_s", u.clock_offset_s, json_io::at_least(0));
  v("rotation_deg", u.rotation_deg, json_io::at_least(0));
  v("translation_m", u.translation_m, json_io::at_least(0));
}

/// How `uavtrack calibrate` found sensor_to_world and the ground truth's clock from the data
/// (eval/calibration.hpp); absent when both were given.
struct CalibrationInfo {
  std::string method;         // e.g. "robust-track+speed-xcorr+umeyama-trimmed"
  double clock_offset_s = 0;  // subtracted from the source's ground-truth stamps
  double residual_rms_m = 0;  // over the inliers, after the fit
  double inlier_share = 0;    // inliers / samples
  std::uint64_t samples = 0;  // tracked positions associated with the ground truth
  std::uint64_t inliers = 0;
  std::optional<CalibrationUncertainty> standard_error;  // absent in files written before it
};

template <class V, json_io::Either<CalibrationInfo> S>
void fields(V& v, S& c) {
  v("method", c.method);
  v("clock_offset_s", c.clock_offset_s);
  v("residual_rms_m", c.residual_rms_m, json_io::at_least(0));
  v("inlier_share", c.inlier_share, json_io::within(0, 1));
  v("samples", c.samples);
  v("inliers", c.inliers);
  v("standard_error", c.standard_error);
}

struct RecordingMeta {
  int format_version = kRecordingFormatVersion;
  SensorInfo sensor;
  double scan_period_s = 0.01;
  Eigen::Matrix4d sensor_to_world = Eigen::Matrix4d::Identity();
  TargetInfo target;
  double initial_time_s = 0.0;  // clock of the scans and of the ground truth
  Eigen::Vector3d initial_position_world = Eigen::Vector3d::Zero();
  NoReturnPolicy no_return = NoReturnPolicy::dropped;
  nlohmann::json provenance =
      nlohmann::json::object();  // simulator preset/seed/trajectory, or importer/source/hash
  std::string notes;
  std::optional<CalibrationInfo> calibration;
  std::vector<ActorInfo> targets;  // empty: the one `target` (see ActorInfo)
};

/// The recording's targets: `targets`, or the one `target` (ground truth groundtruth.tum) when
/// that list is empty.
std::vector<ActorInfo> targets_of(const RecordingMeta& meta);

/// A sensor-to-world transform is rigid: finite, last row 0 0 0 1, rotation orthonormal to
/// kRigidTolerance (each entry of R^T R - I) with determinant +1, translation within
/// kMaxTranslationM. Else what is wrong with it.
inline constexpr double kRigidTolerance = 1e-6;
inline constexpr double kMaxTranslationM = 1e4;
std::optional<std::string> rigid_transform_problem(const Eigen::Matrix4d& transform);

nlohmann::json to_json(const RecordingMeta& meta);
/// Keys are the field names, nested as the structs are; absent keys take their defaults (hand-
/// written recordings stay short), format_version is required, unknown keys are an InputError.
RecordingMeta meta_from_json(const nlohmann::json& j, const std::filesystem::path& source);

enum class Verify { all, lazy };  // all: every block's checksum and coordinates checked on open

/// A memory-mapped recording. Scans are views into the map: no copies.
class Recording {
 public:
  static Recording open(const std::filesystem::path& dir, Verify verify = Verify::all);

  Recording(Recording&&) noexcept;
  Recording& operator=(Recording&&) noexcept;
  ~Recording();

  const std::filesystem::path& path() const;
  const RecordingMeta& meta() const;
  const Trajectory& ground_truth() const;  // empty when the recording has none
  /// Every target's ground truth, in targets_of(meta()) order (the scored target's is
  /// ground_truth()); empty trajectories where unknown.
  const std::vector<Trajectory>& target_ground_truths() const;
  /// Makes `name` the scored target: meta().target, initial_time_s, initial_position_world and
  /// ground_truth() become its. target_hits() are the default target's, so they go when another
  /// is chosen. InputError naming recording.json and the targets known when there is no such.
  void select_target(const std::string& name);
  /// The scans with returns on the target (target_hits.csv); none when the recording does not
  /// know them (an import, or a recording simulated before the file existed).
  const std::optional<std::vector<TargetHitScan>>& target_hits() const;
  std::size_t scan_count() const;
  std::uint64_t point_count() const;
  ScanView scan(std::size_t k) const;     // random access through the index
  ScratchVector<ScanView> scans() const;  // all, in time order (file-backed when long)
  /// A hash of every scan's content, from the blocks' stored XXH3 payload checksums (which
  /// Verify::all checks against the payloads on open).
  std::uint64_t scans_checksum() const;

 private:
  struct Impl;
  explicit Recording(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Streams scans to disk in constant memory (only a 24-byte index entry per scan is kept).
class RecordingWriter {
 public:
  RecordingWriter(std::filesystem::path dir, RecordingMeta meta);
  RecordingWriter(RecordingWriter&&) noexcept;
  ~RecordingWriter();  // unfinished: the staging directory is removed

  /// Rejects NaN/Inf coordinates and start times going back (UsageError-free:
  /// std::invalid_argument).
  void write_scan(const ScanView& scan);
  void set_ground_truth(Trajectory ground_truth);
  /// The ground truth of a target listed in meta.targets other than the default one (that one's
  /// is set_ground_truth's). finish() requires one for each.
  void set_target_ground_truth(const std::string& name, Trajectory ground_truth);
  /// Which scans had returns on the target (written as target_hits.csv by finish(), which
  /// checks them against the scans written).
  void set_target_hits(std::vector<TargetHitScan> hits);
  void set_meta(RecordingMeta meta);  // e.g. provenance known only at the end
  void finish();                      // index, footer, metadata, ground truth; rename into place

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace uavtrack
