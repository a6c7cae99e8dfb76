#pragma once
// What would make a run meaningless, found before tracking: ground truth on another clock than
// the points (no overlap in time), or a start position the sensor cannot see, nowhere near any
// return (the ground truth left in the world frame while the points are in the sensor's, i.e.
// no sensor_to_world). `import` warns with these, `run` refuses.
#include <string>
#include <vector>

#include "uavtrack/io/recording.hpp"

namespace uavtrack {

struct PreflightProblem {
  std::string where;  // "ground truth", "initial_position_world"
  std::string what;   // the problem and what to do about it
};

/// The returns of the first `scans_for_extent` scans give the points' extent.
std::vector<PreflightProblem> preflight(const Recording& recording,
                                        std::size_t scans_for_extent = 200);

}  // namespace uavtrack
