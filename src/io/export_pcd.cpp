// `export pcd`: a recording as a PCD sequence (format in pcd.cpp), one file per window.
#include <Eigen/Geometry>
#include <cstdio>
#include <string>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/io/export.hpp"

namespace uavtrack {
namespace fs = std::filesystem;

namespace {
/// "<seconds>.<9 digits>.pcd": exact, and never mistaken for another unit by import pcd.
std::string pcd_name(std::int64_t start_ns) {
  if (start_ns < 0) return std::to_string(start_ns) + ".pcd";
  char name[48];
  std::snprintf(name, sizeof name, "%lld.%09lld.pcd",
                static_cast<long long>(start_ns / 1'000'000'000),
                static_cast<long long>(start_ns % 1'000'000'000));
  return name;
}
}  // namespace

std::size_t export_pcd(const Recording& recording, const fs::path& dir,
                       const PcdExportOptions& options) {
  if (options.window < 1) throw SettingError("window", "must be at least 1");
  const fs::path staged = create_staging_directory(dir);
  std::size_t files = 0;
  try {
    const Eigen::Matrix4f T = recording.meta().sensor_to_world.cast<float>();
    const std::size_t count = recording.scan_count();
    const auto window = static_cast<std::size_t>(options.window);
    ScanBuffer merged;
    for (std::size_t first = 0; first + window <= count; first += window) {
      merged.clear();
      merged.start_ns = recording.scan(first).start_ns;
      for (std::size_t k = first; k < first + window; ++k) {
        const ScanView scan = recording.scan(k);
        const std::int64_t shift = scan.start_ns - merged.start_ns;
        for (std::size_t i = 0; i < scan.size(); ++i) {
          PointRecord p = scan.point(i);
          const std::int64_t t = shift + p.offset_ns;
          if (t > static_cast<std::int64_t>(UINT32_MAX))
            throw SettingError("window", std::to_string(window) +
                                             " scans span more than 4.29 s: choose a smaller one");
          p.offset_ns = static_cast<std::uint32_t>(t);
          if (options.world_frame) {
            const Eigen::Vector4f w = T * Eigen::Vector4f(p.x, p.y, p.z, 1.0f);
            p.x = w.x(), p.y = w.y(), p.z = w.z();
          }
          merged.push_back(p);
        }
      }
      write_file_atomically(staged / pcd_name(merged.start_ns), [&](std::ostream& out) {
        write_pcd(out, merged.view(), options.encoding);
      });
      ++files;
    }
    replace_directory(staged, dir);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staged, ignored);
    throw;
  }
  return files;
}

}  // namespace uavtrack
