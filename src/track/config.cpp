// TrackerConfig <-> JSON through the field lists in config.hpp. A key that is not a field is an
// error (a typo must not silently leave a default in place).
#include "uavtrack/track/config.hpp"

#include <string>

#include "uavtrack/core/error.hpp"

namespace uavtrack {

FilterKind parse_filter(const std::string& name) {
  if (const auto kind = json_io::value_of<FilterKind>(name)) return *kind;
  throw UsageError("unknown filter '" + name + "' (known: " + json_io::known_names<FilterKind>() +
                   ")");
}

std::string to_string(FilterKind kind) {
  return std::string(json_io::name_of(kind));
}

MissPolicy parse_miss_policy(const std::string& name) {
  if (const auto policy = json_io::value_of<MissPolicy>(name)) return *policy;
  throw UsageError("unknown miss policy '" + name +
                   "' (known: " + json_io::known_names<MissPolicy>() + ")");
}

std::string to_string(MissPolicy policy) {
  return std::string(json_io::name_of(policy));
}

void validate(const TrackerConfig& c) {
  try {
    json_io::validate(c);
  } catch (const UsageError& e) {
    throw UsageError(std::string("config: ") + e.what());
  }
  if (c.output.every_scan && c.miss == MissPolicy::hold)
    throw UsageError(
        "config: output.every_scan: miss \"hold\" outputs the last position, not a prediction "
        "between frames (use miss \"predict\")");
  if (c.measurement.slice_scans > 0 && !c.measurement.point_time)
    throw UsageError(
        "config: measurement.slice_scans: each slice is measured at its points' mean time, which "
        "needs measurement.point_time");
  if (const auto& a = c.integration.adaptive) {
    if (c.integration.sliding)
      throw UsageError("config: integration.adaptive: adaptive integration is tumbling only");
    if (c.integration.extra_scans != 0)
      throw UsageError(
          "config: integration.adaptive: extra_scans is for fixed windows (adaptive integration "
          "chooses each window's length)");
    if (a->min_scans > a->max_scans)
      throw UsageError("config: integration.adaptive: min_scans " + std::to_string(a->min_scans) +
                       " is above max_scans " + std::to_string(a->max_scans));
  }
}

TrackerConfig config_from_json(const nlohmann::json& j, const std::filesystem::path& source,
                               TrackerConfig base) {
  json_io::read(j, source, base);
  return base;
}

TrackerConfig config_from_json(const nlohmann::json& j, TrackerConfig base) {
  return config_from_json(j, "config", std::move(base));
}

nlohmann::json to_json(const TrackerConfig& c) {
  return json_io::write(c);
}

}  // namespace uavtrack
