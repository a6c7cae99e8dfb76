// The sweep's spec: its config file (the same axes as the command line, plus the base tracker
// parameters), its tracker profiles and its checks.
#include "uavtrack/engine/spec.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/search/neighbor_search.hpp"
#include "uavtrack/sim/preset.hpp"
#include "uavtrack/track/profile.hpp"

namespace uavtrack {

namespace engine {
namespace {

enum class Mode { tumbling, sliding };
constexpr json_io::Name<Mode> kModeNames[] = {{Mode::tumbling, "tumbling"},
                                              {Mode::sliding, "sliding"}};
constexpr std::span<const json_io::Name<Mode>> names(Mode) {
  return kModeNames;
}

// The file's keys; an absent axis keeps the base spec's.
struct SpecFile {
  std::optional<std::vector<std::string>> recordings;  // relative to the file's folder
  std::optional<std::vector<FilterKind>> filters;
  std::optional<std::vector<std::string>> trackers;  // profile names or config files
  std::optional<std::vector<ScanCount>> scans;
  std::optional<std::vector<Mode>> modes;
  std::optional<std::vector<std::string>> backends;  // "all" allowed
  std::optional<std::vector<double>> radii;
  TrackerConfig tracker;
  ApeOptions ape;
  QualityOptions quality;
  std::optional<bool> all_targets;
};

template <class V, json_io::Either<SpecFile> S>
void fields(V& v, S& f) {
  v("recordings", f.recordings);
  v("filters", f.filters);
  v("trackers", f.trackers);
  v("scans", f.scans);
  v("modes", f.modes);
  v("backends", f.backends);
  v("radii", f.radii);
  v("tracker", f.tracker);
  v("ape", f.ape);
  v("quality", f.quality);
  v("all_targets", f.all_targets);
}

}  // namespace

// Sliding: every scan is a frame's end, so the tumbling window's slices and the output between
// frames have nothing to act on.
void set_mode(TrackerConfig& config, bool sliding) {
  config.integration.sliding = sliding;
  if (!sliding) return;
  config.measurement.slice_scans = MeasurementConfig{}.slice_scans;
  config.output.every_scan = OutputConfig{}.every_scan;
}

std::vector<SweepSpec::Profile> swept_profiles(const SweepSpec& spec) {
  if (spec.trackers.empty()) return {{"", spec.base}};
  return spec.trackers;
}

void default_all_targets_trackers(SweepSpec& spec) {
  if (spec.all_targets && spec.trackers.empty()) spec.trackers = load_profiles({"robust"});
}

std::vector<SweepSpec::Profile> load_profiles(const std::vector<std::string>& names) {
  std::vector<SweepSpec::Profile> out;
  for (const std::string& name : names)
    out.push_back({name, tracker_profile(name, sim::default_datasets_dir())});
  return out;
}

SweepSpec spec_from_json(const nlohmann::json& j, const std::filesystem::path& source,
                         SweepSpec spec) {
  SpecFile file;
  file.tracker = spec.base;
  file.ape = spec.ape;
  file.quality = spec.quality;
  json_io::read(j, source, file);
  if (file.recordings) {
    spec.recordings.clear();
    for (const std::string& r : *file.recordings)
      spec.recordings.push_back(source.parent_path() / r);
  }
  if (file.filters) spec.filters = *file.filters;
  if (file.trackers) spec.trackers = load_profiles(*file.trackers);
  if (file.scans) spec.scans_per_frame = *file.scans;
  if (file.modes) {
    spec.sliding.clear();
    for (const Mode m : *file.modes) spec.sliding.push_back(m == Mode::sliding);
  }
  if (file.backends) spec.backends = expand_backends(*file.backends);
  if (file.radii) {
    if (file.radii->empty())  // leaving the key out is how each profile keeps its own
      throw InputError(source, "radii", "no value given");
    spec.radii = *file.radii;
  }
  if (file.all_targets) spec.all_targets = *file.all_targets;
  spec.base = file.tracker;
  spec.ape = file.ape;
  spec.quality = file.quality;
  return spec;
}

std::vector<std::string> expand_backends(const std::vector<std::string>& names) {
  std::vector<std::string> out;
  for (const std::string& name : names) {
    if (name == "all") {
      for (const std::string& b : search_backend_names())
        if (std::find(out.begin(), out.end(), b) == out.end()) out.push_back(b);
    } else if (std::find(out.begin(), out.end(), name) == out.end()) {
      out.push_back(name);
    }
  }
  return out;
}

namespace {
// Two profiles that differ only in what the mode axis sets (authors and paper-as-run: sliding or
// not) have the same combinations, hence the same run files: one would be labelled by the other's
// name at random. Refused, naming the pair.
void refuse_same_profiles(const std::vector<SweepSpec::Profile>& profiles) {
  auto swept = [](const TrackerConfig& config) {
    nlohmann::json j = to_json(config);
    j["integration"].erase("sliding");
    return j;
  };
  for (std::size_t a = 0; a < profiles.size(); ++a)
    for (std::size_t b = a + 1; b < profiles.size(); ++b)
      if (swept(profiles[a].config) == swept(profiles[b].config))
        throw SettingError("trackers", "'" + profiles[a].name + "' and '" + profiles[b].name +
                                           "' differ only in the integration mode, which the "
                                           "sweep's modes set: sweep one of them");
}

template <typename T>
void require_unique(const std::vector<T>& values, const std::string& axis) {
  if (values.empty()) throw SettingError(axis, "no value given");
  std::set<T> seen(values.begin(), values.end());
  if (seen.size() != values.size()) throw SettingError(axis, "duplicate value");
}

// The multi-target tracker runs each profile as it is: the single-target grid's other axes
// would be silently left out, so one given is refused.
void validate_all_targets(const SweepSpec& spec) {
  const SweepSpec defaults;
  const auto refuse = [](const std::string& axis, const std::string& why) {
    throw SettingError(axis, "does not go with an all-targets sweep (" + why + ")");
  };
  if (spec.filters != defaults.filters)
    refuse("filters", "the multi-target tracker runs each profile's own filter");
  if (spec.backends != defaults.backends)
    refuse("backends", "the multi-target tracker finds its targets by clustering, not by a "
                       "neighbour search");
  if (!spec.radii.empty())
    refuse("radii", "the multi-target tracker's gates follow each profile's own radius");
  for (const ScanCount n : spec.scans_per_frame)
    if (n.is_adaptive())
      throw SettingError("scans", "adaptive N does not go with an all-targets sweep (it "
                                  "chooses its frames for one target)");
  for (const SweepSpec::Profile& p : swept_profiles(spec)) {
    TrackerConfig config = p.config;
    config.integration.set_scan_count(spec.scans_per_frame.front());
    try {
      validate(config, spec.lifecycle);
    } catch (const UsageError& e) {
      throw SettingError("trackers", (p.name.empty() ? "the base config" : "'" + p.name + "'") +
                                         ": " + e.what());
    }
  }
}
}  // namespace

void validate(const SweepSpec& spec) {
  if (spec.recordings.empty()) throw UsageError("sweep: no recording given");
  std::vector<int> filters;
  for (FilterKind f : spec.filters) filters.push_back(static_cast<int>(f));
  require_unique(filters, "filters");
  require_unique(spec.scans_per_frame, "scans");
  std::vector<int> modes(spec.sliding.begin(), spec.sliding.end());
  require_unique(modes, "modes");
  require_unique(spec.backends, "backends");
  if (!spec.radii.empty()) require_unique(spec.radii, "radii");
  std::vector<std::string> trackers;
  for (const SweepSpec::Profile& p : spec.trackers) trackers.push_back(p.name);
  if (!trackers.empty()) require_unique(trackers, "trackers");
  for (const ScanCount n : spec.scans_per_frame)
    if (!n.is_adaptive() && n.n() < 1)
      throw SettingError("scans", "N must be >= 1, got " + n.label());
  for (double r : spec.radii)
    if (!(r > 0)) throw SettingError("radii", "a radius must be > 0");
  for (const std::string& b : spec.backends) search_backend(b);  // UsageError listing known names
  TrackerConfig probe = spec.base;
  probe.integration.set_scan_count(spec.scans_per_frame.front());
  set_mode(probe, false);
  if (!spec.radii.empty()) probe.radius_m = spec.radii.front();
  probe.backend = spec.backends.front();
  uavtrack::validate(probe);
  for (const SweepSpec::Profile& p : spec.trackers) uavtrack::validate(p.config);
  refuse_same_profiles(spec.trackers);
  if (spec.all_targets) validate_all_targets(spec);
  // The authors' dynamic method runs only at N "adaptive" with filter kf (plan.cpp): a sweep
  // without that cell would drop it without a word.
  const bool adaptive = std::find(spec.scans_per_frame.begin(), spec.scans_per_frame.end(),
                                  ScanCount::adaptive()) != spec.scans_per_frame.end();
  const bool kf =
      std::find(spec.filters.begin(), spec.filters.end(), FilterKind::kf) != spec.filters.end();
  for (const SweepSpec::Profile& p : swept_profiles(spec))
    if (p.config.integration.dynamic && (!adaptive || !kf))
      throw SettingError("scans", "tracker '" + (p.name.empty() ? "the base config" : p.name) +
                                      "' chooses its own windows with two KFs: sweep it with "
                                      "scans 'adaptive' and filter kf");
}

}  // namespace engine
}  // namespace uavtrack
