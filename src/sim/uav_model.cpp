#include "uavtrack/sim/uav_model.hpp"

#include <cmath>
#include <numbers>

#include "json_support.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack::sim {

std::optional<Hit> UavModel::cast_body(const Ray& body_ray, double max_range) const {
  return nearest_hit(parts, body_ray, max_range);
}

std::optional<Hit> UavModel::cast_body(const Ray& body_ray, double max_range,
                                       std::span<const std::uint32_t> candidates) const {
  return nearest_hit(parts, candidates, body_ray, max_range);
}

std::size_t UavModel::parts_near(const Ray& body_ray, double spread_rad,
                                 std::span<std::uint32_t> out) const {
  std::size_t count = 0;
  for (std::uint32_t k = 0; k < parts.size(); ++k) {
    const Eigen::Vector3d oc = parts[k].centre - body_ray.origin;
    const double c2 = oc.squaredNorm();
    const double along = oc.dot(body_ray.direction);
    // A line within spread_rad of this one, through the same origin, passes at least
    // |oc| sin(spread) nearer the centre than this line (at any point of it). 1 um and a
    // relative 1e-9 cover passes_near()'s rounding and that of moved origins.
    const double oc_norm = std::sqrt(c2);
    const double slack = 1e-6 + 1e-9 * oc_norm;
    const double reach = parts[k].bounding_radius + oc_norm * spread_rad + slack;
    const double inside = parts[k].bounding_radius + slack;
    if (c2 <= inside * inside || c2 - along * along <= reach * reach) out[count++] = k;
  }
  return count;
}

namespace {

struct UavFile {
  std::string name;
  std::string description;
  double size_m = 0.0;
  MaterialTable materials = default_materials();
  std::vector<detail::PrimitiveFile> parts;
};

template <class V, json_io::Either<UavFile> S>
void fields(V& v, S& u) {
  v("name", u.name, json_io::required);
  v("description", u.description);
  v("size_m", u.size_m, json_io::required, json_io::Bound{0, 100, true});  // as recording.json
  v("materials", u.materials, detail::kReflectivity);
  v("parts", u.parts, json_io::required);
}

}  // namespace

UavModel parse_uav_model(const std::string& text, const std::filesystem::path& source) {
  const auto file = detail::read_as<UavFile>(text, source);
  if (file.parts.empty()) throw InputError(source, "parts", "expected a non-empty array of parts");
  UavModel model;
  model.name = file.name;
  model.description = file.description;
  model.size_m = file.size_m;
  for (std::size_t k = 0; k < file.parts.size(); ++k) {
    const std::string where = "parts[" + std::to_string(k) + "]";
    Primitive p = detail::make_primitive(file.parts[k], file.materials, source, where);
    if (p.shape == Shape::room)
      throw InputError(source, where + ".shape", "a UAV part cannot be a room");
    model.bounding_radius_m =
        std::max(model.bounding_radius_m, p.centre.norm() + p.bounding_radius);
    model.parts.push_back(p);
  }
  return model;
}

UavModel load_uav_model(const std::filesystem::path& path) {
  return parse_uav_model(read_text(path), path);
}

Eigen::Matrix3d multirotor_attitude(const Eigen::Vector3d& velocity,
                                    const Eigen::Vector3d& acceleration,
                                    const AttitudeConfig& config) {
  constexpr double kGravity = 9.80665;
  Eigen::Vector3d thrust = acceleration + Eigen::Vector3d(0, 0, kGravity);
  if (thrust.z() < 0.1 * kGravity) thrust.z() = 0.1 * kGravity;  // never upside down
  const Eigen::Vector3d z_body = thrust.normalized();
  const double fixed = config.fixed_yaw_deg * std::numbers::pi / 180.0;
  Eigen::Vector2d heading(std::cos(fixed), std::sin(fixed));
  if (config.yaw_follows_velocity) {
    // Stateless and smooth: the fixed heading weighs like yaw_blend_speed_mps of speed.
    heading = velocity.head<2>() + config.yaw_blend_speed_mps * heading;
    if (heading.norm() < 1e-9) heading = Eigen::Vector2d(std::cos(fixed), std::sin(fixed));
  }
  const Eigen::Vector3d x_course(heading.x(), heading.y(), 0.0);
  Eigen::Vector3d y_body = z_body.cross(x_course);
  if (y_body.norm() < 1e-9) y_body = Eigen::Vector3d::UnitY();
  y_body.normalize();
  const Eigen::Vector3d x_body = y_body.cross(z_body);
  Eigen::Matrix3d r;
  r.col(0) = x_body;
  r.col(1) = y_body;
  r.col(2) = z_body;
  return r;
}

}  // namespace uavtrack::sim
