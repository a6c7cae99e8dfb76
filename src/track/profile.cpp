// Tracker profiles and config files (see profile.hpp).
#include "uavtrack/track/profile.hpp"

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/json_reader.hpp"

namespace uavtrack {

namespace fs = std::filesystem;

TrackerConfig read_tracker_config(const fs::path& path, TrackerConfig base) {
  return config_from_json(json_io::read_file(path), path, std::move(base));
}

std::vector<std::string> list_tracker_profiles(const fs::path& datasets_dir) {
  return json_io::file_stems(datasets_dir / "trackers");
}

std::string tracker_profile_names(const fs::path& datasets_dir) {
  std::string known;
  for (const std::string& n : list_tracker_profiles(datasets_dir))
    known += (known.empty() ? "" : ", ") + n;
  return known;
}

TrackerConfig tracker_profile(const std::string& name, const fs::path& datasets_dir) {
  if (name.find('/') != std::string::npos || name.ends_with(".json"))
    return read_tracker_config(name);
  const fs::path path = datasets_dir / "trackers" / (name + ".json");
  if (!fs::exists(path))
    throw UsageError("unknown tracker profile '" + name +
                     "' (known: " + tracker_profile_names(datasets_dir) + ")");
  return read_tracker_config(path);
}

}  // namespace uavtrack
