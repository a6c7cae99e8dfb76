#pragma once
// A sweep: every combination of recording x filter x N x mode x backend x radius. The plan is a
// pure function of the spec and the recordings, so every process (shards of a cluster job, a
// resumed run) derives the same combinations, the same hashes and the same order.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavtrack/eval/evaluation.hpp"
#include "uavtrack/io/recording.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack::engine {

/// The scans axis holds N, or kAdaptiveScans for adaptive integration (labelled "adaptive": the
/// profile's integration.adaptive parameters, or the defaults). An adaptive combination chooses
/// its own frames, so it is a group of its own; it is tumbling only (sliding ones are left out).
inline constexpr int kAdaptiveScans = -1;
int parse_scans(const std::string& text);  // "adaptive" or N >= 1, else SettingError("scans")
std::string scans_label(int scans);        // "adaptive" or N
nlohmann::json scans_json(int scans);      // "adaptive" or the number N
/// The scans-axis value of a configuration.
int scans_of(const TrackerConfig& config);

struct SweepSpec {
  std::vector<std::filesystem::path> recordings;
  std::vector<FilterKind> filters{FilterKind::kf, FilterKind::ekf, FilterKind::cv};
  std::vector<int> scans{2, 5, 10, 20, 50};  // N, or kAdaptiveScans
  std::vector<bool> sliding{false};  // the integration modes: false = tumbling, true = sliding
  std::vector<std::string> backends{"brute"};
  std::vector<double> radii{0.5};
  TrackerConfig base;  // every other tracker parameter
  /// Tracker profiles (datasets/trackers) swept as one more axis: each replaces `base` for its
  /// combinations, and its name labels them. Empty: `base` alone, unlabelled. The robust
  /// profile's parts need the points found, so it runs on the exact backends only.
  struct Profile {
    std::string name;
    TrackerConfig config;
  };
  std::vector<Profile> trackers;
  ApeOptions ape;
  QualityOptions quality;
};

/// Reads a sweep config file's keys over `base`: recordings, filters, scans, modes
/// ("tumbling"/"sliding"), backends ("all" allowed), radii, tracker {config_from_json keys},
/// ape {align, correct_scale, t_max_diff}, quality {distance_m, loss_min_s}. An unknown key or
/// a wrong type is an InputError "<source>: <key path>: <what>" (e.g. tracker.kf.sigma_q).
SweepSpec spec_from_json(const nlohmann::json& j, const std::filesystem::path& source,
                         SweepSpec base = {});
/// Throws UsageError for empty axes, duplicates, N < 1, radius <= 0 or an unknown backend.
void validate(const SweepSpec& spec);
/// The profiles named (datasets/trackers/<name>.json or config files), in order.
std::vector<SweepSpec::Profile> load_profiles(const std::vector<std::string>& names);
std::vector<std::string> expand_backends(const std::vector<std::string>& names);  // "all"

/// What identifies a recording in results: its folder name and a hash of its content: the
/// metadata, every scan block's stored XXH3 payload checksum, start stamp and point count, and
/// every ground-truth pose (not its path, which differs between machines).
struct RecordingInfo {
  std::string id;  // "<name>-<8 hex>"
  std::string name;
  std::size_t scans = 0;
  std::uint64_t points = 0;
  double duration_s = 0;
};
RecordingInfo describe(const Recording& recording);

std::string mode_name(bool sliding);  // "tumbling" | "sliding"

struct Combination {
  std::size_t recording = 0;  // index into Plan::recordings
  TrackerConfig config;
  std::string tracker;   // the profile's name ("" without --trackers)
  std::string hash;      // of the key: recording id, tracker config, evaluation options, code id
  std::string identity;  // of the same key without the code id: what was computed, not by what
};

/// Combinations sharing recording, N, mode and backend: one window stream serves them all.
struct Group {
  std::size_t recording = 0;
  int scans = 0;
  bool sliding = false;
  std::string backend;
  std::vector<std::size_t> members;  // indices into Plan::combinations
  std::string hash;                  // of the group's key (names its timing file)
};

struct Plan {
  std::string code;  // code_id() of the code computing the plan's results
  std::vector<RecordingInfo> recordings;
  std::vector<Combination> combinations;  // recording, mode, N, backend, filter, radius order
  std::vector<Group> groups;
};

/// `code` (see code_id.hpp) enters every combination's and group's hash: results of other code
/// are never taken for this code's.
Plan make_plan(const SweepSpec& spec, const std::vector<RecordingInfo>& recordings,
               const std::string& code);

/// The canonical identity of a combination (what its hash is taken over).
nlohmann::json combination_key(const RecordingInfo& recording, const TrackerConfig& config,
                               const ApeOptions& ape, const QualityOptions& quality,
                               const std::string& code);
/// 16 hex digits of XXH3-64 over the compact JSON dump (keys sorted).
std::string hash_json(const nlohmann::json& j);

/// --shard K/N: groups i (plan order) with i % N == K - 1. Whole groups, so a shard never
/// builds a window another shard builds too.
struct Shard {
  int index = 1, count = 1;
  bool whole() const { return count == 1; }
};
Shard parse_shard(const std::string& text);  // "K/N", 1 <= K <= N, else UsageError
bool in_shard(std::size_t group_index, const Shard& shard);

/// The manifest (sweep.json): spec, recordings and every planned combination, shard-free, so
/// shards of one sweep and the unsharded sweep write byte-identical manifests.
nlohmann::json manifest(const SweepSpec& spec, const Plan& plan);

}  // namespace uavtrack::engine
