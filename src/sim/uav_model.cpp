#include "uavtrack/sim/uav_model.hpp"

#include <cmath>
#include <numbers>

#include "json_support.hpp"

namespace uavtrack::sim {

std::optional<Hit> UavModel::cast_body(const Ray& body_ray, double max_range) const {
  return nearest_hit(parts, body_ray, max_range);
}

UavModel parse_uav_model(const std::string& text, const std::filesystem::path& source) {
  const detail::JsonReader reader(source);
  const nlohmann::json root = reader.parse(text);
  const MaterialTable materials = reader.materials(root);
  UavModel model;
  model.name = reader.string(root, "name", "top level");
  if (root.contains("description"))
    model.description = reader.string(root, "description", "top level");
  model.size_m = reader.number(root, "size_m", "top level");
  if (!(model.size_m > 0.0)) reader.fail("size_m", "must be positive");
  if (!root.contains("parts") || !root.at("parts").is_array() || root.at("parts").empty())
    reader.fail("parts", "expected a non-empty array of parts");
  const auto& parts = root.at("parts");
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const std::string where = "parts[" + std::to_string(k) + "]";
    Primitive p = reader.primitive(parts[k], materials, where);
    if (p.shape == Shape::room) reader.fail(where + ".shape", "a UAV part cannot be a room");
    model.bounding_radius_m =
        std::max(model.bounding_radius_m, p.centre.norm() + p.bounding_radius);
    model.parts.push_back(p);
  }
  return model;
}

UavModel load_uav_model(const std::filesystem::path& path) {
  return parse_uav_model(detail::read_text(path), path);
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
