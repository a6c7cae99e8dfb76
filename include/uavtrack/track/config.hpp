#pragma once
// Plain configuration structs with documented defaults. Settable from the CLI and from a JSON
// config file (same key names as the fields, nested as the structs are; see config_from_json).
//
// Each struct's fields are listed once, in its `fields` template below: that list reads the
// config file, writes summary.json / the sweep's hashes and validates. A new field is the member
// plus one line in `fields` (with its rule, e.g. json_io::positive).
//
// The defaults are chosen for a Horizon-like recording (docs/tracking.md explains them): a
// 0.5 m quadrotor at 2-25 m, a handful to ~100 points per 10 ms scan when hit, often missed,
// speeds up to ~4 m/s, manoeuvres of a few m/s^2. They are the same for every N.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

enum class FilterKind { kf, ekf, cv };
FilterKind parse_filter(const std::string& name);  // "kf" | "ekf" | "cv", else UsageError
std::string to_string(FilterKind kind);
inline constexpr json_io::Name<FilterKind> kFilterNames[] = {
    {FilterKind::kf, "kf"}, {FilterKind::ekf, "ekf"}, {FilterKind::cv, "cv"}};
constexpr std::span<const json_io::Name<FilterKind>> names(FilterKind) {
  return kFilterNames;
}

/// Linear KF, state [p, v], constant velocity, white-noise acceleration
/// (Q = sigma_a^2 [[dt^4/4, dt^3/2], [dt^3/2, dt^2]] per axis).
struct KfParams {
  double sigma_a = 5.0;            // m/s^2, process noise (white acceleration): a quadrotor
                                   // tilting 30 deg accelerates at g tan(30 deg) = 5.7 m/s^2
  double sigma_z = 0.1;            // m, measurement noise per axis: centroid of a few surface
                                   // points of a 0.5 m target, smeared by the window's motion
  double initial_pos_sigma = 0.1;  // m (the start position is known)
  double initial_vel_sigma = 1.0;  // m/s (starts at rest)
};

/// EKF over a CTRV-type state [px, py, pz, v, yaw, yaw_rate, vz] (v: horizontal speed along yaw).
struct EkfParams {
  double sigma_a = 5.0;                 // m/s^2, longitudinal acceleration noise (as KfParams)
  double sigma_yaw_acc = 1.0;           // rad/s^2
  double sigma_vz_acc = 1.0;            // m/s^2
  double sigma_z = 0.1;                 // m, as KfParams::sigma_z
  double initial_pos_sigma = 0.1;       // m
  double initial_speed_sigma = 1.0;     // m/s (starts at rest)
  double initial_yaw_sigma = 3.14;      // rad (heading unknown at start)
  double initial_yaw_rate_sigma = 0.5;  // rad/s
  double initial_vz_sigma = 0.5;        // m/s
};

struct IntegrationConfig {
  int scans = 2;         // N consecutive scans per frame
  bool sliding = false;  // false: tumbling (paper), true: a frame at every scan over the last N
};

enum class MissPolicy {
  predict,  // no points: KF/EKF predict only, CV extrapolates (the paper's behaviour)
  hold,     // no points: the position stays where it was (KF/EKF keep the grown covariance)
};
MissPolicy parse_miss_policy(const std::string& name);  // "predict" | "hold", else UsageError
std::string to_string(MissPolicy policy);
inline constexpr json_io::Name<MissPolicy> kMissPolicyNames[] = {{MissPolicy::predict, "predict"},
                                                                 {MissPolicy::hold, "hold"}};
constexpr std::span<const json_io::Name<MissPolicy>> names(MissPolicy) {
  return kMissPolicyNames;
}

struct TrackerConfig {
  FilterKind filter = FilterKind::kf;
  IntegrationConfig integration;
  double radius_m = 0.5;  // search radius around the predicted position (target 0.5 m + margin)
  KfParams kf;
  EkfParams ekf;
  MissPolicy miss = MissPolicy::predict;
  std::string backend = "brute";
  SearchParams search;
};

template <class V, json_io::Either<KfParams> S>
void fields(V& v, S& kf) {
  using json_io::positive;
  v("sigma_a", kf.sigma_a, positive);
  v("sigma_z", kf.sigma_z, positive);
  v("initial_pos_sigma", kf.initial_pos_sigma, positive);
  v("initial_vel_sigma", kf.initial_vel_sigma, positive);
}

template <class V, json_io::Either<EkfParams> S>
void fields(V& v, S& ekf) {
  using json_io::positive;
  v("sigma_a", ekf.sigma_a, positive);
  v("sigma_yaw_acc", ekf.sigma_yaw_acc, positive);
  v("sigma_vz_acc", ekf.sigma_vz_acc, positive);
  v("sigma_z", ekf.sigma_z, positive);
  v("initial_pos_sigma", ekf.initial_pos_sigma, positive);
  v("initial_speed_sigma", ekf.initial_speed_sigma, positive);
  v("initial_yaw_sigma", ekf.initial_yaw_sigma, positive);
  v("initial_yaw_rate_sigma", ekf.initial_yaw_rate_sigma, positive);
  v("initial_vz_sigma", ekf.initial_vz_sigma, positive);
}

template <class V, json_io::Either<IntegrationConfig> S>
void fields(V& v, S& integration) {
  v("scans", integration.scans, json_io::at_least(1));
  v("sliding", integration.sliding);
}

// The backends' parameters are read here, beside the tracker's, until each backend owns its own.
template <class V, json_io::Either<SearchParams> S>
void fields(V& v, S& search) {
  v("octree_resolution_m", search.octree_resolution_m);
  v("octomap_resolution_m", search.octomap_resolution_m);
  v("voxel_cell_m", search.voxel_cell_m);
  v("voxelgrid_leaf_m", search.voxelgrid_leaf_m);
  v("kdtree_leaf_size", search.kdtree_leaf_size);
}

template <class V, json_io::Either<TrackerConfig> S>
void fields(V& v, S& c) {
  v("filter", c.filter);
  v("integration", c.integration);
  v("radius_m", c.radius_m, json_io::positive);
  v("kf", c.kf);
  v("ekf", c.ekf);
  v("miss", c.miss);
  v("backend", c.backend);
  v("search", c.search);
}

/// Throws UsageError naming the first bad field (N < 1, radius <= 0, a sigma <= 0, NaN ...).
void validate(const TrackerConfig& config);

/// Reads the keys present in `j` over `base`: the field names above, nested as the structs are.
/// An unknown key or a wrong type or value is an InputError "<source>: <key path>: <what>".
TrackerConfig config_from_json(const nlohmann::json& j, const std::filesystem::path& source,
                               TrackerConfig base = {});
TrackerConfig config_from_json(const nlohmann::json& j, TrackerConfig base = {});  // "config"
nlohmann::json to_json(const TrackerConfig& config);

}  // namespace uavtrack
