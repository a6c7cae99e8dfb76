#pragma once
// The Livox driver's own PointCloud2 layout (x y z intensity(float) offset_time(u32) tag line(u8)),
// shared by the ROS 1 and ROS 2 test writers so both bags hold the same cloud.
#include <cstdint>
#include <vector>

#include "uavtrack/io/scan.hpp"

namespace uavtrack::testing_support {

struct CloudField {
  const char* name;
  std::uint32_t offset;
  std::uint8_t datatype;  // sensor_msgs/PointField constants
};
inline constexpr CloudField kLivoxCloudFields[] = {
    {"x", 0, 7},           {"y", 4, 7},    {"z", 8, 7},   {"intensity", 12, 7},
    {"offset_time", 16, 6}, {"tag", 20, 2}, {"line", 21, 2}};
inline constexpr std::uint32_t kLivoxCloudStep = 22;

/// The cloud's data bytes (little-endian, packed).
inline std::vector<std::uint8_t> livox_cloud_data(const ScanBuffer& f) {
  std::vector<std::uint8_t> data;
  auto raw = [&](auto value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    data.insert(data.end(), p, p + sizeof value);
  };
  for (std::size_t i = 0; i < f.size(); ++i) {
    raw(f.x[i]), raw(f.y[i]), raw(f.z[i]), raw(static_cast<float>(f.reflectivity[i]));
    raw(f.offset_ns[i]), raw(f.tag[i]), raw(f.line[i]);
  }
  return data;
}

}  // namespace uavtrack::testing_support
