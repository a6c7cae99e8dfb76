#pragma once
// What identifies the code that produced a result: 16 hex digits of XXH3-64 over the running
// executable's bytes (/proc/self/exe). Any rebuild that changes the machine code changes it, a
// rebuild that does not (a comment, a whitespace edit, ccache) keeps it, and no clock, path or
// git state enters it, so shards and thread counts of one build agree. Shared libraries (PCL,
// TBB) are not part of it.
#include <string>

namespace uavtrack::engine {

/// Computed once per process; throws std::runtime_error when the executable cannot be read.
const std::string& code_id();

}  // namespace uavtrack::engine
