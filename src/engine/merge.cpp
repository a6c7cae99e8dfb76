#include "uavtrack/engine/merge.hpp"

#include <set>

#include "uavtrack/core/error.hpp"
#include "uavtrack/engine/store.hpp"
#include "uavtrack/io/atomic_file.hpp"

namespace uavtrack::engine {
namespace fs = std::filesystem;

namespace {

// Copies every file of `from/sub` into `to/sub`; a file already there must be identical
// (every shard writes the same recordings/ files).
void copy_files(const fs::path& from, const fs::path& to, const char* sub, bool must_match) {
  const fs::path src = from / sub;
  if (!fs::is_directory(src)) return;
  fs::create_directories(to / sub);
  for (const auto& entry : fs::directory_iterator(src)) {
    const std::string name = entry.path().filename().string();
    if (!entry.is_regular_file() || name.find(".partial-") != std::string::npos) continue;
    if (name == "sweep-info.json" || name == "finished-runs.txt") continue;  // this folder's own
    const fs::path target = to / sub / name;
    if (fs::exists(target)) {
      if (must_match && ResultStore::read_json(target) != ResultStore::read_json(entry.path()))
        throw InputError(entry.path(), "merge", "differs from the same file of another shard");
      continue;
    }
    fs::copy_file(entry.path(), target);
  }
}

// What merging relies on: a list of run hashes, each a plain file name.
void check_manifest(const nlohmann::json& m, const fs::path& path) {
  if (!m.is_object() || !m.contains("runs") || !m["runs"].is_array())
    throw InputError(path, "manifest", "no list of runs (\"runs\")");
  for (const auto& hash : m["runs"])
    if (!hash.is_string() || hash.get<std::string>().empty() ||
        hash.get<std::string>().find_first_not_of("0123456789abcdef") != std::string::npos)
      throw InputError(path, "manifest", "runs: " + hash.dump() + " is not a run hash");
}

}  // namespace

MergeOutcome merge_shards(const std::vector<fs::path>& shards, const fs::path& out) {
  if (shards.empty()) throw UsageError("merge: no shard folder given");
  nlohmann::json manifest;
  for (const fs::path& shard : shards) {
    const fs::path path = shard / "sweep.json";
    if (!fs::exists(path)) throw InputError(shard, "sweep.json", "not a sweep folder");
    const nlohmann::json m = ResultStore::read_json(path);
    check_manifest(m, path);
    if (manifest.is_null())
      manifest = m;
    else if (m != manifest)
      throw InputError(path, "manifest", "belongs to another sweep than " + shards[0].string());
  }

  const fs::path staged = create_staging_directory(out);
  MergeOutcome outcome;
  try {
    nlohmann::json infos = nlohmann::json::array();
    for (const fs::path& shard : shards) {
      copy_files(shard, staged, "recordings", true);
      copy_files(shard, staged, "runs", true);
      copy_files(shard, staged, "timing", false);
      if (fs::exists(shard / "timing" / "sweep-info.json"))
        infos.push_back(ResultStore::read_json(shard / "timing" / "sweep-info.json"));
    }
    // Byte-identical to what the unsharded sweep writes: the same manifest, re-serialised.
    ResultStore::write_json(staged / "sweep.json", manifest);
    ResultStore::write_json(staged / "timing" / "sweep-info.json",
                            {{"merged_from", infos}, {"shards", shards.size()}});
    const ResultStore store(staged);
    std::set<std::string> planned;
    for (const auto& hash : manifest.at("runs")) {
      planned.insert(hash.get<std::string>());
      if (store.has_run(hash.get<std::string>()))
        ++outcome.runs;
      else
        ++outcome.missing;
    }
    // Leftovers of an earlier plan or of other code (a shard resumed after a rebuild) are not
    // part of this sweep's results.
    std::vector<fs::path> unplanned;
    for (const auto& entry : fs::directory_iterator(staged / "runs"))
      if (!planned.count(entry.path().stem().string())) unplanned.push_back(entry.path());
    for (const fs::path& path : unplanned) fs::remove(path);
    outcome.ignored = unplanned.size();
    replace_directory(staged, out);
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(staged, ignored);
    throw;
  }
  return outcome;
}

}  // namespace uavtrack::engine
