#pragma once
// What a sweep runs: the axes (recording x filter x N x mode x backend x radius, and tracker
// profiles) and every other setting, from the command line or a sweep config file.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavtrack/eval/evaluation.hpp"
#include "uavtrack/track/config.hpp"
#include "uavtrack/track/multi_target.hpp"

namespace uavtrack::engine {

/// Sets the integration mode as the sweep's modes axis (and `run --sliding`) does. A sliding
/// window has a frame at every scan, so what only a tumbling one uses is dropped rather than
/// refused: a profile swept across both modes (robust's slices) runs as itself in tumbling
/// windows and without the moot option in sliding ones (validate refuses it there).
void set_mode(TrackerConfig& config, bool sliding);

struct SweepSpec {
  std::vector<std::filesystem::path> recordings;
  std::vector<FilterKind> filters{FilterKind::kf, FilterKind::ekf, FilterKind::cv};
  /// N, or adaptive (the profile's integration.adaptive parameters, or the defaults): an
  /// adaptive combination chooses its own frames, so it is a group of its own; it is tumbling
  /// only (sliding ones are left out).
  std::vector<ScanCount> scans_per_frame{ScanCount(2), ScanCount(5), ScanCount(10), ScanCount(20),
                                         ScanCount(50)};
  std::vector<bool> sliding{false};  // the integration modes: false = tumbling, true = sliding
  std::vector<std::string> backends{std::string(kReferenceBackend)};
  /// Search radii; empty: each configuration keeps its own `radius_m` (a profile's, or base's),
  /// so the authors' 0.2 m and the paper's 0.5 m run side by side.
  std::vector<double> radii;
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
  /// --all-targets (config key all_targets): the multi-target tracker of `run --all-targets`
  /// instead of the single-target grid, one run per recording x profile x N x mode, each
  /// profile as it is (its own filter and radius: the filters, backends and radii axes are
  /// the single-target grid's and are refused with it), every target starting at its listed
  /// start. The recordings must list two targets or more.
  bool all_targets = false;
  MultiTargetOptions lifecycle;  // the multi-target tracker's (target_radius_m: per recording)
};

/// Reads a sweep config file's keys over `base`: recordings, filters, scans, modes
/// ("tumbling"/"sliding"), backends ("all" allowed), radii, tracker {config_from_json keys},
/// ape {align, correct_scale, t_max_diff}, quality {distance_m, loss_min_s, max_age_s,
/// hit_window_s} (their field lists, eval/), all_targets (true or false). An unknown key or
/// a wrong type is an InputError "<source>: <key path>: <what>" (e.g. tracker.kf.sigma_q).
SweepSpec spec_from_json(const nlohmann::json& j, const std::filesystem::path& source,
                         SweepSpec base = {});
/// Throws UsageError for empty axes (radii may be empty: the configurations' own), duplicates, N <
/// 1, radius <= 0 or an unknown backend; with all_targets, SettingError for a filters, backends
/// or radii axis (not the default), adaptive N, or a profile the multi-target tracker refuses.
void validate(const SweepSpec& spec);
/// The profiles named (datasets/trackers/<name>.json or config files), in order.
std::vector<SweepSpec::Profile> load_profiles(const std::vector<std::string>& names);
/// The profiles a sweep runs: its trackers, or without --trackers the base config, unnamed.
std::vector<SweepSpec::Profile> swept_profiles(const SweepSpec& spec);
/// An all-targets sweep without profiles runs the robust one (the multi-target tracker needs
/// its background model; the base configuration has none by default), as the command line and
/// a config file without "trackers" mean it.
void default_all_targets_trackers(SweepSpec& spec);
std::vector<std::string> expand_backends(const std::vector<std::string>& names);  // "all"

}  // namespace uavtrack::engine
