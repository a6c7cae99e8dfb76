#include "uavtrack/engine/reuse.hpp"

#include <algorithm>
#include <map>
#include <optional>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/json_reader.hpp"

namespace uavtrack::engine {
namespace fs = std::filesystem;

namespace {

// A run file that is intact (names its own hash) and says which identity it holds.
std::optional<nlohmann::json> intact_run(const fs::path& path) {
  nlohmann::json j;
  try {
    j = json_io::parse(read_text(path), path);  // depth-bounded: the record is copied on
  } catch (const InputError&) {
    return std::nullopt;
  }
  if (!j.is_object() || !j.contains("identity") || !j["identity"].is_string() ||
      !j.contains("code") || !j["code"].is_string() || !j.contains("hash") ||
      j["hash"] != path.stem().string())
    return std::nullopt;
  return j;
}

std::vector<fs::path> run_files(const ResultStore& store) {
  std::vector<fs::path> files;
  const fs::path dir = store.dir() / "runs";
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.is_regular_file() && entry.path().extension() == ".json" &&
        entry.path().filename().string().find(".partial-") == std::string::npos)
      files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<ReusedRun> reuse_other_code(const ResultStore& store, const Plan& plan,
                                        const std::vector<std::size_t>& wanted) {
  std::map<std::string, std::size_t> by_identity;
  for (std::size_t c : wanted) by_identity[plan.combinations[c].identity] = c;
  std::vector<ReusedRun> reused;
  for (const fs::path& path : run_files(store)) {
    if (by_identity.empty()) break;
    auto run = intact_run(path);
    if (!run || (*run)["code"] == plan.code) continue;
    const auto found = by_identity.find((*run)["identity"].get<std::string>());
    if (found == by_identity.end()) continue;
    const Combination& combination = plan.combinations[found->second];
    reused.push_back({found->second, (*run)["code"].get<std::string>()});
    (*run)["hash"] = combination.hash;
    (*run)["reused_by_code"] = plan.code;
    store.write_run(combination.hash, *run);
    by_identity.erase(found);
  }
  std::sort(reused.begin(), reused.end(),
            [](const ReusedRun& a, const ReusedRun& b) { return a.combination < b.combination; });
  return reused;
}

}  // namespace uavtrack::engine
