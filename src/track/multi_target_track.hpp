#pragma once
// One live track of the multi-target loop (multi_target.cpp): its filter, its stage in the
// lifecycle and what that lifecycle needs to remember.
#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "uavtrack/track/filter.hpp"

namespace uavtrack::detail {

enum class Stage { tentative, confirmed };

struct LiveTrack {
  std::unique_ptr<Filter> filter;
  Stage stage = Stage::tentative;
  std::size_t output = 0;  // confirmed: its index in MultiTargetRun::tracks
  Eigen::Vector3d born_at = Eigen::Vector3d::Zero();
  double born_s = 0, last_detection_s = 0;
  std::optional<double> last_update_s;   // the time its last measurement stood for
  std::optional<double> beside_since_s;  // confirmed, on another confirmed track's target
  std::size_t detections = 0, points = 0;
  bool detected = false;       // in this frame
  std::vector<double> hits_s;  // tentative: the stamps of the frames that detected it
  std::size_t frames = 0;      // since its birth, that one included
  std::optional<Eigen::Vector3d> resting_at;  // a known start, the target not seen since
  std::optional<Eigen::Vector3d> known_start;
  bool left_start = false;  // known start: once measured farther than max_radius_m from it
  bool ended = false;
};

}  // namespace uavtrack::detail
