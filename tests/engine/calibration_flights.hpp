#pragma once
// Short simulated flights for the calibration tests, and the same flight as an import of its
// bag gives it: the points in the sensor frame, the ground truth in the world frame on another
// clock, no sensor_to_world.
#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "uavtrack/io/recording.hpp"
#include "uavtrack/sim/preset.hpp"
#include "uavtrack/sim/simulator.hpp"

namespace uavtrack::testing_support {

inline constexpr double kHiddenClockOffset = 1690467000.123;

inline std::filesystem::path datasets_dir() {
  return std::filesystem::path(UAVTRACK_SOURCE_DIR) / "datasets";
}

/// A flight around `centre` (a curve of +-`amplitude` m across, along and up: 3, 3, 0.5 for a
/// flight in the round, ~0.05 for a hover) in `scene`, watched from `sensor` (a preset's).
struct FlightSetup {
  std::string scene, sensor;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d amplitude{3, 3, 0.5};
};
// The hall's sensor at its end looking along +y, the flight 7-13 m in front of it.
inline const FlightSetup kHallFlight{
    "mocap-hall", R"({"position_m": [3.5, -6.0, 1.2], "pitch_deg": 5.0, "yaw_deg": 90.0})",
    {3.5, 4.0, 2.0}};
inline const FlightSetup kOpenFieldFlight{
    "open-field", R"({"position_m": [0, 0, 1.2], "pitch_deg": 3.0, "yaw_deg": 10.0})",
    {11.0, 2.0, 2.0}};

/// A Holybro flying `setup` for `duration_s`, simulated into `dir`/original.
inline std::filesystem::path simulate_flight(const std::filesystem::path& dir,
                                             const FlightSetup& setup, double duration_s) {
  Trajectory flight;
  for (int k = 0; k <= static_cast<int>(duration_s * 100) + 50; ++k) {
    const double t = 0.01 * k;
    const Eigen::Vector3d wave(std::sin(0.7 * t), std::sin(1.1 * t + 0.5), std::sin(0.9 * t));
    flight.push_back(t, setup.centre + setup.amplitude.cwiseProduct(wave));
  }
  write_tum(dir / "flight.tum", flight);
  const std::filesystem::path d = datasets_dir(), preset = dir / "preset.json";
  std::ofstream(preset) << R"({"name": "p", "description": "d", "scene": ")"
                        << (d / "scenes" / (setup.scene + ".json")).string() << R"(", "uav": ")"
                        << (d / "uavs" / "holybro-x500.json").string()
                        << R"(", "trajectory": {"file": "flight.tum"}, "sensor": )" << setup.sensor
                        << R"(, "seed": 3, "no_return": "dropped"})";
  sim::PresetOverrides overrides;
  overrides.duration_s = duration_s;
  sim::PreparedSimulation prepared = sim::prepare_simulation(preset, overrides);
  sim::write_recording(prepared.simulator, dir / "original", prepared.meta);
  return dir / "original";
}

/// `original` as its bag imports without calibration: identity sensor_to_world, the ground
/// truth `offset_s` ahead.
inline std::filesystem::path hide_calibration(const Recording& original,
                                              const std::filesystem::path& output,
                                              double offset_s = kHiddenClockOffset) {
  RecordingMeta meta = original.meta();
  meta.sensor_to_world = Eigen::Matrix4d::Identity();
  Trajectory gt;
  const Trajectory& truth = original.ground_truth();
  for (std::size_t i = 0; i < truth.size(); ++i)
    gt.push_back(truth.stamps[i] + offset_s, truth.positions[i], truth.orientations[i]);
  meta.initial_time_s = gt.stamps.front();
  meta.initial_position_world = gt.positions.front();
  RecordingWriter writer(output, meta);
  for (const ScanView& scan : original.scans()) writer.write_scan(scan);
  writer.set_ground_truth(std::move(gt));
  writer.finish();
  return output;
}

}  // namespace uavtrack::testing_support
