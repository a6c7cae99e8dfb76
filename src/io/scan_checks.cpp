#include "scan_checks.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace uavtrack {

// Multiversioned: the verifying reader spends most of its time here and in XXH3.
__attribute__((target_clones("avx2", "default"))) std::uint32_t max_magnitude_bits(
    const float* values, std::size_t n) {
  std::uint32_t result = 0;
  for (std::size_t i = 0; i < n; ++i)
    result = std::max(result, std::bit_cast<std::uint32_t>(values[i]) & 0x7fffffffu);
  return result;
}

__attribute__((target_clones("avx2", "default"))) std::uint32_t max_u32(const std::uint32_t* values,
                                                                        std::size_t n) {
  std::uint32_t result = 0;
  for (std::size_t i = 0; i < n; ++i) result = std::max(result, values[i]);
  return result;
}

__attribute__((target_clones("avx2", "default"))) std::uint8_t max_u8(const std::uint8_t* values,
                                                                      std::size_t n) {
  std::uint8_t result = 0;
  for (std::size_t i = 0; i < n; ++i) result = std::max(result, values[i]);
  return result;
}

std::uint32_t coordinate_limit_bits() {
  return std::bit_cast<std::uint32_t>(kMaxCoordinateM);
}

ScanLimits scan_limits(double scan_period_s, int lasers) {
  const double bound = std::ceil(4.0 * scan_period_s * 1e9);
  const double cap = static_cast<double>(UINT32_MAX);
  return {lasers, static_cast<std::uint32_t>(std::clamp(bound, 0.0, cap))};
}

namespace {

std::string point_problem(const ScanView& scan, const ScanLimits& limits, std::size_t i) {
  const char* axis[3] = {"x", "y", "z"};
  const float v[3] = {scan.x[i], scan.y[i], scan.z[i]};
  for (int a = 0; a < 3; ++a) {
    if (!std::isfinite(v[a])) return std::string(axis[a]) + " is " + std::to_string(v[a]);
    if (std::abs(v[a]) > kMaxCoordinateM)
      return std::string(axis[a]) + " = " + std::to_string(v[a]) + " m is beyond " +
             std::to_string(static_cast<int>(kMaxCoordinateM)) + " m";
  }
  if (scan.line[i] >= limits.lasers)
    return "line " + std::to_string(scan.line[i]) + " but the sensor has " +
           std::to_string(limits.lasers) + " lasers";
  if (scan.offset_ns[i] > limits.max_offset_ns)
    return "offset_ns " + std::to_string(scan.offset_ns[i]) + " exceeds " +
           std::to_string(limits.max_offset_ns) + " (4 scan periods)";
  return {};
}

}  // namespace

std::optional<std::string> check_points(const ScanView& scan, const ScanLimits& limits) {
  const std::size_t n = scan.size();
  const std::uint32_t coordinates =
      std::max({max_magnitude_bits(scan.x.data(), n), max_magnitude_bits(scan.y.data(), n),
                max_magnitude_bits(scan.z.data(), n)});
  const bool ok = coordinates <= coordinate_limit_bits() &&
                  max_u8(scan.line.data(), n) < limits.lasers &&
                  max_u32(scan.offset_ns.data(), n) <= limits.max_offset_ns;
  if (ok) return std::nullopt;
  for (std::size_t i = 0; i < n; ++i)
    if (std::string problem = point_problem(scan, limits, i); !problem.empty())
      return "point " + std::to_string(i) + ": " + problem;
  return std::nullopt;  // unreachable: the reductions and point_problem agree
}

}  // namespace uavtrack
