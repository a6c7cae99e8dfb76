#pragma once
// A sweep's plan: every combination of its spec's axes. The plan is a pure function of the spec
// and the recordings, so every process (shards of a cluster job, a resumed run) derives the same
// combinations, the same hashes and the same order.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavtrack/engine/spec.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack::engine {

/// What identifies a recording in results: its folder name and a hash of its content: the
/// metadata, every scan block's stored XXH3 payload checksum, start stamp and point count, and
/// every ground-truth pose (not its path, which differs between machines).
struct RecordingInfo {
  std::string id;  // "<name>-<8 hex>"
  std::string name;
  std::size_t scan_count = 0;
  std::uint64_t points = 0;
  double duration_s = 0;
};
RecordingInfo describe(const Recording& recording);
/// As describe()'s id without the metadata's provenance (which names the code that wrote the
/// recording, so every build re-simulating the same bytes gives a new id): what the data is,
/// for comparing measurements on it across builds (the benchmarks' data labels).
std::string content_id(const Recording& recording);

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
  ScanCount scans_per_frame;  // N, or adaptive
  bool sliding = false;
  int extra_scans = 0;  // the profile's window beyond N (the authors' code: one scan more)
  std::string backend;
  std::vector<std::size_t> members;  // indices into Plan::combinations
  std::string hash;                  // of the group's key (names its timing file)

  IntegrationConfig integration() const { return {scans_per_frame.n(), sliding, extra_scans}; }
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

/// An all-targets sweep's plan (make_plan with spec.all_targets): one combination per
/// recording x mode x N x profile, each a group of its own (no window stream is shared: the
/// multi-target tracker keeps its own scene per run), keyed by all_targets_key.
/// The canonical identity of an all-targets run: the recording, the tracker config, the
/// lifecycle options and the code; "kind" keeps it apart from every single-target key.
nlohmann::json all_targets_key(const RecordingInfo& recording, const TrackerConfig& config,
                               const MultiTargetOptions& lifecycle, const std::string& code);
/// The lifecycle options a run's key and file record (target_radius_m is the recording's).
nlohmann::json lifecycle_json(const MultiTargetOptions& lifecycle);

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
