// Unit conversions used across layers (one definition, so unity batches never see two).
#pragma once

#include <numbers>

namespace uavtrack {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace uavtrack
