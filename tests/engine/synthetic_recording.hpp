#pragma once
// A small synthetic recording for engine and report tests: a target flying a gentle curve in
// front of the sensor, a handful of points on it per 10 ms scan (sometimes none) and a wall of
// background points. Deterministic for a seed.
#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "uavtrack/io/recording.hpp"

namespace uavtrack::testing_support {

inline Eigen::Vector3d synthetic_target(double t) {
  return {8.0 + 1.5 * t, 0.8 * std::sin(0.9 * t), 1.0 + 0.2 * t};
}

/// Writes `dir` (replacing nothing: it must not exist) with `seconds` of 100 Hz scans.
/// `nudge_m` moves the last point of the first scan along x (same counts, other content).
inline void write_synthetic_recording(const std::filesystem::path& dir, double seconds = 2.0,
                                      unsigned seed = 7, float nudge_m = 0.0f) {
  RecordingMeta meta;
  meta.scan_period_s = 0.01;
  meta.initial_time_s = 0.0;
  meta.initial_position_world = synthetic_target(0.0);
  meta.provenance = {{"generator", "tests/engine/synthetic_recording.hpp"}, {"seed", seed}};
  RecordingWriter writer(dir, meta);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, 0.08);
  const int scans = static_cast<int>(std::lround(seconds / meta.scan_period_s));
  Trajectory gt;
  for (int k = 0; k < scans; ++k) {
    ScanBuffer scan;
    scan.start_ns = static_cast<std::int64_t>(k) * 10'000'000;
    const int on_target = unit(rng) < 0.15 ? 0 : 2 + static_cast<int>(unit(rng) * 6);
    for (int i = 0; i < on_target; ++i) {
      const std::uint32_t offset = static_cast<std::uint32_t>(unit(rng) * 9'000'000);
      const Eigen::Vector3d p = synthetic_target(k * 0.01 + offset * 1e-9);
      scan.push_back({static_cast<float>(p.x() + jitter(rng)),
                      static_cast<float>(p.y() + jitter(rng)),
                      static_cast<float>(p.z() + jitter(rng)), 50, 0,
                      static_cast<std::uint8_t>(i % 6), offset});
    }
    for (int i = 0; i < 60; ++i)  // a wall 30 m ahead
      scan.push_back({30.0f, static_cast<float>(unit(rng) * 20 - 10),
                      static_cast<float>(unit(rng) * 6 - 1), 10, 0, 0,
                      static_cast<std::uint32_t>(i * 150'000)});
    if (k == 0) scan.x.back() += nudge_m;
    writer.write_scan(scan.view());
  }
  for (int k = 0; k <= scans * 2; ++k) gt.push_back(k * 0.005, synthetic_target(k * 0.005));
  writer.set_ground_truth(gt);
  writer.finish();
}

}  // namespace uavtrack::testing_support
