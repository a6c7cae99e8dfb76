#pragma once
// The static world a simulated Horizon looks at: a ground (a plane with gentle analytic relief)
// and a list of primitives, read from a JSON data file (datasets/scenes/*.json; see
// docs/simulator.md for the format). Whatever a ray misses is sky: no return.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "uavtrack/sim/geometry.hpp"

namespace uavtrack::sim {

using MaterialTable = std::map<std::string, double>;  // name -> diffuse reflectivity 0..1

/// The built-in materials (grass, concrete, foliage, carbon, ...); files may add their own.
const MaterialTable& default_materials();

struct ReliefTerm {
  double amplitude_m = 0.0;
  Eigen::Vector2d wavevector = Eigen::Vector2d::Zero();  // rad/m
  double phase_rad = 0.0;
};

struct Ground {
  double height_m = 0.0;
  std::vector<ReliefTerm> relief;
  double reflectivity = 0.2;

  double height_at(double x, double y) const;
  double max_relief() const;  // sum of amplitudes
  /// Bounds of the relief's slope along x and y (sums of amplitude x wavenumber).
  Eigen::Vector2d max_slope() const;
  std::optional<Hit> intersect(const Ray& ray, double max_range) const;
  /// No intersect() hit is nearer than this; infinity when intersect() surely finds none.
  double nearest_possible(const Ray& ray, double max_range) const;
};

struct Scene {
  std::string name;
  std::optional<Ground> ground;
  std::vector<Primitive> primitives;

  /// The nearest surface along the ray, or nothing (sky).
  std::optional<Hit> cast(const Ray& ray, double max_range) const;
  /// The same, testing only the primitives `candidates` (ascending indices) besides the ground:
  /// equal to cast() whenever the others cannot be hit (see beam_culling.hpp).
  std::optional<Hit> cast(const Ray& ray, double max_range,
                          std::span<const std::uint32_t> candidates) const;
  /// The same, except that a ground hit at `unseen_ground_from` or beyond that would be the
  /// nearest surface may be left out (nothing returned): for a caller to whom such a hit is
  /// as good as none, this skips the ground's root finding.
  std::optional<Hit> cast(const Ray& ray, double max_range,
                          std::span<const std::uint32_t> candidates,
                          double unseen_ground_from) const;
};

/// Throws InputError naming the file and the offending key.
Scene load_scene(const std::filesystem::path& path);
Scene parse_scene(const std::string& text, const std::filesystem::path& source);

/// A scene that returns everywhere: the inside of a sphere of `radius` around the origin.
Scene sphere_scene(double radius_m, double reflectivity = 0.5);

}  // namespace uavtrack::sim
