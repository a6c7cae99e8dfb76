#include "uavtrack/engine/store.hpp"

#include <fstream>
#include <sstream>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/atomic_file.hpp"

namespace uavtrack::engine {
namespace fs = std::filesystem;

ResultStore::ResultStore(fs::path dir) : dir_(std::move(dir)) {}

fs::path ResultStore::run_path(const std::string& hash) const {
  return dir_ / "runs" / (hash + ".json");
}
fs::path ResultStore::timing_path(const std::string& group_hash) const {
  return dir_ / "timing" / (group_hash + ".json");
}
fs::path ResultStore::recording_path(const std::string& id) const {
  return dir_ / "recordings" / (id + ".json");
}

bool ResultStore::has_run(const std::string& hash) const {
  const fs::path path = run_path(hash);
  if (!fs::exists(path)) return false;
  std::ifstream in(path, std::ios::binary);
  const auto j = nlohmann::json::parse(in, nullptr, false);
  return !j.is_discarded() && j.is_object() && j.contains("hash") && j["hash"] == hash;
}

bool ResultStore::has_timing(const std::string& group_hash) const {
  std::ifstream in(timing_path(group_hash), std::ios::binary);
  if (!in) return false;
  const auto j = nlohmann::json::parse(in, nullptr, false);
  return !j.is_discarded() && j.is_object();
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

nlohmann::json ResultStore::read_json(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "open", "cannot read the file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path, at_byte(e.byte), "not valid JSON");
  }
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
