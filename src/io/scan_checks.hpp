#pragma once
// Value checks on scan columns, shared by the writer (reject before writing) and the verifying
// reader (reject a file that bypassed the writer). The hot loops are reductions without early
// exit so they vectorise; the first offending point is only searched for once one is known.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "uavtrack/io/scan.hpp"

namespace uavtrack {

/// Largest |bits| (sign cleared) of the floats: a value is finite and within kMaxCoordinateM
/// exactly when its magnitude bits are <= coordinate_limit_bits().
std::uint32_t max_magnitude_bits(const float* values, std::size_t n);
std::uint32_t max_u32(const std::uint32_t* values, std::size_t n);
std::uint8_t max_u8(const std::uint8_t* values, std::size_t n);
std::uint32_t coordinate_limit_bits();

struct ScanLimits {
  int lasers = 6;                   // line < lasers
  std::uint32_t max_offset_ns = 0;  // offset_ns <= this
};

/// Offsets beyond four scan periods cannot belong to the scan (a unit or clock mix-up).
ScanLimits scan_limits(double scan_period_s, int lasers);

/// Empty when every point passes; otherwise "point i: <what>" for the first offender.
std::optional<std::string> check_points(const ScanView& scan, const ScanLimits& limits);

}  // namespace uavtrack
