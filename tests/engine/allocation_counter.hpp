#pragma once
// Counts calls of the global operator new while enabled (allocation_counter.cpp replaces it for
// the whole engine test binary; disabled, it only forwards to malloc).
#include <cstddef>

namespace uavtrack::testing_support {

void count_allocations(bool enabled);
std::size_t allocations_counted();  // since the last count_allocations(true)

}  // namespace uavtrack::testing_support
