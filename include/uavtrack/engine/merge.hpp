#pragma once
// Combines the folders of `sweep --shard K/N` runs into one result set, byte-identical (sweep.json,
// recordings/, runs/) to the unsharded sweep. The shards must come from the same sweep (same
// manifest); the output is staged and moved into place whole.
#include <filesystem>
#include <vector>

namespace uavtrack::engine {

struct MergeOutcome {
  std::size_t runs = 0;     // combinations in the merged set
  std::size_t missing = 0;  // planned but in no shard (an unfinished shard)
  std::size_t ignored = 0;  // run files of other plans or other code, left out
};

/// Throws InputError naming the folder when a shard is not a sweep folder or belongs to another
/// sweep. Missing runs are allowed (reported in the outcome) so unfinished shards can be merged
/// and resumed.
MergeOutcome merge_shards(const std::vector<std::filesystem::path>& shards,
                          const std::filesystem::path& out);

}  // namespace uavtrack::engine
