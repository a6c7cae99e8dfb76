#pragma once
// Reading the simulator's data files: every error names the file and the key.
#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "uavtrack/sim/geometry.hpp"
#include "uavtrack/sim/scene.hpp"

namespace uavtrack::sim::detail {

class JsonReader {
 public:
  JsonReader(const std::filesystem::path& file) : file_(file) {}

  nlohmann::json parse(const std::string& text) const;
  [[noreturn]] void fail(const std::string& where, const std::string& what) const;

  double number(const nlohmann::json& j, const std::string& key, const std::string& where) const;
  double number_or(const nlohmann::json& j, const std::string& key, double fallback,
                   const std::string& where) const;
  std::string string(const nlohmann::json& j, const std::string& key,
                     const std::string& where) const;
  Eigen::Vector3d vec3(const nlohmann::json& j, const std::string& key,
                       const std::string& where) const;
  const nlohmann::json& object(const nlohmann::json& j, const std::string& key,
                               const std::string& where) const;

  /// The file's "materials" object merged over the built-in table.
  MaterialTable materials(const nlohmann::json& root) const;
  /// One primitive: {"shape": box|cylinder|sphere|room, "centre", sizes, "material" or
  /// "reflectivity", "fill", "yaw_deg" or "axis"}.
  Primitive primitive(const nlohmann::json& j, const MaterialTable& materials,
                      const std::string& where) const;

  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

std::string read_text(const std::filesystem::path& path);

}  // namespace uavtrack::sim::detail
