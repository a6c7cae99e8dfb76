// The result folder's index of run files seen whole (finished_runs.hpp).
#include "finished_runs.hpp"

#include <sys/stat.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "uavtrack/io/atomic_file.hpp"

namespace uavtrack::engine {
namespace {

// "<inode> <size> <mtime ns> <ctime ns>", or none when the file cannot be stat'ed.
std::optional<std::string> file_state(const std::filesystem::path& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return std::nullopt;
  std::ostringstream s;
  s << st.st_ino << ' ' << st.st_size << ' '
    << st.st_mtim.tv_sec * 1'000'000'000LL + st.st_mtim.tv_nsec << ' '
    << st.st_ctim.tv_sec * 1'000'000'000LL + st.st_ctim.tv_nsec;
  return s.str();
}

}  // namespace

FinishedRuns::FinishedRuns(std::filesystem::path store_dir)
    : index_path_(std::move(store_dir) / "timing" / "finished-runs.txt") {}

void FinishedRuns::load() {
  if (loaded_) return;
  loaded_ = true;
  std::ifstream in(index_path_);
  std::string line;
  while (std::getline(in, line)) {  // "<hash> <state>"; anything else is ignored
    const auto space = line.find(' ');
    if (space != std::string::npos && space > 0)
      state_[line.substr(0, space)] = line.substr(space + 1);
  }
}

bool FinishedRuns::known(const std::string& hash, const std::filesystem::path& run_file) {
  std::lock_guard lock(mutex_);
  load();
  const auto it = state_.find(hash);
  if (it == state_.end()) return false;
  const std::optional<std::string> now = file_state(run_file);
  return now && *now == it->second;
}

void FinishedRuns::note(const std::string& hash, const std::filesystem::path& run_file) {
  const std::optional<std::string> now = file_state(run_file);
  std::lock_guard lock(mutex_);
  load();
  if (!now) return;
  auto& stored = state_[hash];
  if (stored != *now) stored = *now, changed_ = true;
}

void FinishedRuns::save() {
  std::lock_guard lock(mutex_);
  if (!changed_) return;
  std::string text;
  for (const auto& [hash, state] : state_) text += hash + ' ' + state + '\n';
  write_text_atomically(index_path_, text);
  changed_ = false;
}

}  // namespace uavtrack::engine
