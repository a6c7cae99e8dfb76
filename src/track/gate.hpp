#pragma once
// The robust lane's search gate, apart from the lane so that the region a filter's uncertainty
// opens can be checked on a filter alone. The sphere grows with the predicted position sigma and
// the window's smear; with gate.per_axis only the ellipsoid of the covariance's principal axes
// inside it is admitted, so one loose axis does not open the well-known ones.
#include <Eigen/Core>
#include <cstddef>

#include "uavtrack/track/config.hpp"
#include "uavtrack/track/filter.hpp"

namespace uavtrack::detail {

/// The search region: a sphere, and with per_axis the ellipsoid inside it.
struct Gate {
  Eigen::Vector3d centre;
  float radius = 0;         // the sphere searched (the largest semi-axis)
  Eigen::Matrix3d to_unit;  // per_axis: maps an offset into the unit ball of the ellipsoid
  bool per_axis = false;
  bool admits(const Eigen::Vector3d& p) const {
    return !per_axis || (to_unit * (p - centre)).squaredNorm() <= 1.0;
  }
};

/// What sizes a gate: the configured search radius (the smallest gate), the gate's options and
/// the target's radius.
struct GateSize {
  double radius_m = 0;
  GateConfig config;
  double target_radius_m = 0;
};

/// `r` within [size.radius_m, size.config.max_radius_m].
double clamp_radius(const GateSize& size, double r);

/// The velocity `filter`'s motion model gives at `stamp_s` (>= its stamp).
Eigen::Vector3d predicted_velocity(const Filter& filter, double stamp_s);

/// The gate around `filter`'s prediction to `stamp_s` (>= its stamp) for a window of `scans`
/// scans: `radius_m` (the loop's search radius, SearchRadius in lane.hpp), or with
/// config.adaptive the target's radius + k sigma + the smear (speed x scans x 10 ms / 2),
/// clamped.
Gate make_gate(const Filter& filter, const GateSize& size, double stamp_s, std::size_t scans,
               double radius_m);

}  // namespace uavtrack::detail
