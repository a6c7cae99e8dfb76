#include "uavtrack/engine/store.hpp"

#include <optional>
#include <ostream>

#include "finished_runs.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/atomic_file.hpp"
#include "uavtrack/io/json_reader.hpp"

namespace uavtrack::engine {
namespace fs = std::filesystem;

ResultStore::ResultStore(fs::path dir)
    : dir_(std::move(dir)), finished_(std::make_shared<FinishedRuns>(dir_)) {}

fs::path ResultStore::run_path(const std::string& hash) const {
  return dir_ / "runs" / (hash + ".json");
}
fs::path ResultStore::timing_path(const std::string& group_hash) const {
  return dir_ / "timing" / (group_hash + ".json");
}
fs::path ResultStore::recording_path(const std::string& id) const {
  return dir_ / "recordings" / (id + ".json");
}

namespace {

// A result file that is absent or unreadable (an interrupted sweep's) is simply not there yet.
std::optional<nlohmann::json> stored_object(const fs::path& path) {
  if (!fs::exists(path)) return std::nullopt;
  try {
    nlohmann::json j = json_io::read_file(path);
    if (j.is_object()) return j;
  } catch (const InputError&) {
  }
  return std::nullopt;
}

}  // namespace

bool ResultStore::has_run(const std::string& hash) const {
  const fs::path path = run_path(hash);
  if (finished_->known(hash, path)) return true;
  const auto j = stored_object(path);
  if (!j) return false;
  const auto stored = j->find("hash");  // any JSON may sit in a result folder: check the type
  const bool whole = stored != j->end() && stored->is_string() && *stored == hash;
  if (whole) finished_->note(hash, path);
  return whole;
}

void ResultStore::write_run(const std::string& hash,
                            const std::function<void(std::ostream&)>& write) const {
  write_streamed(run_path(hash), write);
  finished_->note(hash, run_path(hash));
}

void ResultStore::write_run(const std::string& hash, const nlohmann::json& run) const {
  write_json(run_path(hash), run, false);
  finished_->note(hash, run_path(hash));
}

void ResultStore::save_finished_runs() const {
  finished_->save();
}

bool ResultStore::has_timing(const std::string& group_hash,
                             const nlohmann::json& conditions) const {
  const auto j = stored_object(timing_path(group_hash));
  if (!j) return false;
  const auto group = j->find("group"), measured_with = j->find("measured_with");
  return group != j->end() && *group == group_hash && measured_with != j->end() &&
         *measured_with == conditions;
}

std::mutex& ResultStore::write_mutex() {
  static std::mutex mutex;
  return mutex;
}

void ResultStore::write_json(const fs::path& path, const nlohmann::json& j, bool pretty) {
  const std::string text = j.dump(pretty ? 1 : -1) + "\n";
  std::lock_guard lock(write_mutex());
  write_text_atomically(path, text);
}

void ResultStore::write_streamed(const fs::path& path,
                                 const std::function<void(std::ostream&)>& write) {
  std::lock_guard lock(write_mutex());
  write_file_atomically(path, [&](std::ostream& out) {
    write(out);
    out << '\n';
  });
}

nlohmann::json ResultStore::read_json(const fs::path& path) {
  return json_io::read_file(path);
}

void ResultStore::remove_partials() const {
  for (const char* sub : {"runs", "timing", "recordings", ""}) {
    const fs::path d = dir_ / sub;
    if (!fs::is_directory(d)) continue;
    for (const auto& entry : fs::directory_iterator(d))
      if (entry.path().filename().string().find(".partial-") != std::string::npos) {
        std::error_code ignored;
        fs::remove(entry.path(), ignored);
      }
  }
}

}  // namespace uavtrack::engine
