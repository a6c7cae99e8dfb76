#pragma once
// A FloorScene made once, to be tracked: its scans, its known start, and an estimate's error
// against the target's centre.
#include <algorithm>
#include <filesystem>
#include <utility>
#include <vector>

#include "track/floor_scene.hpp"
#include "track/synthetic.hpp"
#include "uavtrack/track/profile.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack::test {

/// The shipped robust profile at N = `scans`.
inline TrackerConfig robust_profile(int scans) {
  TrackerConfig c =
      tracker_profile("robust", std::filesystem::path(UAVTRACK_SOURCE_DIR) / "datasets");
  c.integration.scans_per_frame = scans;
  return c;
}

struct FloorRun {
  FloorScene scene;
  std::vector<ScanBuffer> buffers;
  std::vector<ScanView> scans;
  explicit FloorRun(FloorScene s)
      : scene(std::move(s)), buffers(scene.make()), scans(test::views(buffers)) {}

  TrackStart start(bool known = true) const {
    TrackStart st{scene.start_s(), scene.centre_at(scene.start_s())};
    st.target_radius_m = scene.target_radius_m;
    st.position_known = known;
    return st;
  }
  double error(const FrameResult& f) const {
    return (f.estimate - scene.centre_at(f.stamp_s)).norm();
  }
  double max_error_after(const FrameResults& frames, double from_s) const {
    double worst = 0;
    for (const FrameResult& f : frames)
      if (f.tracked && f.stamp_s - scene.start_s() >= from_s) worst = std::max(worst, error(f));
    return worst;
  }
};

}  // namespace uavtrack::test
