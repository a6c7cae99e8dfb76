#pragma once
// The paper's Algorithm 1: integrate N scans -> radius search around the predicted position ->
// mean of the points found = measurement -> filter update. Everything in the sensor frame.
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack {

struct FrameResult {
  double stamp_s = 0;               // see frame_stamp(): the window's end
  Eigen::Vector3d estimate = Eigen::Vector3d::Zero();       // sensor frame
  Eigen::Vector3d search_centre = Eigen::Vector3d::Zero();  // the prediction searched around
  bool detected = false;            // at least one point found
  std::uint64_t points = 0;         // points found (weight, for approximate backends)
  double integrate_s = 0, search_s = 0, filter_s = 0;  // wall time of each part of the frame
};

struct TrackStart {
  double stamp_s = 0;
  Eigen::Vector3d position_sensor = Eigen::Vector3d::Zero();
};

/// Runs the tracker over `scans` (time order). Throws UsageError on a bad config
/// (N < 1, unknown backend) and InputError-free std::invalid_argument on no scans.
std::vector<FrameResult> track(std::span<const ScanView> scans, const TrackStart& start,
                               const TrackerConfig& config);

}  // namespace uavtrack
