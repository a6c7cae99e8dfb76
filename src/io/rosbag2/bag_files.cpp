// Which files make up a rosbag2 bag: a directory's metadata.yaml lists them (read for
// relative_file_paths only: the rest is summary the files carry themselves), a single file is
// the bag. Each file's format is told by its magic, else its extension. Every file of a
// directory stays inside it: metadata.yaml is input too, and may name ../x or /etc/x.
#include "bag_files.hpp"

#include <algorithm>
#include <cstring>
#include <fstream>

#include "mapped_file.hpp"
#include "mcap_records.hpp"
#include "text_file.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack::detail {
namespace fs = std::filesystem;
namespace {

std::string magic_of(const fs::path& path) {
  require_regular_file(path);  // a FIFO would block the read below
  char bytes[16] = {};
  std::ifstream(path, std::ios::binary).read(bytes, sizeof bytes);
  if (std::memcmp(bytes, kMcapMagic, 8) == 0) return "mcap";
  if (std::memcmp(bytes, "SQLite format 3", 16) == 0) return "sqlite3";
  return {};
}

std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\"'");
  if (b == std::string_view::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\"'") - b + 1);
}

/// Whether `path` is `root` or below it (both canonical), compared by components.
bool is_within(const fs::path& root, const fs::path& path) {
  return std::mismatch(root.begin(), root.end(), path.begin(), path.end()).first == root.end();
}

/// `file` of the bag directory `dir`, unless a link (the file or a folder on its way) leads out.
void check_inside(const fs::path& dir, const fs::path& file) {
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(file, ec);
  if (ec || !is_within(fs::canonical(dir), real))
    throw InputError(file, "bag directory",
                     "a link out of the bag directory (to " + real.string() + ")");
}

/// A relative_file_paths entry as a path in `dir`: relative and without "..".
fs::path listed_file(const fs::path& dir, std::string_view entry, std::size_t line_no) {
  const fs::path relative{std::string(entry)};
  const bool climbs = std::any_of(relative.begin(), relative.end(),
                                  [](const fs::path& part) { return part == ".."; });
  if (relative.has_root_path() || climbs)
    throw InputError(dir / "metadata.yaml", at_line(line_no),
                     "'" + std::string(entry) + "' is not a path inside the bag directory");
  return dir / relative;
}

/// The relative_file_paths list of metadata.yaml (block style, as rosbag2 writes it).
std::vector<fs::path> listed_files(const fs::path& dir) {
  std::vector<fs::path> files;
  bool in_list = false;
  for_each_line(read_text(dir / "metadata.yaml"), [&](std::string_view line, std::size_t line_no) {
    const std::string_view t = trim(line);
    if (t == "relative_file_paths:") {
      in_list = true;
    } else if (in_list && t.starts_with("- ")) {
      files.push_back(listed_file(dir, trim(t.substr(2)), line_no));
    } else if (in_list) {
      in_list = false;
    }
  });
  return files;
}

}  // namespace

bool is_rosbag2_path(const fs::path& path) {
  if (fs::is_directory(path)) return true;
  const std::string ext = path.extension().string();
  return ext == ".mcap" || ext == ".db3" || !magic_of(path).empty();
}

std::vector<fs::path> rosbag2_files(const fs::path& bag) {
  if (!fs::is_directory(bag)) return {bag};
  std::vector<fs::path> files;
  if (fs::exists(bag / "metadata.yaml")) files = listed_files(bag);
  if (files.empty()) {
    for (const auto& entry : fs::directory_iterator(bag)) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".mcap" || ext == ".db3") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
  }
  if (files.empty())
    throw InputError(bag, "bag directory",
                     "no .mcap or .db3 file (and no metadata.yaml listing one)");
  for (const fs::path& file : files) check_inside(bag, file);
  return files;
}

std::unique_ptr<Ros2Storage> open_storage(const fs::path& file) {
  require_regular_file(file);
  std::string format = magic_of(file);
  if (format.empty()) format = file.extension() == ".db3" ? "sqlite3" : "mcap";
  return format == "mcap" ? open_mcap(file) : open_sqlite(file);
}

}  // namespace uavtrack::detail
