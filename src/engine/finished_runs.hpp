#pragma once
// Which run files a result folder has already seen whole, by the state of each file (inode,
// size, modification and status-change time, as io/verified_stamp.hpp does for recordings): a
// resumed sweep with nothing to do parsed every run file again to find it finished, 570 MB of
// JSON in make bench's folders. A file written by this build, or parsed once and found to name
// its hash, is trusted again while its state is unchanged. Kept in DIR/timing/finished-runs.txt:
// with the measurements, outside the folder's byte-identical results (file states differ from
// one disk to another), and not a .json the report or a merge would read.
#include <filesystem>
#include <map>
#include <mutex>
#include <string>

namespace uavtrack::engine {

class FinishedRuns {
 public:
  explicit FinishedRuns(std::filesystem::path store_dir);

  /// Whether `run_file` is unchanged since it was noted.
  bool known(const std::string& hash, const std::filesystem::path& run_file);
  /// `run_file` is whole (just written, or parsed and found to name `hash`).
  void note(const std::string& hash, const std::filesystem::path& run_file);
  /// The index written back (atomically) when something was noted.
  void save();

 private:
  void load();
  std::filesystem::path index_path_;
  std::mutex mutex_;  // the accuracy pass stores runs from several threads
  bool loaded_ = false, changed_ = false;
  std::map<std::string, std::string> state_;  // hash -> "<inode> <size> <mtime ns> <ctime ns>"
};

}  // namespace uavtrack::engine
