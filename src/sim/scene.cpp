#include "uavtrack/sim/scene.hpp"
#include "uavtrack/core/units.hpp"

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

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

Eigen::Vector2d Ground::max_slope() const {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const ReliefTerm& r : relief) sum += std::abs(r.amplitude_m) * r.wavevector.cwiseAbs();
  return sum;
}

double Ground::nearest_possible(const Ray& ray, double max_range) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  const double top = height_m + max_relief();
  if (d.z() >= 0.0 && o.z() > top) return kNever;
  if (d.z() > -1e-9) return kNever;  // level or rising rays from above never come down
  const double lo = std::max(0.0, (o.z() - top) / -d.z());  // where the ray passes the top
  return lo >= max_range ? kNever : lo;
}

std::optional<Hit> Ground::intersect(const Ray& ray, double max_range) const {
  const Eigen::Vector3d& o = ray.origin;
  const Eigen::Vector3d& d = ray.direction;
  // The crossing lies between the relief's top and bottom. Newton from the flat plane's
  // crossing converges in two or three steps on gentle relief; a step leaving the bracket
  // falls back to bisection, so grazing rays stay safe.
  double lo = nearest_possible(ray, max_range);
  if (lo == std::numeric_limits<double>::infinity()) return std::nullopt;
  const double bottom = height_m - max_relief();
  double hi = (o.z() - bottom) / -d.z();
  if (lo == 0.0 && o.z() - height_at(o.x(), o.y()) < 0.0) return std::nullopt;  // underground
  double t = std::clamp((o.z() - height_m) / -d.z(), lo, hi);
  Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  // of the relief at o + t d, once converged
  bool converged = false;
  for (int k = 0; k < 20; ++k) {
    const Eigen::Vector3d p = o + t * d;
    double h = height_m, slope = 0.0;  // slope: dh/dt along the ray
    gradient.setZero();
    for (const ReliefTerm& r : relief) {
      const double phase = r.wavevector.x() * p.x() + r.wavevector.y() * p.y() + r.phase_rad;
      h += r.amplitude_m * std::sin(phase);
      const double amplitude_cos = r.amplitude_m * std::cos(phase);
      slope += amplitude_cos * (r.wavevector.x() * d.x() + r.wavevector.y() * d.y());
      gradient += amplitude_cos * r.wavevector;
    }
    const double f = p.z() - h;
    if (std::abs(f) < 1e-4) {
      converged = true;
      break;
    }
    (f > 0.0 ? lo : hi) = t;
    const double derivative = d.z() - slope;
    const double newton = derivative < 0.0 ? t - f / derivative : -1.0;
    t = newton > lo && newton < hi ? newton : 0.5 * (lo + hi);
  }
  if (t <= 0.0 || t >= max_range) return std::nullopt;
  const Eigen::Vector3d p = o + t * d;
  if (!converged) {  // t moved after the last evaluation
    gradient.setZero();
    for (const ReliefTerm& r : relief)
      gradient += r.amplitude_m *
                  std::cos(r.wavevector.x() * p.x() + r.wavevector.y() * p.y() + r.phase_rad) *
                  r.wavevector;
  }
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

std::optional<Hit> Scene::cast(const Ray& ray, double max_range,
                               std::span<const std::uint32_t> candidates) const {
  std::optional<Hit> best;
  double limit = max_range;
  if (ground) {
    best = ground->intersect(ray, limit);
    if (best) limit = best->range;
  }
  // In scene order, as nearest_hit: the first of equally near surfaces wins either way.
  if (auto hit = nearest_hit(primitives, candidates, ray, limit)) best = hit;
  return best;
}

std::optional<Hit> Scene::cast(const Ray& ray, double max_range,
                               std::span<const std::uint32_t> candidates,
                               double unseen_ground_from) const {
  if (!ground) return cast(ray, max_range, candidates);
  const double lo = ground->nearest_possible(ray, max_range);
  if (lo < unseen_ground_from) return cast(ray, max_range, candidates);
  // Every ground hit is at lo or beyond: a primitive nearer than lo wins as in cast(); none
  // leaves at most an unseen ground hit; one beyond lo needs the ground to tell which is nearer
  // (the ground first on a tie, as cast() has it).
  std::optional<Hit> hit = nearest_hit(primitives, candidates, ray, max_range);
  if (!hit || hit->range < lo) return hit;
  std::optional<Hit> g = ground->intersect(ray, max_range);
  return g && g->range <= hit->range ? g : hit;
}

namespace {

struct ReliefFile {
  double amplitude_m = 0.0;
  double wavelength_m = 1.0;
  double heading_deg = 0.0;
  double phase_deg = 0.0;
};

template <class V, json_io::Either<ReliefFile> S>
void fields(V& v, S& r) {
  v("amplitude_m", r.amplitude_m, json_io::required, json_io::within(-1000, 1000));
  v("wavelength_m", r.wavelength_m, json_io::required, detail::kSizeM);
  v("heading_deg", r.heading_deg, detail::kAngleDeg);
  v("phase_deg", r.phase_deg, detail::kAngleDeg);
}

struct GroundFile {
  double height_m = 0.0;
  std::string material;
  std::vector<ReliefFile> relief;
};

template <class V, json_io::Either<GroundFile> S>
void fields(V& v, S& g) {
  v("height_m", g.height_m, detail::kPlaceM);
  v("material", g.material, json_io::required);
  v("relief", g.relief);
}

struct SceneFile {
  std::string name;
  std::string description;
  MaterialTable materials = default_materials();
  std::optional<GroundFile> ground;
  std::vector<detail::PrimitiveFile> objects;
};

template <class V, json_io::Either<SceneFile> S>
void fields(V& v, S& s) {
  v("name", s.name, json_io::required);
  v("description", s.description);
  v("materials", s.materials, detail::kReflectivity);
  v("ground", s.ground);
  v("objects", s.objects);
}


}  // namespace

Scene parse_scene(const std::string& text, const std::filesystem::path& source) {
  const auto file = detail::read_as<SceneFile>(text, source);
  Scene scene;
  scene.name = file.name;
  if (file.ground) {
    Ground ground;
    ground.height_m = file.ground->height_m;
    ground.reflectivity = detail::material_reflectivity(file.materials, file.ground->material,
                                                        source, "ground.material");
    for (const ReliefFile& r : file.ground->relief) {
      ReliefTerm term;
      term.amplitude_m = r.amplitude_m;
      const double heading = r.heading_deg * kDegToRad;
      term.wavevector = 2.0 * std::numbers::pi / r.wavelength_m *
                        Eigen::Vector2d(std::cos(heading), std::sin(heading));
      term.phase_rad = r.phase_deg * kDegToRad;
      ground.relief.push_back(term);
    }
    scene.ground = ground;
  }
  for (std::size_t k = 0; k < file.objects.size(); ++k)
    scene.primitives.push_back(detail::make_primitive(file.objects[k], file.materials, source,
                                                      "objects[" + std::to_string(k) + "]"));
  return scene;
}

Scene load_scene(const std::filesystem::path& path) {
  return parse_scene(read_text(path), path);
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
