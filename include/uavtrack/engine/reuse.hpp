#pragma once
// `sweep --reuse-results-from-other-code`: results computed by other code (another build of
// uavtrack) taken for this code's, for when a change is known not to affect them. Never the
// default: a changed filter must report new numbers.
#include <string>
#include <vector>

#include "uavtrack/engine/plan.hpp"
#include "uavtrack/engine/store.hpp"

namespace uavtrack::engine {

struct ReusedRun {
  std::size_t combination = 0;  // index into Plan::combinations
  std::string from_code;        // the code id that computed it
};

/// For each of `wanted` (combinations without a result of this code), a run file in the store
/// with the same identity (key without the code) is copied under this code's hash, keeping its
/// "code" and adding "reused_by_code". When several codes computed it, the file name first in
/// order wins (deterministic).
std::vector<ReusedRun> reuse_other_code(const ResultStore& store, const Plan& plan,
                                        const std::vector<std::size_t>& wanted);

}  // namespace uavtrack::engine
