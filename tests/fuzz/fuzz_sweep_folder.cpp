// A sweep result folder as `merge` and a resume read it: the input is split at NULs into
// sweep.json, one runs/ file (named by its "hash" when that is a plain name) and one timing/
// file; then the folder is merged and its runs looked up, as resuming with and without
// --reuse-results-from-other-code does; and the report's reader loads it.
#include <nlohmann/json.hpp>

#include "fuzz_support.hpp"
#include "sweep_data.hpp"  // the report layer's reader (src/report)
#include "uavtrack/engine/merge.hpp"
#include "uavtrack/engine/reuse.hpp"
#include "uavtrack/engine/store.hpp"

namespace {
std::string run_name(std::string_view run) {
  const auto j = nlohmann::json::parse(run, nullptr, false);
  if (j.is_object() && j.contains("hash") && j["hash"].is_string()) {
    const std::string hash = j["hash"];
    if (!hash.empty() && hash.size() <= 32 &&
        hash.find_first_not_of("0123456789abcdef") == std::string::npos)
      return hash;
  }
  return "0000000000000000";
}
}  // namespace

UAVTRACK_FUZZ_TARGET(sweep_folder) {
  using namespace uavtrack;
  namespace fs = std::filesystem;
  const auto [manifest, rest] = fuzz::split_at_nul(fuzz::as_text(data, size));
  const auto [run, timing] = fuzz::split_at_nul(rest);
  const fs::path shard = fuzz::scratch_dir() / "shard", merged = fuzz::scratch_dir() / "merged";
  fs::remove_all(shard);
  fs::create_directories(shard / "runs");
  fs::create_directories(shard / "timing");
  fuzz::write_file(shard / "sweep.json", manifest);
  const std::string name = run_name(run);
  fuzz::write_file(shard / "runs" / (name + ".json"), run);
  fuzz::write_file(shard / "timing" / (name + ".json"), timing);
  return fuzz::guarded([&] {
    const engine::ResultStore store(shard);
    (void)store.has_run(name);
    (void)store.has_timing(name, {});
    engine::Plan plan;
    plan.code = "fuzz";
    engine::Combination planned;
    planned.hash = "1111111111111111";
    planned.identity = "identity";
    plan.combinations.push_back(planned);
    (void)engine::reuse_other_code(store, plan, {0});
    (void)engine::merge_shards({shard}, merged);
    (void)report::load_sweep(shard);  // what `uavtrack report` reads
  });
}
