#pragma once
// A UAV built from parts with real dimensions (datasets/uavs/*.json), in its body frame
// (x forward, y left, z up, origin at the centre the ground truth tracks), and the attitude a
// multirotor takes along a flight: thrust along acceleration plus gravity, yaw along the velocity.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/sim/geometry.hpp"

namespace uavtrack::sim {

struct UavModel {
  std::string name;
  std::string description;
  double size_m = 0.0;  // largest dimension as published (motor to motor)
  std::vector<Primitive> parts;
  double bounding_radius_m = 0.0;  // around the body origin, holding every part

  /// The nearest part hit by a ray given in the body frame.
  std::optional<Hit> cast_body(const Ray& body_ray, double max_range) const;
  /// The same over some of the parts (indices, ascending): the answer of cast_body() when the
  /// others cannot be hit.
  std::optional<Hit> cast_body(const Ray& body_ray, double max_range,
                               std::span<const std::uint32_t> candidates) const;
  /// The parts whose bounding sphere a ray from `body_ray.origin` whose direction is within
  /// `spread_rad` of `body_ray.direction` may pass within (any origin further along such a
  /// ray too): indices ascending into `out`, which holds parts.size(); returns how many. The
  /// others fail intersect()'s bounding-sphere test for every such ray.
  std::size_t parts_near(const Ray& body_ray, double spread_rad,
                         std::span<std::uint32_t> out) const;
};

UavModel load_uav_model(const std::filesystem::path& path);
UavModel parse_uav_model(const std::string& text, const std::filesystem::path& source);

struct AttitudeConfig {
  bool yaw_follows_velocity = true;
  double fixed_yaw_deg = 0.0;  // the heading when hovering (or always, when not following)
  // Below about this horizontal speed the heading blends smoothly back to fixed_yaw_deg.
  double yaw_blend_speed_mps = 0.3;
};

/// Body-to-world rotation for a multirotor with this velocity and acceleration (world frame).
Eigen::Matrix3d multirotor_attitude(const Eigen::Vector3d& velocity,
                                    const Eigen::Vector3d& acceleration,
                                    const AttitudeConfig& config);

}  // namespace uavtrack::sim
