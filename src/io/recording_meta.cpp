// recording.json <-> RecordingMeta. Keys are the field names; absent keys take their defaults
// (hand-written recordings stay short), present keys must have the right type and a sane value.
#include <cmath>
#include <string>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {

using nlohmann::json;

const char* to_string(NoReturnPolicy policy) {
  return policy == NoReturnPolicy::flagged ? "flagged" : "dropped";
}

class MetaReader {
 public:
  explicit MetaReader(const std::filesystem::path& source) : source_(source) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(source_, "key '" + key + "'", what);
  }

  const json* find(const json& object, const std::string& key) const {
    const auto it = object.find(key);
    return it == object.end() ? nullptr : &*it;
  }

  void number(const json& object, const std::string& key, double& out, const std::string& path,
              bool positive = false) const {
    const json* v = find(object, key);
    if (!v) return;
    if (!v->is_number()) fail(path, "expected a number, found " + std::string(v->type_name()));
    out = v->get<double>();
    if (!std::isfinite(out)) fail(path, "not finite");
    if (positive && !(out > 0)) fail(path, "must be positive, found " + v->dump());
  }

  void text(const json& object, const std::string& key, std::string& out,
            const std::string& path) const {
    const json* v = find(object, key);
    if (!v) return;
    if (!v->is_string()) fail(path, "expected a string, found " + std::string(v->type_name()));
    out = v->get<std::string>();
  }

  void object(const json& parent, const std::string& key, json& out,
              const std::string& path) const {
    const json* v = find(parent, key);
    if (!v) return;
    if (!v->is_object()) fail(path, "expected an object, found " + std::string(v->type_name()));
    out = *v;
  }

  const json& section(const json& parent, const std::string& key) const {
    static const json empty = json::object();
    const json* v = find(parent, key);
    if (!v) return empty;
    if (!v->is_object()) fail(key, "expected an object, found " + std::string(v->type_name()));
    return *v;
  }

  template <class Matrix>
  void matrix(const json& object, const std::string& key, Matrix& out) const {
    const json* v = find(object, key);
    if (!v) return;
    const std::string shape = std::to_string(out.rows()) + " rows of " + std::to_string(out.cols());
    const bool vector = out.cols() == 1;
    if (!v->is_array() || v->size() != static_cast<std::size_t>(out.rows()))
      fail(key, "expected " + (vector ? std::to_string(out.rows()) + " numbers" : shape));
    for (int r = 0; r < out.rows(); ++r) {
      const json& row = (*v)[r];
      if (!vector && !(row.is_array() && row.size() == static_cast<std::size_t>(out.cols())))
        fail(key, "expected " + shape);
      for (int c = 0; c < out.cols(); ++c) {
        const json& cell = vector ? row : row[c];
        if (!cell.is_number()) fail(key, "expected numbers, found " + cell.dump());
        out(r, c) = cell.get<double>();
        if (!std::isfinite(out(r, c))) fail(key, "not finite");
      }
    }
  }

 private:
  const std::filesystem::path& source_;
};

}  // namespace

nlohmann::json to_json(const RecordingMeta& meta) {
  json extrinsic = json::array();
  for (int r = 0; r < 4; ++r)
    extrinsic.push_back({meta.sensor_to_world(r, 0), meta.sensor_to_world(r, 1),
                         meta.sensor_to_world(r, 2), meta.sensor_to_world(r, 3)});
  const Eigen::Vector3d& p = meta.initial_position_world;
  return json{
      {"format_version", meta.format_version},
      {"sensor",
       {{"model", meta.sensor.model},
        {"fov_horizontal_deg", meta.sensor.fov_horizontal_deg},
        {"fov_vertical_deg", meta.sensor.fov_vertical_deg},
        {"point_rate_hz", meta.sensor.point_rate_hz},
        {"lasers", meta.sensor.lasers},
        {"parameters", meta.sensor.parameters}}},
      {"scan_period_s", meta.scan_period_s},
      {"sensor_to_world", extrinsic},
      {"target",
       {{"name", meta.target.name},
        {"size_m", meta.target.size_m},
        {"bounding_radius_m", meta.target.bounding_radius_m}}},
      {"initial_time_s", meta.initial_time_s},
      {"initial_position_world", {p.x(), p.y(), p.z()}},
      {"no_return", to_string(meta.no_return)},
      {"provenance", meta.provenance},
      {"notes", meta.notes},
  };
}

RecordingMeta meta_from_json(const nlohmann::json& j, const std::filesystem::path& source) {
  const MetaReader in(source);
  if (!j.is_object()) throw InputError(source, "byte 0", "expected a JSON object");
  RecordingMeta meta;

  const json* version = in.find(j, "format_version");
  if (!version) in.fail("format_version", "missing");
  if (!version->is_number_integer() || version->get<long long>() < 1)
    in.fail("format_version", "expected a positive integer, found " + version->dump());
  if (version->get<long long>() > kRecordingFormatVersion)
    in.fail("format_version", "format version " + version->dump() + " is newer than this reader (" +
                                  std::to_string(kRecordingFormatVersion) + ")");
  meta.format_version = version->get<int>();

  const json& sensor = in.section(j, "sensor");
  in.text(sensor, "model", meta.sensor.model, "sensor.model");
  in.number(sensor, "fov_horizontal_deg", meta.sensor.fov_horizontal_deg,
            "sensor.fov_horizontal_deg", true);
  in.number(sensor, "fov_vertical_deg", meta.sensor.fov_vertical_deg, "sensor.fov_vertical_deg",
            true);
  in.number(sensor, "point_rate_hz", meta.sensor.point_rate_hz, "sensor.point_rate_hz", true);
  if (const json* lasers = in.find(sensor, "lasers")) {
    if (!lasers->is_number_integer() || lasers->get<long long>() < 1 ||
        lasers->get<long long>() > 256)
      in.fail("sensor.lasers", "expected an integer in 1..256, found " + lasers->dump());
    meta.sensor.lasers = lasers->get<int>();
  }
  in.object(sensor, "parameters", meta.sensor.parameters, "sensor.parameters");

  in.number(j, "scan_period_s", meta.scan_period_s, "scan_period_s", true);
  in.matrix(j, "sensor_to_world", meta.sensor_to_world);
  if (!meta.sensor_to_world.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
    in.fail("sensor_to_world", "last row must be 0 0 0 1 (a rigid transform)");

  const json& target = in.section(j, "target");
  in.text(target, "name", meta.target.name, "target.name");
  in.number(target, "size_m", meta.target.size_m, "target.size_m", true);
  in.number(target, "bounding_radius_m", meta.target.bounding_radius_m, "target.bounding_radius_m",
            true);

  in.number(j, "initial_time_s", meta.initial_time_s, "initial_time_s");
  in.matrix(j, "initial_position_world", meta.initial_position_world);

  std::string no_return = to_string(meta.no_return);
  in.text(j, "no_return", no_return, "no_return");
  if (no_return == "flagged")
    meta.no_return = NoReturnPolicy::flagged;
  else if (no_return == "dropped")
    meta.no_return = NoReturnPolicy::dropped;
  else
    in.fail("no_return", "expected \"dropped\" or \"flagged\", found \"" + no_return + "\"");

  in.object(j, "provenance", meta.provenance, "provenance");
  in.text(j, "notes", meta.notes, "notes");
  return meta;
}

}  // namespace uavtrack
