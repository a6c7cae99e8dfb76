#pragma once
// Plain configuration structs with documented defaults. Settable from the CLI and from a JSON
// config file (same key names as the fields; see config_from_json).
#include <nlohmann/json.hpp>
#include <string>

#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

enum class FilterKind { kf, ekf, cv };
FilterKind parse_filter(const std::string& name);  // "kf" | "ekf" | "cv", else UsageError
std::string to_string(FilterKind kind);

/// Linear KF, state [p, v], constant velocity, white-noise acceleration.
struct KfParams {
  double sigma_a = 2.0;            // m/s^2, process noise (white acceleration)
  double sigma_z = 0.05;           // m, measurement noise per axis
  double initial_pos_sigma = 0.1;  // m
  double initial_vel_sigma = 1.0;  // m/s (starts at rest)
};

/// EKF over a CTRV-type state [px, py, pz, v, yaw, yaw_rate, vz].
struct EkfParams {
  double sigma_a = 2.0;             // m/s^2, longitudinal acceleration noise
  double sigma_yaw_acc = 1.0;       // rad/s^2
  double sigma_vz_acc = 1.0;        // m/s^2
  double sigma_z = 0.05;            // m
  double initial_pos_sigma = 0.1;   // m
  double initial_speed_sigma = 1.0; // m/s
  double initial_yaw_sigma = 3.14;  // rad (heading unknown at start)
  double initial_yaw_rate_sigma = 0.5;
  double initial_vz_sigma = 0.5;
};

struct IntegrationConfig {
  int scans = 2;         // N consecutive scans per frame
  bool sliding = false;  // false: tumbling (paper), true: a frame at every scan over the last N
};

enum class MissPolicy {
  predict,  // no points: KF/EKF predict only, CV extrapolates (the paper's behaviour)
  hold,     // no points: the search centre stays where it was
};

struct TrackerConfig {
  FilterKind filter = FilterKind::kf;
  IntegrationConfig integration;
  double radius_m = 0.5;  // search radius around the predicted position
  KfParams kf;
  EkfParams ekf;
  MissPolicy miss = MissPolicy::predict;
  std::string backend = "brute";
  SearchParams search;
};

/// Reads the keys present in `j` over `base` (unknown keys are a UsageError naming them).
TrackerConfig config_from_json(const nlohmann::json& j, TrackerConfig base = {});
nlohmann::json to_json(const TrackerConfig& config);

}  // namespace uavtrack
