#pragma once
// A recording of two movers for the multi-target tests of every layer above track (run
// --all-targets, sweep --all-targets, the report's "Several targets"): the track layer's
// synthetic hall (track/floor_scene.hpp), 8 s, "uav" taking off at 1.5 s and "other" crossing
// the view from the start, both listed in recording.json's targets with their ground truths.
#include <filesystem>
#include <functional>

#include "track/floor_scene.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack::testing_support {

inline Eigen::Vector3d second_uav(double s) {
  return {9.0, 1.2 - 0.5 * s, -0.2};
}

inline Trajectory sampled(const std::function<Eigen::Vector3d(double)>& at, double start_s,
                          double end_s) {
  Trajectory t;
  for (double s = 0; start_s + s <= end_s; s += 0.01) t.push_back(start_s + s, at(s));
  return t;
}

/// Writes dir/two_movers (which must not exist) and returns its path.
inline std::filesystem::path two_movers_recording(const std::filesystem::path& dir) {
  test::FloorScene scene;
  scene.scans = 800;
  scene.others.push_back(second_uav);
  const std::filesystem::path rec = dir / "two_movers";
  RecordingMeta meta;
  ActorInfo a, b;
  a.name = meta.target.name;
  a.ground_truth = "groundtruth.tum";
  b.name = "other";
  b.model = "holybro";
  b.ground_truth = "groundtruth_other.tum";
  for (ActorInfo* actor : {&a, &b}) actor->bounding_radius_m = scene.target_radius_m;
  meta.target.bounding_radius_m = scene.target_radius_m;
  meta.initial_time_s = b.start_time_s = a.start_time_s = scene.start_s();
  meta.initial_position_world = a.start_position_world = scene.centre_at(scene.start_s());
  b.start_position_world = second_uav(0);
  meta.targets = {a, b};
  RecordingWriter writer(rec, meta);
  for (const ScanBuffer& scan : scene.make()) writer.write_scan(scan.view());
  const double end = scene.start_s() + 8.0;
  writer.set_ground_truth(sampled([&](double s) { return scene.centre_at(scene.start_s() + s); },
                                  scene.start_s(), end));
  writer.set_target_ground_truth("other", sampled(second_uav, scene.start_s(), end));
  writer.finish();
  return rec;
}

}  // namespace uavtrack::testing_support
