#include "uavtrack/engine/plan.hpp"

#include <xxhash.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>

#include "uavtrack/core/error.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack::engine {

std::string mode_name(bool sliding) {
  return sliding ? "sliding" : "tumbling";
}

std::string hash_json(const nlohmann::json& j) {
  const std::string text = j.dump();
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(XXH3_64bits(text.data(), text.size())));
  return hex;
}

namespace {

// Every pose's bytes: an edited value changes it even when the pose count stays.
std::uint64_t trajectory_checksum(const Trajectory& trajectory) {
  std::vector<double> values;
  values.reserve(trajectory.size() * 8);
  for (std::size_t k = 0; k < trajectory.size(); ++k) {
    const Eigen::Vector3d& p = trajectory.positions[k];
    const Eigen::Quaterniond& q = trajectory.orientations[k];
    values.insert(values.end(),
                  {trajectory.stamps[k], p.x(), p.y(), p.z(), q.x(), q.y(), q.z(), q.w()});
  }
  return XXH3_64bits(values.data(), values.size() * sizeof(double));
}

/// What a recording's ids hash: its metadata and a checksum of every scan and pose.
nlohmann::json fingerprint(const Recording& recording) {
  nlohmann::json f = {{"meta", to_json(recording.meta())},
                      {"scans", recording.scan_count()},
                      {"points", recording.point_count()},
                      {"scans_checksum", recording.scans_checksum()},
                      {"ground_truth", trajectory_checksum(recording.ground_truth())}};
  // Only when present, so a recording without hits keeps the id it always had.
  if (const auto& hits = recording.target_hits()) {
    const std::string text = format_target_hits(*hits);
    f["target_hits"] = XXH3_64bits(text.data(), text.size());
  }
  return f;
}

std::string name_of(const Recording& recording) {
  std::string name = recording.path().filename().string();
  return name.empty() ? recording.path().parent_path().filename().string() : name;
}

}  // namespace

RecordingInfo describe(const Recording& recording) {
  RecordingInfo info;
  info.name = name_of(recording);
  info.scan_count = recording.scan_count();
  info.points = recording.point_count();
  if (info.scan_count > 0) {
    const ScanView first = recording.scan(0), last = recording.scan(info.scan_count - 1);
    const double end = last.start_s() + recording.meta().scan_period_s;
    info.duration_s = end - first.start_s();
  }
  info.id = info.name + "-" + hash_json(fingerprint(recording)).substr(0, 8);
  return info;
}

std::string content_id(const Recording& recording) {
  nlohmann::json f = fingerprint(recording);
  f["meta"].erase("provenance");
  return name_of(recording) + "-" + hash_json(f).substr(0, 8);
}

nlohmann::json combination_key(const RecordingInfo& recording, const TrackerConfig& config,
                               const ApeOptions& ape, const QualityOptions& quality,
                               const std::string& code) {
  return {{"format", 2},
          {"code", code},
          {"recording", recording.id},
          {"tracker", to_json(config)},
          {"ape", json_io::write(ape)},
          {"quality", json_io::write(quality)}};
}

namespace {

// Each adaptive combination chooses its own frames: a group of its own, named by its hash.
void split_adaptive(Plan& plan, Group group) {
  for (std::size_t m : group.members) {
    Group own{group.recording,
              group.scans_per_frame,
              group.sliding,
              group.extra_scans,
              group.backend,
              {m},
              {}};
    own.hash = hash_json({{"group", group.hash}, {"member", plan.combinations[m].hash}});
    plan.groups.push_back(std::move(own));
  }
}

}  // namespace

namespace {

Group make_group(const SweepSpec& spec, const std::string& recording_id, const std::string& code,
                 std::size_t r, ScanCount n, bool sliding, int extra_scans,
                 const std::string& backend) {
  Group group{r, n, sliding, extra_scans, backend, {}, {}};
  nlohmann::json key = {{"code", code},       {"recording", recording_id},
                        {"scans", n.n()},     {"sliding", sliding},
                        {"backend", backend}, {"search", to_json(spec.base)["search"]}};
  if (extra_scans != 0) key["extra_scans"] = extra_scans;  // older groups keep their hash
  group.hash = hash_json(key);
  return group;
}

// The radii swept; nullopt alone: each configuration keeps its own.
std::vector<std::optional<double>> radius_axis(const SweepSpec& spec) {
  if (spec.radii.empty()) return {std::nullopt};
  return {spec.radii.begin(), spec.radii.end()};
}

}  // namespace

nlohmann::json lifecycle_json(const MultiTargetOptions& o) {
  return {{"confirm_hits", o.confirm_hits},       {"confirm_frames", o.confirm_frames},
          {"confirm_motion_m", o.confirm_motion_m}, {"confirm_within_s", o.confirm_within_s},
          {"birth_points", o.birth_points},       {"persist_s", o.persist_s},
          {"coast_s", o.coast_s},                 {"delete_sigma_m", o.delete_sigma_m}};
}

nlohmann::json all_targets_key(const RecordingInfo& recording, const TrackerConfig& config,
                               const MultiTargetOptions& lifecycle, const std::string& code) {
  return {{"format", 2},
          {"kind", "all_targets"},
          {"code", code},
          {"recording", recording.id},
          {"tracker", to_json(config)},
          {"lifecycle", lifecycle_json(lifecycle)},
          {"starts_known", true}};
}

