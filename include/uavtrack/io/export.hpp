#pragma once
// Recordings out, for tools outside the suite: scans or integrated windows as PCD files (PCL,
// CloudCompare), ground truth as TUM (evo).
#include <cstddef>
#include <filesystem>

#include "uavtrack/io/pcd.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {

struct PcdExportOptions {
  int window = 1;  // scans per file: N consecutive scans integrated (tumbling)
  PcdEncoding encoding = PcdEncoding::binary;
  bool world_frame = false;  // apply the recording's sensor_to_world (else the sensor frame)
};

/// Writes <seconds>.<nanoseconds>.pcd per window into `dir` (replaced atomically as a whole), so that
/// `import pcd` reads the stamps back from the names. Returns the number of files.
std::size_t export_pcd(const Recording& recording, const std::filesystem::path& dir,
                       const PcdExportOptions& options);

}  // namespace uavtrack
