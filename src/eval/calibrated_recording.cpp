// write_calibrated(): a recording with the calibration applied (calibration.hpp).
#include "uavtrack/core/error.hpp"
#include "uavtrack/eval/calibration.hpp"

namespace uavtrack {

void write_calibrated(const Recording& recording, const Calibration& calibration,
                      const std::filesystem::path& output) {
  const Trajectory& source = recording.ground_truth();
  if (source.empty()) throw InputError(recording.path(), "ground truth", "the recording has none");
  Trajectory moved;
  for (std::size_t i = 0; i < source.size(); ++i)
    moved.push_back(source.stamps[i] - calibration.clock_offset_s, source.positions[i],
                    source.orientations[i]);

  RecordingMeta meta = recording.meta();
  meta.sensor_to_world = calibration.sensor_to_world;
  meta.initial_time_s = moved.stamps.front();  // the importers' rule, on the LiDAR's clock now
  meta.initial_position_world = moved.positions.front();
  meta.calibration = calibration.info();
  RecordingWriter writer(output, meta);
  for (const ScanView& scan : recording.scans()) writer.write_scan(scan);
  writer.set_ground_truth(std::move(moved));
  if (recording.target_hits()) writer.set_target_hits(*recording.target_hits());
  writer.finish();
}

}  // namespace uavtrack
