#include "json_support.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "uavtrack/core/error.hpp"

namespace uavtrack::sim::detail {

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "open", "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

nlohmann::json JsonReader::parse(const std::string& text) const {
  try {
    nlohmann::json j = nlohmann::json::parse(text);
    if (!j.is_object()) fail("top level", "expected a JSON object");
    return j;
  } catch (const nlohmann::json::parse_error& e) {
    fail(at_byte(e.byte), "invalid JSON");
  }
}

void JsonReader::fail(const std::string& where, const std::string& what) const {
  throw InputError(file_, where, what);
}

double JsonReader::number(const nlohmann::json& j, const std::string& key,
                          const std::string& where) const {
  if (!j.contains(key)) fail(where, "missing \"" + key + "\"");
  const auto& v = j.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    fail(where + "." + key, "expected a finite number");
  return v.get<double>();
}

double JsonReader::number_or(const nlohmann::json& j, const std::string& key, double fallback,
                             const std::string& where) const {
  return j.contains(key) ? number(j, key, where) : fallback;
}

std::string JsonReader::string(const nlohmann::json& j, const std::string& key,
                               const std::string& where) const {
  if (!j.contains(key)) fail(where, "missing \"" + key + "\"");
  if (!j.at(key).is_string()) fail(where + "." + key, "expected a string");
  return j.at(key).get<std::string>();
}

Eigen::Vector3d JsonReader::vec3(const nlohmann::json& j, const std::string& key,
                                 const std::string& where) const {
  if (!j.contains(key)) fail(where, "missing \"" + key + "\"");
  const auto& v = j.at(key);
  if (!v.is_array() || v.size() != 3) fail(where + "." + key, "expected [x, y, z]");
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[static_cast<std::size_t>(i)].is_number())
      fail(where + "." + key, "expected [x, y, z] numbers");
    out[i] = v[static_cast<std::size_t>(i)].get<double>();
    if (!std::isfinite(out[i])) fail(where + "." + key, "not finite");
  }
  return out;
}

const nlohmann::json& JsonReader::object(const nlohmann::json& j, const std::string& key,
                                         const std::string& where) const {
  if (!j.contains(key)) fail(where, "missing \"" + key + "\"");
  if (!j.at(key).is_object()) fail(where + "." + key, "expected an object");
  return j.at(key);
}

MaterialTable JsonReader::materials(const nlohmann::json& root) const {
  MaterialTable table = default_materials();
  if (!root.contains("materials")) return table;
  const auto& m = object(root, "materials", "top level");
  for (const auto& [name, value] : m.items()) {
    const double r = number(m, name, "materials");
    if (r < 0.0 || r > 1.0) fail("materials." + name, "reflectivity must be within 0..1");
    table[name] = r;
    (void)value;
  }
  return table;
}

Primitive JsonReader::primitive(const nlohmann::json& j, const MaterialTable& materials,
                                const std::string& where) const {
  if (!j.is_object()) fail(where, "expected an object");
  Primitive p;
  const std::string shape = string(j, "shape", where);
  p.centre = vec3(j, "centre", where);
  auto positive = [&](const std::string& key) {
    const double v = number(j, key, where);
    if (!(v > 0.0)) fail(where + "." + key, "must be positive");
    return v;
  };
  if (shape == "box" || shape == "room") {
    p.shape = shape == "box" ? Shape::box : Shape::room;
    p.size = vec3(j, "half_extents", where);
    if ((p.size.array() <= 0.0).any()) fail(where + ".half_extents", "must be positive");
  } else if (shape == "cylinder" || shape == "disc") {
    // A disc is a cylinder given by its thickness: a propeller's swept disc, a wheel.
    p.shape = Shape::cylinder;
    const double r = positive("radius");
    const double half = shape == "disc" ? 0.5 * positive("thickness") : 0.5 * positive("length");
    p.size = {r, r, half};
  } else if (shape == "sphere") {
    p.shape = Shape::sphere;
    const double r = positive("radius");
    p.size = {r, r, r};
  } else {
    fail(where + ".shape", "unknown shape \"" + shape + "\" (box, room, cylinder, disc, sphere)");
  }
  if (j.contains("axis")) {
    p.rotation = rotation_from_z(vec3(j, "axis", where));
  } else if (j.contains("yaw_deg")) {
    p.rotation = Eigen::AngleAxisd(number(j, "yaw_deg", where) * std::numbers::pi / 180.0,
                                   Eigen::Vector3d::UnitZ())
                     .toRotationMatrix();
  }
  if (j.contains("reflectivity")) {
    p.reflectivity = number(j, "reflectivity", where);
  } else {
    const std::string material = string(j, "material", where);
    const auto found = materials.find(material);
    if (found == materials.end())
      fail(where + ".material", "unknown material \"" + material + "\"");
    p.reflectivity = found->second;
  }
  if (p.reflectivity < 0.0 || p.reflectivity > 1.0)
    fail(where + ".reflectivity", "must be within 0..1");
  p.fill = number_or(j, "fill", 1.0, where);
  if (p.fill <= 0.0 || p.fill > 1.0) fail(where + ".fill", "must be within (0, 1]");
  p.finalize();
  return p;
}

}  // namespace uavtrack::sim::detail
