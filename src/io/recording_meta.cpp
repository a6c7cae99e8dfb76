// recording.json <-> RecordingMeta through one field list per struct.
#include <charconv>
#include <optional>
#include <string>

#include "uavtrack/core/error.hpp"
#include "recording_targets.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {

// The physical range of every number (docs/recording-format.md, "Ranges"): wide enough for any
// LiDAR and target, narrow enough that nothing computed from them overflows or loops for ages
// (a scan period of 1e308 s made `info` print a 309-digit duration).
namespace meta_range {
using json_io::Bound;
constexpr Bound fov_horizontal_deg{0, 360, true};
constexpr Bound fov_vertical_deg{0, 180, true};
constexpr Bound point_rate_hz{0, 1e8, true};  // 100 M points/s: 40 times a 128-beam spinner
// At most 1 s: offset_ns may reach 4 periods and is a u32 of nanoseconds (4.29 s).
constexpr Bound scan_period_s{1e-4, 1};
constexpr Bound target_m{0, 100, true};
constexpr Bound clock_s{-kMaxStampS, kMaxStampS};
constexpr Bound world_m{-kMaxWorldCoordinateM, kMaxWorldCoordinateM};
}  // namespace meta_range

template <class V, json_io::Either<SensorInfo> S>
void fields(V& v, S& sensor) {
  v("model", sensor.model);
  v("fov_horizontal_deg", sensor.fov_horizontal_deg, meta_range::fov_horizontal_deg);
  v("fov_vertical_deg", sensor.fov_vertical_deg, meta_range::fov_vertical_deg);
  v("point_rate_hz", sensor.point_rate_hz, meta_range::point_rate_hz);
  v("lasers", sensor.lasers, json_io::within(1, 256));
  v("parameters", sensor.parameters);  // checked by meta_from_json for a Horizon
  v("version", sensor.model_version, json_io::within(0, 1000000), json_io::written_unless(0));
  v("approximate", sensor.approximate, json_io::written_unless(false));
  // Added later: left out while empty (a simulation's), so every recording.json written before
  // keeps its bytes.
  v("message_type", sensor.message_type, json_io::written_unless(std::string()));
  v("topic", sensor.topic, json_io::written_unless(std::string()));
  v("elevation_range_deg", sensor.elevation_range_deg, json_io::within(-90, 90));  // if set
}

template <class V, json_io::Either<TargetInfo> S>
void fields(V& v, S& target) {
  v("name", target.name);
  v("size_m", target.size_m, meta_range::target_m);
  v("bounding_radius_m", target.bounding_radius_m, meta_range::target_m);
}

template <class V, json_io::Either<ActorInfo> S>
void fields(V& v, S& actor) {
  v("name", actor.name, json_io::required);
  v("model", actor.model);
  v("size_m", actor.size_m, meta_range::target_m);
  v("bounding_radius_m", actor.bounding_radius_m, meta_range::target_m);
  v("start_time_s", actor.start_time_s, meta_range::clock_s);
  v("start_position_world", actor.start_position_world, meta_range::world_m);
  v("ground_truth", actor.ground_truth, json_io::required);
}

template <class V, json_io::Either<RecordingMeta> S>
void fields(V& v, S& meta) {
  v("format_version", meta.format_version, json_io::required, json_io::at_least(1));
  v("sensor", meta.sensor);
  v("scan_period_s", meta.scan_period_s, meta_range::scan_period_s);
  v("sensor_to_world", meta.sensor_to_world);  // rigid: checked by meta_from_json
  v("target", meta.target);
  v("initial_time_s", meta.initial_time_s, meta_range::clock_s);
  v("initial_position_world", meta.initial_position_world, meta_range::world_m);
  v("no_return", meta.no_return);
  // Free-form by design: what produced the recording (simulator preset and hashes, or importer,
  // source file and its hash) differs per producer and is only ever shown, never interpreted.
  v("provenance", meta.provenance);
  v("notes", meta.notes);
  v("calibration", meta.calibration);
  // Added later: written only for recordings of several targets (a single target's file keeps
  // its bytes).
  v("targets", meta.targets, json_io::written_if(!meta.targets.empty()));
}

namespace {

std::string number_text(double value) {
  char buffer[32];
  return {buffer, std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general, 3).ptr};
}

}  // namespace

std::optional<std::string> rigid_transform_problem(const Eigen::Matrix4d& transform) {
  if (!transform.allFinite()) return "not finite";
  if (transform.row(3) != Eigen::RowVector4d(0, 0, 0, 1))
    return "not a rigid transform (last row must be 0 0 0 1)";
  const Eigen::Matrix3d rotation = transform.topLeftCorner<3, 3>();
  const double skew =
      (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (!(skew <= kRigidTolerance))
    return "the rotation is not orthonormal (R^T R differs from I by " + number_text(skew) +
           ", at most " + number_text(kRigidTolerance) + ")";
  if (!(rotation.determinant() > 0)) return "the rotation is a reflection (determinant -1)";
  const double shift = transform.topRightCorner<3, 1>().norm();
  if (!(shift <= kMaxTranslationM))
    return "the translation is " + number_text(shift) + " m, beyond " +
           number_text(kMaxTranslationM) + " m";
  return std::nullopt;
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
  if (auto problem = rigid_transform_problem(meta.sensor_to_world))
    throw InputError(source, "sensor_to_world", *problem);
  if (const auto& band = meta.sensor.elevation_range_deg; band && !((*band)[0] < (*band)[1]))
    throw InputError(source, "sensor.elevation_range_deg",
                     "the low end must be below the high end");
  if (meta.sensor.model == kHorizonModel && !meta.sensor.parameters.empty()) {
    HorizonParameters parameters;
    json_io::read(meta.sensor.parameters, source, parameters, "sensor.parameters");
  }
  check_targets(meta, source);
  return meta;
}

}  // namespace uavtrack
