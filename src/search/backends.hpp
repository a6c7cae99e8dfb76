#pragma once
// Factories of the backends, one per file; registry.cpp maps names to them.
#include <memory>

#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

std::unique_ptr<NeighborSearch> make_brute_search(const SearchParams& params);

}  // namespace uavtrack
