#pragma once
// What the simulator's data files share: primitives (scene objects, UAV parts) and material
// tables, as the files spell them, for json_io's reader. Every error names the file and the key.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>

#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/sim/geometry.hpp"
#include "uavtrack/sim/scene.hpp"

namespace uavtrack::sim::detail {

enum class ShapeName { box, room, cylinder, disc, sphere };
inline constexpr json_io::Name<ShapeName> kShapeNames[] = {{ShapeName::box, "box"},
                                                           {ShapeName::room, "room"},
                                                           {ShapeName::cylinder, "cylinder"},
                                                           {ShapeName::disc, "disc"},
                                                           {ShapeName::sphere, "sphere"}};
constexpr std::span<const json_io::Name<ShapeName>> names(ShapeName) {
  return kShapeNames;
}

/// Physical ranges of the simulator's files (docs/simulator.md): a scene spans at most 10 km
/// (a recording's extrinsic reaches that far), a size is positive and no larger, an angle turns
/// at most once either way, a time or a gap lasts at most a day.
inline constexpr json_io::Bound kPlaceM = json_io::within(-1e4, 1e4);
inline constexpr json_io::Bound kSizeM{0, 1e4, true};
inline constexpr json_io::Bound kAngleDeg = json_io::within(-360, 360);
inline constexpr json_io::Bound kDayS = json_io::within(0, 86400);

/// {"shape", "centre", sizes by shape, "material" or "reflectivity", "fill", "yaw_deg" or
/// "axis"}; "name" only labels the primitive for whoever reads the file.
struct PrimitiveFile {
  std::string name;
  ShapeName shape = ShapeName::box;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::optional<Eigen::Vector3d> half_extents;  // box, room
  std::optional<double> radius;                 // cylinder, disc, sphere
  std::optional<double> length;                 // cylinder
  std::optional<double> thickness;              // disc: a propeller's swept disc, a wheel
  std::optional<std::string> material;
  std::optional<double> reflectivity;
  double fill = 1.0;
  std::optional<double> yaw_deg;
  std::optional<Eigen::Vector3d> axis;
};

template <class V, json_io::Either<PrimitiveFile> S>
void fields(V& v, S& p) {
  v("name", p.name);
  v("shape", p.shape, json_io::required);
  v("centre", p.centre, json_io::required, kPlaceM);
  v("half_extents", p.half_extents, kSizeM);
  v("radius", p.radius, kSizeM);
  v("length", p.length, kSizeM);
  v("thickness", p.thickness, kSizeM);
  v("material", p.material);
  v("reflectivity", p.reflectivity, json_io::within(0, 1));
  v("fill", p.fill, json_io::Bound{0, 1, true});
  v("yaw_deg", p.yaw_deg, kAngleDeg);
  v("axis", p.axis);
}

/// A file's "materials" (name -> reflectivity) start as the built-in table and override it.
inline constexpr json_io::Bound kReflectivity = json_io::within(0, 1);

/// One primitive of `file` at key path `where` ("objects[3]").
Primitive make_primitive(const PrimitiveFile& p, const MaterialTable& materials,
                         const std::filesystem::path& file, const std::string& where);

/// The reflectivity of material `name`; InputError at `where` when it is unknown.
double material_reflectivity(const MaterialTable& materials, const std::string& name,
                             const std::filesystem::path& file, const std::string& where);

/// Parses `text` (from `source`) into a file struct with json_io's reader.
template <class File>
File read_as(const std::string& text, const std::filesystem::path& source) {
  File file;
  json_io::read(json_io::parse(text, source), source, file);
  return file;
}

}  // namespace uavtrack::sim::detail
