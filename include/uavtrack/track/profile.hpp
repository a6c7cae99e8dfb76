#pragma once
// Tracker profiles: complete tracker configurations shipped as datasets/trackers/<name>.json
// (the config file format of config_from_json), so a method is named once and run by name:
//   paper    the method as the paper writes it (the defaults);
//   robust   background model, adaptive gate, mode seeking, measurement time, loss handling.
#include <filesystem>
#include <string>
#include <vector>

#include "uavtrack/track/config.hpp"

namespace uavtrack {

/// `name` is a profile in `datasets_dir`/trackers, or a path to a config file (contains '/' or
/// ends in .json). Errors: InputError naming the file (unreadable, not JSON, a bad key), or
/// UsageError for an unknown name, listing the known ones.
TrackerConfig tracker_profile(const std::string& name, const std::filesystem::path& datasets_dir);

/// A config file's keys over `base` (InputError naming the file on any problem).
TrackerConfig read_tracker_config(const std::filesystem::path& path, TrackerConfig base = {});

std::vector<std::string> list_tracker_profiles(const std::filesystem::path& datasets_dir);
/// The profiles' names joined by ", " (for help texts and errors).
std::string tracker_profile_names(const std::filesystem::path& datasets_dir);

}  // namespace uavtrack
