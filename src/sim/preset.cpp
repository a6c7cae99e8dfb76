#include "uavtrack/sim/preset.hpp"

#include <xxhash.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>

#include "json_support.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/mocap.hpp"
#include "uavtrack/io/trajectory.hpp"

namespace uavtrack::sim {

namespace fs = std::filesystem;

namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

bool is_path_like(const std::string& s) {
  return s.find('/') != std::string::npos || s.ends_with(".json");
}

// A named data file: datasets/<folder>/<name>.json, or a path relative to `base`.
fs::path resolve(const std::string& value, const fs::path& datasets, const std::string& folder,
                 const fs::path& base) {
  if (is_path_like(value)) return fs::path(value).is_absolute() ? fs::path(value) : base / value;
  return datasets / folder / (value + ".json");
}

struct Source {
  fs::path path;
  std::string text;
};

/// The referrer of a file named by PresetOverrides: `key` is then the overrides' field.
const fs::path kOverride;

Source read_source(const fs::path& path, const fs::path& referrer, const std::string& key) {
  if (!fs::is_regular_file(path)) {
    if (referrer == kOverride) throw SettingError(key, "no such file: " + path.string());
    throw InputError(referrer, key, "no such file: " + path.string());
  }
  return {path, detail::read_text(path)};
}

Eigen::Isometry3d placement_transform(const detail::JsonReader& reader, const nlohmann::json& t) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  if (!t.contains("transform")) return transform;
  const auto& j = reader.object(t, "transform", "trajectory");
  if (j.contains("translation"))
    transform.translation() = reader.vec3(j, "translation", "trajectory.transform");
  transform.linear() =
      Eigen::AngleAxisd(reader.number_or(j, "yaw_deg", 0.0, "trajectory.transform") * kDegToRad,
                        Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  return transform;
}

struct LoadedFlight {
  Flight flight;
  std::string source;  // for the provenance
  Source file;
  nlohmann::json report = nlohmann::json::object();
};

LoadedFlight recorded_flight(const Source& file, const Placement& placement, const GapPolicy& gaps,
                             bool mocap) {
  LoadedFlight out;
  out.file = file;
  Trajectory samples;
  if (mocap) {
    MocapReport report;
    samples = read_mocap_csv(file.path, MocapOptions{}, &report);
    out.report["mocap"] = report.summary();
  } else {
    samples = read_tum(file.path);
  }
  if (samples.size() < 2) throw InputError(file.path, "samples", "fewer than two poses");
  out.flight = flight_from_samples(samples, placement, gaps);
  double missing = 0.0;
  for (const auto& [a, b] : out.flight.no_truth()) missing += b - a;
  out.report["gaps_without_ground_truth"] = out.flight.no_truth().size();
  out.report["seconds_without_ground_truth"] = missing;
  return out;
}

LoadedFlight flight_from_file(const fs::path& path, const fs::path& referrer,
                              const std::string& key, const Placement& placement,
                              const GapPolicy& gaps) {
  const Source file = read_source(path, referrer, key);
  if (path.extension() == ".json") {
    LoadedFlight out{load_waypoint_flight(path), "waypoints:" + path.filename().string(), file, {}};
    return out;
  }
  const bool mocap = path.extension() == ".csv";
  LoadedFlight out = recorded_flight(file, placement, gaps, mocap);
  out.source = (mocap ? "mocap:" : "tum:") + path.filename().string();
  return out;
}

}  // namespace

std::string content_hash(std::string_view text) {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(XXH3_64bits(text.data(), text.size())));
  return hex;
}

fs::path default_datasets_dir() {
  if (const char* env = std::getenv("UAVTRACK_SOURCE_DIR"); env && *env)
    return fs::path(env) / "datasets";
  return fs::path(UAVTRACK_SOURCE_DIR) / "datasets";
}

