#pragma once
// A synthetic Horizon-like stream for the tracker tests: a 0.5 m target (points on the half of a
// sphere facing the sensor, each with its own time stamp) moving along a smooth path, a few
// scans without any target point, and static clutter away from the target.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <functional>
#include <random>
#include <utility>
#include <vector>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack::test {

struct SyntheticTarget {
  double radius_m = 0.25;
  int scans = 300;  // 3 s at 100 Hz
  std::int64_t period_ns = 10'000'000;
  std::int64_t start_ns = 1'000'000'000;  // the clock does not start at zero
  int points_per_hit = 20;
  int miss_every = 4;  // every 4th scan has no target point
  int clutter_per_scan = 100;
  std::uint32_t seed = 7;

  double start_s() const { return static_cast<double>(start_ns) * 1e-9; }
  /// Another path than the default one: the centre at s seconds from the start.
  std::function<Eigen::Vector3d(double)> path;

  /// The target's centre at time t (seconds on the recording's clock).
  Eigen::Vector3d centre(double t) const {
    const double s = t - start_s();
    if (path) return path(s);
    return {8.0 + 1.5 * s, 2.0 * std::sin(0.6 * s), 1.0 + 0.3 * s};
  }

  std::vector<ScanBuffer> make() const {
    std::mt19937 rng(seed);
    auto uniform = [&rng] { return static_cast<double>(rng() >> 8) * 0x1p-24; };  // [0, 1)
    std::vector<ScanBuffer> out(static_cast<std::size_t>(scans));
    for (int k = 0; k < scans; ++k) {
      ScanBuffer& scan = out[static_cast<std::size_t>(k)];
      scan.start_ns = start_ns + k * period_ns;
      const bool hit = miss_every == 0 || k % miss_every != miss_every - 1;
      for (int i = 0; i < (hit ? points_per_hit : 0); ++i) {
        const auto offset = static_cast<std::uint32_t>(uniform() * static_cast<double>(period_ns));
        const Eigen::Vector3d c = centre(static_cast<double>(scan.start_ns + offset) * 1e-9);
        // A direction on the hemisphere facing the sensor at the origin.
        Eigen::Vector3d d(uniform() - 0.5, uniform() - 0.5, uniform() - 0.5);
        if (d.norm() < 1e-3) d = Eigen::Vector3d::UnitX();
        d.normalize();
        if (d.dot(c) > 0) d = -d;
        push(scan, c + radius_m * d, offset);
      }
      for (int i = 0; i < clutter_per_scan; ++i) {  // a wall 30 m ahead and ground 3 m below
        const auto offset = static_cast<std::uint32_t>(uniform() * static_cast<double>(period_ns));
        const Eigen::Vector3d p =
            i % 2 == 0 ? Eigen::Vector3d(30.0, 20 * uniform() - 10, 8 * uniform() - 2)
                       : Eigen::Vector3d(2 + 25 * uniform(), 20 * uniform() - 10, -3.0);
        push(scan, p, offset);
      }
    }
    return out;
  }

  static void push(ScanBuffer& scan, const Eigen::Vector3d& p, std::uint32_t offset) {
    scan.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()),
                    100, 0, 0, offset});
  }
};

inline std::vector<ScanView> views(const std::vector<ScanBuffer>& buffers) {
  std::vector<ScanView> out;
  for (const ScanBuffer& b : buffers) out.push_back(b.view());
  return out;
}

/// A target's scans, made once, and the tracker's start at its known position.
struct SyntheticRun {
  SyntheticTarget target;
  std::vector<ScanBuffer> buffers;
  std::vector<ScanView> scans;
  explicit SyntheticRun(SyntheticTarget t)
      : target(std::move(t)), buffers(target.make()), scans(views(buffers)) {}
  TrackStart start() const {
    TrackStart st{target.start_s(), target.centre(target.start_s())};
    st.target_radius_m = target.radius_m;
    return st;
  }
};

}  // namespace uavtrack::test
