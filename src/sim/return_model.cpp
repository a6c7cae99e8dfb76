#include "uavtrack/sim/return_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace uavtrack::sim {

double max_range_for_reflectivity(double reflectivity) {
  static constexpr std::array<double, 3> kReflectivity{0.10, 0.20, 0.80};
  static constexpr std::array<double, 3> kRange{90.0, 130.0, 260.0};
  if (reflectivity <= 0.0) return 0.0;
  if (reflectivity < kReflectivity.front())
    return kRange.front() * std::sqrt(reflectivity / kReflectivity.front());
  if (reflectivity > kReflectivity.back())
    return kRange.back() * std::sqrt(reflectivity / kReflectivity.back());
  const std::size_t k = reflectivity < kReflectivity[1] ? 0 : 1;
  const double f = (reflectivity - kReflectivity[k]) / (kReflectivity[k + 1] - kReflectivity[k]);
  return kRange[k] + f * (kRange[k + 1] - kRange[k]);
}

std::uint8_t reflectivity_byte(double reflectivity) {
  return static_cast<std::uint8_t>(std::lround(std::clamp(reflectivity, 0.0, 1.0) * 150.0));
}

bool reported_echo(std::span<SubHit> hits, int samples, const ReturnModelConfig& config,
                   Echo& out) {
  if (hits.empty() || samples <= 0) return false;
  std::sort(hits.begin(), hits.end(),
            [](const SubHit& a, const SubHit& b) { return a.range < b.range; });
  double best_energy = -1.0;
  std::size_t begin = 0;
  const bool first = config.mode == ReturnMode::first;
  while (begin < hits.size() && !(first && best_energy >= 0.0)) {
    std::size_t end = begin + 1;
    while (end < hits.size() && hits[end].range - hits[end - 1].range <= config.echo_separation_m)
      ++end;
    double weight = 0.0, weighted_range = 0.0, target_weight = 0.0;
    for (std::size_t i = begin; i < end; ++i) {
      weight += hits[i].reflectivity;
      weighted_range += hits[i].reflectivity * hits[i].range;
      if (hits[i].target) target_weight += hits[i].reflectivity;
    }
    if (weight > 0.0) {
      const double range = weighted_range / weight;
      const double reflectivity = weight / samples;
      const double energy = reflectivity / (range * range);
      if (energy > best_energy && range >= config.min_range_m &&
          range <= max_range_for_reflectivity(reflectivity)) {
        best_energy = energy;
        out.range = range;
        out.reflectivity = reflectivity;
        out.target = target_weight > 0.5 * weight;
      }
    }
    begin = end;
  }
  return best_energy >= 0.0;
}

}  // namespace uavtrack::sim