std::vector<std::string> list_presets(const fs::path& datasets_dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(datasets_dir / "presets", ec))
    if (entry.path().extension() == ".json") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

fs::path find_preset(const std::string& name_or_file, const fs::path& datasets_dir) {
  if (fs::is_regular_file(name_or_file)) return name_or_file;
  const fs::path named = datasets_dir / "presets" / (name_or_file + ".json");
  if (!is_path_like(name_or_file) && fs::is_regular_file(named)) return named;
  std::string known;
  for (const auto& n : list_presets(datasets_dir)) known += (known.empty() ? "" : ", ") + n;
  throw UsageError(
      "no preset \"" + name_or_file + "\" (neither a file nor one of: " +
      (known.empty() ? "none found in " + (datasets_dir / "presets").string() : known) + ")");
}

PreparedSimulation prepare_simulation(const fs::path& preset_file,
                                      const PresetOverrides& overrides) {
  const Source preset = read_source(preset_file, preset_file, "open");
  const detail::JsonReader reader(preset_file);
  const nlohmann::json root = reader.parse(preset.text);
  // datasets/presets/<file>: the datasets directory is the preset's grandparent, and the
  // repository root (beside which ../shared lives) is the datasets directory's parent.
  const fs::path base = fs::absolute(preset_file).parent_path();
  const fs::path datasets = base.parent_path();
  const fs::path repo_root = datasets.parent_path();

  const std::string name = reader.string(root, "name", "top level");
  const Source scene_file =
      read_source(resolve(reader.string(root, "scene", "top level"), datasets, "scenes", base),
                  preset_file, "scene");
  const fs::path uav_path =
      overrides.uav
          ? (is_path_like(*overrides.uav) ? fs::path(*overrides.uav)
                                          : datasets / "uavs" / (*overrides.uav + ".json"))
          : resolve(reader.string(root, "uav", "top level"), datasets, "uavs", base);
  const Source uav_file = read_source(uav_path, overrides.uav ? kOverride : preset_file, "uav");

  // The flight.
  const auto& t = reader.object(root, "trajectory", "top level");
  Placement placement;
  placement.transform = placement_transform(reader, t);
  placement.skip_s = reader.number_or(t, "skip_s", 0.0, "trajectory");
  GapPolicy gaps;
  gaps.bridge_s = reader.number_or(t, "bridge_gap_s", gaps.bridge_s, "trajectory");
  LoadedFlight flight;
  if (overrides.trajectory) {
    flight = flight_from_file(*overrides.trajectory, kOverride, "trajectory", placement, gaps);
  } else if (t.contains("waypoints")) {
    const fs::path path =
        resolve(reader.string(t, "waypoints", "trajectory"), datasets, "trajectories", base);
    flight = flight_from_file(path, preset_file, "trajectory.waypoints", placement, gaps);
  } else if (t.contains("shared_mocap")) {
    const std::string file = reader.string(t, "shared_mocap", "trajectory");
    const fs::path shared = repo_root / ".." / "shared";
    if (!fs::is_directory(shared))
      reader.fail("trajectory.shared_mocap",
                  "needs the shared motion-capture flights in ../shared beside the repository (" +
                      shared.lexically_normal().string() + " is absent)");
    const fs::path path = shared / "data" / "mocap" / file;
    flight = flight_from_file(path, preset_file, "trajectory.shared_mocap", placement, gaps);
  } else if (t.contains("file")) {
    const fs::path path = base / reader.string(t, "file", "trajectory");
    flight = flight_from_file(path, preset_file, "trajectory.file", placement, gaps);
  } else {
    reader.fail("trajectory", "expected \"waypoints\", \"shared_mocap\" or \"file\"");
  }

  World world;
  world.scene = parse_scene(scene_file.text, scene_file.path);
  world.uav = parse_uav_model(uav_file.text, uav_file.path);
  world.flight = flight.flight;
  if (root.contains("attitude")) {
    const auto& a = reader.object(root, "attitude", "top level");
    const std::string yaw = a.contains("yaw") ? reader.string(a, "yaw", "attitude") : "velocity";
    if (yaw != "velocity" && yaw != "fixed")
      reader.fail("attitude.yaw", "expected \"velocity\" or \"fixed\"");
    world.attitude.yaw_follows_velocity = yaw == "velocity";
    world.attitude.fixed_yaw_deg = reader.number_or(a, "fixed_yaw_deg", 0.0, "attitude");
  }
  const auto& s = reader.object(root, "sensor", "top level");
  const Eigen::Vector3d position = reader.vec3(s, "position_m", "sensor");
  const double pitch = reader.number_or(s, "pitch_deg", 0.0, "sensor") * kDegToRad;
  const double yaw = reader.number_or(s, "yaw_deg", 0.0, "sensor") * kDegToRad;
  world.sensor_to_world.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()))  // pitch up: x towards +z
          .toRotationMatrix();
  world.sensor_to_world.translation() = position;

  SimulationConfig config;
  config.seed = overrides.seed.value_or(
      static_cast<std::uint64_t>(reader.number_or(root, "seed", 1.0, "top level")));
  const double flight_length = world.flight.end_s() - world.flight.start_s();
  config.duration_s = overrides.duration_s.value_or(
      reader.number_or(root, "duration_s", flight_length, "top level"));
  if (!(config.duration_s > 0.0) || config.duration_s > 24 * 3600.0)
    throw UsageError("duration must be within (0, 86400] s, got " +
                     std::to_string(config.duration_s));
  config.clock_start_s = reader.number_or(root, "clock_start_s", 0.0, "top level");
  if (root.contains("no_return")) {
    const std::string policy = reader.string(root, "no_return", "top level");
    if (policy != "dropped" && policy != "flagged")
      reader.fail("no_return", "expected \"dropped\" or \"flagged\"");
    config.no_return = policy == "dropped" ? NoReturnPolicy::dropped : NoReturnPolicy::flagged;
  }

  // What the recording depends on, by content: a changed file changes the hash.
  const std::string seed_text = std::to_string(config.seed);
  char duration_text[32];
  std::snprintf(duration_text, sizeof duration_text, "%.9g", config.duration_s);
  std::string all = std::string(kSimulatorVersion) + '\0' + preset.text + '\0' + scene_file.text +
                    '\0' + uav_file.text + '\0' + flight.file.text + '\0' + seed_text + '\0' +
                    duration_text;

  RecordingMeta meta;
  meta.notes = reader.string(root, "description", "top level");
  meta.provenance = {
      {"generator", "uavtrack simulate"},
      {"simulator_version", kSimulatorVersion},
      {"preset", name},
      {"preset_hash", content_hash(preset.text)},
      {"scene", {{"name", world.scene.name}, {"hash", content_hash(scene_file.text)}}},
      {"uav", {{"name", world.uav->name}, {"hash", content_hash(uav_file.text)}}},
      {"trajectory", {{"source", flight.source}, {"hash", content_hash(flight.file.text)}}},
      {"seed", config.seed},
      {"duration_s", config.duration_s},
      {"input_hash", content_hash(all)},
  };
  for (const auto& [key, value] : flight.report.items()) meta.provenance["trajectory"][key] = value;
  meta.sensor.parameters = {
      {"range_noise_m", config.returns.range_noise_m},
      {"angular_noise_deg", config.returns.angular_noise_deg},
      {"divergence_deg",
       {config.returns.divergence_vertical_deg, config.returns.divergence_horizontal_deg}},
      {"footprint_samples", config.returns.footprint_samples},
      {"min_range_m", config.returns.min_range_m},
      {"false_alarm_rate", config.returns.false_alarm_rate}};
  const std::string hash = content_hash(all);
  return {Simulator(std::move(world), config), std::move(meta), hash};
}

}  // namespace uavtrack::sim
