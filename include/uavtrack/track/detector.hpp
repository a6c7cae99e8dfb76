#pragma once
// Finding the target without a prediction: the foreground returns of a window (those the
// background model does not explain) grouped into connected clusters, and the clusters no larger
// than the target kept as candidates. Used to re-acquire a lost track and to acquire the target
// when the recording gives no start position.
#include <Eigen/Core>
#include <limits>
#include <span>
#include <vector>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/track/background.hpp"

namespace uavtrack {

struct DetectorOptions {
  double cell_m = 0.2;            // clusters are 26-connected cells of this size
  double target_radius_m = 0.35;  // a candidate fits in a sphere of this radius (+ noise)
  std::size_t min_points = 2;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // only returns within `region_m` of it
  double region_m = std::numeric_limits<double>::infinity();
};

struct Candidate {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::size_t points = 0;
  double radius_m = 0;     // largest distance of a point from the centroid
  double mean_time_s = 0;  // of its points
};

/// Candidates in order of distance from options.centre. `background` may be null (every return
/// is foreground).
std::vector<Candidate> detect_targets(std::span<const ScanView> window,
                                      const BackgroundModel* background,
                                      const DetectorOptions& options);

}  // namespace uavtrack
