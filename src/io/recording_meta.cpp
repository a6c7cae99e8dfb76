// recording.json <-> RecordingMeta through one field list per struct.
#include <string>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {

template <class V, json_io::Either<SensorInfo> S>
void fields(V& v, S& sensor) {
  v("model", sensor.model);
  v("fov_horizontal_deg", sensor.fov_horizontal_deg, json_io::positive);
  v("fov_vertical_deg", sensor.fov_vertical_deg, json_io::positive);
  v("point_rate_hz", sensor.point_rate_hz, json_io::positive);
  v("lasers", sensor.lasers, json_io::within(1, 256));
  v("parameters", sensor.parameters);  // checked by meta_from_json for a Horizon
}

template <class V, json_io::Either<TargetInfo> S>
void fields(V& v, S& target) {
  v("name", target.name);
  v("size_m", target.size_m, json_io::positive);
  v("bounding_radius_m", target.bounding_radius_m, json_io::positive);
}

template <class V, json_io::Either<RecordingMeta> S>
void fields(V& v, S& meta) {
  v("format_version", meta.format_version, json_io::required, json_io::at_least(1));
  v("sensor", meta.sensor);
  v("scan_period_s", meta.scan_period_s, json_io::positive);
  v("sensor_to_world", meta.sensor_to_world);
  v("target", meta.target);
  v("initial_time_s", meta.initial_time_s);
  v("initial_position_world", meta.initial_position_world);
  v("no_return", meta.no_return);
  // Free-form by design: what produced the recording (simulator preset and hashes, or importer,
  // source file and its hash) differs per producer and is only ever shown, never interpreted.
  v("provenance", meta.provenance);
  v("notes", meta.notes);
  v("calibration", meta.calibration);
}

nlohmann::json to_json(const RecordingMeta& meta) {
  return json_io::write(meta);
}

RecordingMeta meta_from_json(const nlohmann::json& j, const std::filesystem::path& source) {
  // A newer format is named as such before its keys are found unknown.
  if (j.is_object() && j.contains("format_version") && j["format_version"].is_number_integer() &&
      j["format_version"].get<long long>() > kRecordingFormatVersion)
    throw InputError(source, "format_version",
                     "format version " + j["format_version"].dump() +
                         " is newer than this reader (" + std::to_string(kRecordingFormatVersion) +
                         ")");
  RecordingMeta meta;
  json_io::read(j, source, meta);
  if (!meta.sensor_to_world.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1)))
    throw InputError(source, "sensor_to_world", "last row must be 0 0 0 1 (a rigid transform)");
  if (meta.sensor.model == kHorizonModel && !meta.sensor.parameters.empty()) {
    HorizonParameters parameters;
    json_io::read(meta.sensor.parameters, source, parameters, "sensor.parameters");
  }
  return meta;
}

}  // namespace uavtrack
