// The sweep's config file: the same axes as the command line, plus the base tracker parameters.
#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/sweep.hpp"

namespace uavtrack::engine {
namespace {

template <typename T>
std::vector<T> list_of(const nlohmann::json& j, const char* key, const std::filesystem::path& src) {
  const nlohmann::json& v = j.at(key);
  if (!v.is_array()) throw UsageError(src.string() + ": '" + key + "' must be a list");
  try {
    return v.get<std::vector<T>>();
  } catch (const nlohmann::json::exception&) {
    throw UsageError(src.string() + ": '" + key + "' has an entry of the wrong type");
  }
}

}  // namespace

SweepSpec spec_from_json(const nlohmann::json& j, const std::filesystem::path& source,
                         SweepSpec spec) {
  if (!j.is_object()) throw UsageError(source.string() + ": a sweep config must be a JSON object");
  static const std::vector<std::string> kKeys{
      "recordings", "filters", "scans", "modes", "backends", "radii", "tracker", "ape", "quality"};
  for (const auto& [key, value] : j.items())
    if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
      throw UsageError(source.string() + ": unknown key '" + key + "'");
  if (j.contains("recordings")) {
    spec.recordings.clear();
    for (const auto& r : list_of<std::string>(j, "recordings", source))
      spec.recordings.push_back(source.parent_path() / r);
  }
  if (j.contains("filters")) {
    spec.filters.clear();
    for (const auto& f : list_of<std::string>(j, "filters", source))
      spec.filters.push_back(parse_filter(f));
  }
  if (j.contains("scans")) spec.scans = list_of<int>(j, "scans", source);
  if (j.contains("modes")) {
    spec.sliding.clear();
    for (const auto& m : list_of<std::string>(j, "modes", source)) {
      if (m != "tumbling" && m != "sliding")
        throw UsageError(source.string() + ": mode '" + m + "' (tumbling or sliding)");
      spec.sliding.push_back(m == "sliding");
    }
  }
  if (j.contains("backends"))
    spec.backends = expand_backends(list_of<std::string>(j, "backends", source));
  if (j.contains("radii")) spec.radii = list_of<double>(j, "radii", source);
  try {
    if (j.contains("tracker")) spec.base = config_from_json(j.at("tracker"), spec.base);
    if (j.contains("ape")) {
      const auto& a = j.at("ape");
      spec.ape.align = a.value("align", spec.ape.align);
      spec.ape.correct_scale = a.value("correct_scale", spec.ape.correct_scale);
      spec.ape.t_max_diff = a.value("t_max_diff", spec.ape.t_max_diff);
    }
    if (j.contains("quality")) {
      const auto& q = j.at("quality");
      spec.quality.distance_m = q.value("distance_m", spec.quality.distance_m);
      spec.quality.loss_min_s = q.value("loss_min_s", spec.quality.loss_min_s);
    }
  } catch (const UsageError& e) {
    throw UsageError(source.string() + ": " + e.what());
  } catch (const nlohmann::json::exception& e) {
    throw UsageError(source.string() + ": " + e.what());
  }
  return spec;
}

}  // namespace uavtrack::engine
