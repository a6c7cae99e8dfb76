#pragma once
// How many points a UAV model gets per scan at a given distance: the figure that decides how
// many scans must be integrated before a search radius finds the target.
#include <cstdint>
#include <vector>

#include "uavtrack/sim/uav_model.hpp"

namespace uavtrack::sim {

struct TargetHits {
  double distance_m = 0.0;
  double mean_per_scan = 0.0;
  double scans_with_hits = 0.0;  // share of 10 ms scans with at least one point on the UAV
  std::size_t max_per_scan = 0;
  double mean_per_100ms = 0.0;  // ten scans integrated
};

/// The UAV hovering in the middle of an empty field of view (sky behind), `duration_s` long.
TargetHits measure_target_hits(const UavModel& uav, double distance_m, double duration_s = 2.0,
                               std::uint64_t seed = 1);

}  // namespace uavtrack::sim
