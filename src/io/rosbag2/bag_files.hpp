#pragma once
// The storage files of a rosbag2 bag (a directory or one file).
#include <filesystem>
#include <memory>
#include <vector>

#include "storage.hpp"

namespace uavtrack::detail {

/// A directory, an .mcap or .db3 file, or a file with MCAP or SQLite magic.
bool is_rosbag2_path(const std::filesystem::path& path);

/// The files in order: metadata.yaml's relative_file_paths, else the directory's .mcap / .db3
/// files by name; a file is itself. InputError when a directory holds none.
std::vector<std::filesystem::path> rosbag2_files(const std::filesystem::path& bag);

std::unique_ptr<Ros2Storage> open_storage(const std::filesystem::path& file);

}  // namespace uavtrack::detail
