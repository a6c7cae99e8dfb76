#include "json_support.hpp"

#include <Eigen/Geometry>
#include <numbers>

#include "uavtrack/core/error.hpp"

namespace uavtrack::sim::detail {
namespace {

template <class T>
const T& given(const std::optional<T>& value, const std::filesystem::path& file,
               const std::string& where, const char* key) {
  if (!value) throw InputError(file, where + "." + key, "missing");
  return *value;
}

}  // namespace

double material_reflectivity(const MaterialTable& materials, const std::string& name,
                             const std::filesystem::path& file, const std::string& where) {
  const auto found = materials.find(name);
  if (found == materials.end()) throw InputError(file, where, "unknown material \"" + name + "\"");
  return found->second;
}

Primitive make_primitive(const PrimitiveFile& f, const MaterialTable& materials,
                         const std::filesystem::path& file, const std::string& where) {
  Primitive p;
  p.centre = f.centre;
  switch (f.shape) {
    case ShapeName::box:
    case ShapeName::room:
      p.shape = f.shape == ShapeName::box ? Shape::box : Shape::room;
      p.size = given(f.half_extents, file, where, "half_extents");
      break;
    case ShapeName::cylinder:
    case ShapeName::disc: {
      p.shape = Shape::cylinder;
      const double r = given(f.radius, file, where, "radius");
      const double half = f.shape == ShapeName::disc
                              ? 0.5 * given(f.thickness, file, where, "thickness")
                              : 0.5 * given(f.length, file, where, "length");
      p.size = {r, r, half};
      break;
    }
    case ShapeName::sphere:
      p.size = Eigen::Vector3d::Constant(given(f.radius, file, where, "radius"));
      p.shape = Shape::sphere;
      break;
  }
  if (f.axis) {
    p.rotation = rotation_from_z(*f.axis);
  } else if (f.yaw_deg) {
    p.rotation = Eigen::AngleAxisd(*f.yaw_deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ())
                     .toRotationMatrix();
  }
  p.reflectivity =
      f.reflectivity ? *f.reflectivity
                     : material_reflectivity(materials, given(f.material, file, where, "material"),
                                             file, where + ".material");
  p.fill = f.fill;
  p.finalize();
  return p;
}

}  // namespace uavtrack::sim::detail
