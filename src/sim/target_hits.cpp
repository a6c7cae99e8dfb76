#include "uavtrack/sim/target_hits.hpp"

#include <algorithm>

#include "uavtrack/sim/simulator.hpp"

namespace uavtrack::sim {

TargetHits measure_target_hits(const UavModel& uav, double distance_m, double duration_s,
                               std::uint64_t seed) {
  World world;
  world.uav = uav;
  const Eigen::Vector3d at(distance_m, 0.0, 0.0);
  world.flight =
      Flight({Knot{0.0, at, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
              Knot{duration_s + 1.0, at, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()}});
  world.attitude.yaw_follows_velocity = false;
  world.attitude.fixed_yaw_deg = 90.0;  // broadside: arms at 45 deg to the beam
  SimulationConfig config;
  config.duration_s = duration_s;
  config.seed = seed;
  config.returns.false_alarm_rate = 0.0;
  const Simulator sim(world, config);
  TargetHits out;
  out.distance_m = distance_m;
  ScanBuffer scan;
  std::vector<std::uint8_t> on_target;
  std::size_t total = 0, with_hits = 0;
  for (std::size_t k = 0; k < sim.scan_count(); ++k) {
    sim.scan(k, scan, &on_target);
    const auto n = static_cast<std::size_t>(std::count(on_target.begin(), on_target.end(), 1));
    total += n;
    with_hits += n > 0 ? 1 : 0;
    out.max_per_scan = std::max(out.max_per_scan, n);
  }
  const double scans = static_cast<double>(std::max<std::size_t>(sim.scan_count(), 1));
  out.mean_per_scan = static_cast<double>(total) / scans;
  out.scans_with_hits = static_cast<double>(with_hits) / scans;
  out.mean_per_100ms = 10.0 * out.mean_per_scan;
  return out;
}

}  // namespace uavtrack::sim