namespace {

void plan_all_targets(Plan& plan, const SweepSpec& spec) {
  for (std::size_t r = 0; r < plan.recordings.size(); ++r)
    for (bool sliding : spec.sliding)
      for (const ScanCount n : spec.scans_per_frame)
        for (const SweepSpec::Profile& profile : swept_profiles(spec)) {
          TrackerConfig config = profile.config;
          config.integration.set_scan_count(n);
          set_mode(config, sliding);
          nlohmann::json key = all_targets_key(plan.recordings[r], config, spec.lifecycle, plan.code);
          const std::string hash = hash_json(key);
          key.erase("code");
          Group group{r, n, sliding, 0, config.backend, {plan.combinations.size()}, {}};
          group.hash = hash_json({{"all_targets", hash}});
          plan.combinations.push_back({r, config, profile.name, hash, hash_json(key)});
          plan.groups.push_back(std::move(group));
        }
}

}  // namespace

Plan make_plan(const SweepSpec& spec, const std::vector<RecordingInfo>& recordings,
               const std::string& code) {
  Plan plan;
  plan.code = code;
  plan.recordings = recordings;
  if (spec.all_targets) {
    plan_all_targets(plan, spec);
    return plan;
  }
  for (std::size_t r = 0; r < recordings.size(); ++r)
    for (bool sliding : spec.sliding)
      for (const ScanCount n : spec.scans_per_frame)
        for (const std::string& backend : spec.backends) {
          if (n.is_adaptive() && sliding) continue;  // adaptive integration is tumbling
          // One group per window: profiles whose window holds extra scans get their own.
          std::map<int, Group> by_window;
          const bool exact = search_backend(backend).exact;
          for (const SweepSpec::Profile& profile : swept_profiles(spec))
            for (FilterKind filter : spec.filters)
              for (const std::optional<double> radius : radius_axis(spec)) {
                TrackerConfig config = profile.config;
                config.filter = filter;
                config.integration.set_scan_count(n);
                set_mode(config, sliding);
                config.backend = backend;
                if (radius) config.radius_m = *radius;
                if (config.needs_points() && !exact) continue;  // it needs the points themselves
                // A profile with a window of its own (authors: N + 1) has no adaptive variant;
                // the authors' dynamic method has only that one (its windows are its own).
                if (n.is_adaptive() && config.integration.extra_scans != 0) continue;
                if (config.integration.dynamic &&
                    (!n.is_adaptive() || config.filter != FilterKind::kf))
                  continue;  // ... and its two filters are linear KFs
                nlohmann::json key =
                    combination_key(recordings[r], config, spec.ape, spec.quality, code);
                const std::string hash = hash_json(key);
                key.erase("code");
                const int extra = config.integration.extra_scans;
                if (!by_window.count(extra))
                  by_window[extra] =
                      make_group(spec, recordings[r].id, code, r, n, sliding, extra, backend);
                by_window[extra].members.push_back(plan.combinations.size());
                plan.combinations.push_back({r, config, profile.name, hash, hash_json(key)});
              }
          if (by_window.empty())  // every combination skipped: the group still names the window
            by_window[0] = make_group(spec, recordings[r].id, code, r, n, sliding, 0, backend);
          for (auto& [extra, group] : by_window) {
            if (n.is_adaptive())
              split_adaptive(plan, std::move(group));
            else
              plan.groups.push_back(std::move(group));
          }
        }
  return plan;
}

Shard parse_shard(const std::string& text) {
  Shard shard;
  char slash = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &shard.index, &slash, &shard.count, &extra) != 3 ||
      slash != '/' || shard.count < 1 || shard.index < 1 || shard.index > shard.count)
    throw SettingError("shard", "expected K/N with 1 <= K <= N, got '" + text + "'");
  return shard;
}

bool in_shard(std::size_t group_index, const Shard& shard) {
  return group_index % static_cast<std::size_t>(shard.count) ==
         static_cast<std::size_t>(shard.index - 1);
}

nlohmann::json manifest(const SweepSpec& spec, const Plan& plan) {
  nlohmann::json filters = nlohmann::json::array(), modes = nlohmann::json::array();
  nlohmann::json scans_axis = nlohmann::json::array();
  for (const ScanCount n : spec.scans_per_frame) scans_axis.push_back(json_io::write(n));
  for (FilterKind f : spec.filters) filters.push_back(to_string(f));
  for (bool s : spec.sliding) modes.push_back(mode_name(s));
  nlohmann::json recordings = nlohmann::json::array();
  for (const RecordingInfo& r : plan.recordings)
    recordings.push_back({{"id", r.id},
                          {"name", r.name},
                          {"scans", r.scan_count},
                          {"points", r.points},
                          {"duration_s", r.duration_s}});
  nlohmann::json runs = nlohmann::json::array();
  for (const Combination& c : plan.combinations) runs.push_back(c.hash);
  nlohmann::json out = {{"format", 2},
                        {"code", plan.code},
                        {"filters", filters},
                        {"scans", scans_axis},
                        {"modes", modes},
                        {"backends", spec.backends},
                        {"radii", spec.radii},
                        {"base", to_json(spec.base)},
                        {"ape", json_io::write(spec.ape)},
                        {"quality", json_io::write(spec.quality)},
                        {"recordings", recordings},
                        {"runs", runs}};
  // Only in an all-targets sweep's manifest, so every other manifest keeps its bytes.
  if (spec.all_targets) {
    filters = nlohmann::json::array();
    for (const SweepSpec::Profile& p : swept_profiles(spec))
      if (std::find(filters.begin(), filters.end(), to_string(p.config.filter)) == filters.end())
        filters.push_back(to_string(p.config.filter));
    out["filters"] = filters;
    out["all_targets"] = {{"lifecycle", lifecycle_json(spec.lifecycle)}, {"starts_known", true}};
  }
  if (!spec.trackers.empty()) {
    nlohmann::json trackers = nlohmann::json::object();
    for (const SweepSpec::Profile& p : spec.trackers) trackers[p.name] = to_json(p.config);
    out["trackers"] = trackers;
  }
  return out;
}

}  // namespace uavtrack::engine
