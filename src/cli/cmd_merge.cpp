// `uavtrack merge SHARD_DIR... -o DIR`: the result set of `sweep --shard` parts as one.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "uavtrack/engine/merge.hpp"

namespace uavtrack::cli {
namespace {

struct MergeCliOptions {
  std::vector<std::string> shards;
  std::string output;
};

CommandRegistration register_merge{
    "merge", [](CLI::App& app) {
      auto* sub = app.add_subcommand("merge", "Merge the folders of sweep shards into one");
      auto o = std::make_shared<MergeCliOptions>();
      sub->add_option("SHARD_DIR", o->shards, "Shard result folders")->required();
      sub->add_option("-o,--output", o->output, "Merged folder (replaced)")->required();
      on_run(sub, [o] {
        const std::vector<std::filesystem::path> shards(o->shards.begin(), o->shards.end());
        const engine::MergeOutcome outcome = engine::merge_shards(shards, o->output);
        std::cout << o->output << ": " << outcome.runs << " runs from " << shards.size()
                  << " shards";
        if (outcome.missing) std::cout << ", " << outcome.missing << " planned runs missing";
        if (outcome.ignored)
          std::cout << ", " << outcome.ignored << " runs of other plans or code left out";
        std::cout << "\n";
        return 0;
      });
    }};

}  // namespace
}  // namespace uavtrack::cli
