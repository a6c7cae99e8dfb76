#include "uavtrack/sim/scene.hpp"

#include <cmath>
#include <numbers>

#include "json_support.hpp"

namespace uavtrack::sim {

const MaterialTable& default_materials() {
  // Diffuse reflectivity at 905 nm, typical values (Lambertian targets).
  static const MaterialTable table = {
      {"asphalt", 0.10},       {"grass", 0.25},          {"soil", 0.20},
      {"concrete", 0.35},      {"brick", 0.30},          {"painted-wall", 0.75},
      {"bark", 0.20},          {"foliage", 0.40},        {"metal", 0.45},
      {"car-paint", 0.40},     {"glass", 0.05},          {"floor", 0.30},
      {"carbon", 0.08},        {"plastic-black", 0.06},  {"plastic-grey", 0.30},
      {"plastic-white", 0.70}, {"plastic-orange", 0.50}, {"rubber", 0.05},
      {"fabric", 0.40},        {"wood", 0.35},
  };
  return table;
}

double Ground::height_at(double x, double y) const {
  double h = height_m;
  for (const ReliefTerm& r : relief)
    h += r.amplitude_m * std::sin(r.wavevector.x() * x + r.wavevector.y() * y + r.phase_rad);
  return h;
}

double Ground::max_relief() const {
  double sum = 0.0;
  for (const ReliefTerm& r : relief) sum += std::abs(r.amplitude_m);
  return sum;
}

std::optional<Hit> Ground::intersect(const Ray& ray, double max_range) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  const double top = height_m + max_relief();
  const double bottom = height_m - max_relief();
  if (d.z() >= 0.0 && o.z() > top) return std::nullopt;
  if (d.z() > -1e-9) return std::nullopt;  // level or rising rays from above never come down
  // The crossing lies between the relief's top and bottom. Newton from the flat plane's
  // crossing converges in two or three steps on gentle relief; a step leaving the bracket
  // falls back to bisection, so grazing rays stay safe.
  double lo = std::max(0.0, (o.z() - top) / -d.z());
  double hi = (o.z() - bottom) / -d.z();
  if (lo >= max_range) return std::nullopt;
  if (o.z() - height_at(o.x(), o.y()) < 0.0 && lo == 0.0) return std::nullopt;  // underground
  double t = std::clamp((o.z() - height_m) / -d.z(), lo, hi);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d p = o + t * d;
    double h = height_m, slope = 0.0;  // slope: dh/dt along the ray
    for (const ReliefTerm& r : relief) {
      const double phase = r.wavevector.x() * p.x() + r.wavevector.y() * p.y() + r.phase_rad;
      h += r.amplitude_m * std::sin(phase);
      slope +=
          r.amplitude_m * std::cos(phase) * (r.wavevector.x() * d.x() + r.wavevector.y() * d.y());
    }
    const double f = p.z() - h;
    if (std::abs(f) < 1e-4) break;
    (f > 0.0 ? lo : hi) = t;
    const double derivative = d.z() - slope;
    const double newton = derivative < 0.0 ? t - f / derivative : -1.0;
    t = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
  }
  if (t <= 0.0 || t >= max_range) return std::nullopt;
  const Eigen::Vector3d p = o + t * d;
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();
  for (const ReliefTerm& r : relief)
    gradient += r.amplitude_m *
                std::cos(r.wavevector.x() * p.x() + r.wavevector.y() * p.y() + r.phase_rad) *
                r.wavevector;
  Hit hit;
  hit.range = t;
  hit.normal = Eigen::Vector3d(-gradient.x(), -gradient.y(), 1.0).normalized();
  hit.reflectivity = reflectivity;
  return hit;
}

std::optional<Hit> Scene::cast(const Ray& ray, double max_range) const {
  std::optional<Hit> best;
  double limit = max_range;
  if (ground) {
    best = ground->intersect(ray, limit);
    if (best) limit = best->range;
  }
  if (auto hit = nearest_hit(primitives, ray, limit)) best = hit;
  return best;
}

Scene parse_scene(const std::string& text, const std::filesystem::path& source) {
  const detail::JsonReader reader(source);
  const nlohmann::json root = reader.parse(text);
  const MaterialTable materials = reader.materials(root);
  Scene scene;
  scene.name = reader.string(root, "name", "top level");
  if (root.contains("ground")) {
    const auto& g = reader.object(root, "ground", "top level");
    Ground ground;
    ground.height_m = reader.number_or(g, "height_m", 0.0, "ground");
    const std::string material = reader.string(g, "material", "ground");
    const auto found = materials.find(material);
    if (found == materials.end())
      reader.fail("ground.material", "unknown material \"" + material + "\"");
    ground.reflectivity = found->second;
    if (g.contains("relief")) {
      if (!g.at("relief").is_array()) reader.fail("ground.relief", "expected an array");
      for (std::size_t k = 0; k < g.at("relief").size(); ++k) {
        const auto& r = g.at("relief")[k];
        const std::string where = "ground.relief[" + std::to_string(k) + "]";
        if (!r.is_object()) reader.fail(where, "expected an object");
        ReliefTerm term;
        term.amplitude_m = reader.number(r, "amplitude_m", where);
        const double wavelength = reader.number(r, "wavelength_m", where);
        if (!(wavelength > 0.0)) reader.fail(where + ".wavelength_m", "must be positive");
        const double heading =
            reader.number_or(r, "heading_deg", 0.0, where) * std::numbers::pi / 180.0;
        term.wavevector = 2.0 * std::numbers::pi / wavelength *
                          Eigen::Vector2d(std::cos(heading), std::sin(heading));
        term.phase_rad = reader.number_or(r, "phase_deg", 0.0, where) * std::numbers::pi / 180.0;
        ground.relief.push_back(term);
      }
    }
    scene.ground = ground;
  }
  if (root.contains("objects")) {
    if (!root.at("objects").is_array()) reader.fail("objects", "expected an array");
    const auto& objects = root.at("objects");
    for (std::size_t k = 0; k < objects.size(); ++k)
      scene.primitives.push_back(
          reader.primitive(objects[k], materials, "objects[" + std::to_string(k) + "]"));
  }
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  return parse_scene(detail::read_text(path), path);
}

Scene sphere_scene(double radius_m, double reflectivity) {
  Primitive sphere;
  sphere.shape = Shape::sphere;
  sphere.size = Eigen::Vector3d::Constant(radius_m);
  sphere.reflectivity = reflectivity;
  sphere.finalize();
  Scene scene;
  scene.name = "sphere";
  scene.primitives.push_back(sphere);
  return scene;
}

}  // namespace uavtrack::sim
