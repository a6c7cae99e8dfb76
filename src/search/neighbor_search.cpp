// The registry: every backend's entry, defined in the backend's own file.
#include "uavtrack/search/neighbor_search.hpp"

#include <array>

#include "uavtrack/core/error.hpp"

namespace uavtrack {

extern const SearchBackendEntry kBruteBackend, kPclKdtreeBackend, kNanoflannBackend,
    kPclOctreeBackend, kOctomapBackend, kVoxelHashBackend, kPclVoxelgridBackend;

namespace {

constexpr std::array kBackends{&kBruteBackend,       &kPclKdtreeBackend, &kNanoflannBackend,
                               &kPclOctreeBackend,   &kOctomapBackend,   &kVoxelHashBackend,
                               &kPclVoxelgridBackend};

}  // namespace

std::span<const SearchBackendEntry* const> search_backends() {
  return kBackends;
}

std::vector<std::string> search_backend_names() {
  std::vector<std::string> names;
  for (const SearchBackendEntry* b : kBackends) names.emplace_back(b->name);
  return names;
}

const SearchBackendEntry* find_search_backend(std::string_view name) {
  for (const SearchBackendEntry* b : kBackends)
    if (name == b->name) return b;
  return nullptr;
}

const SearchBackendEntry& search_backend(std::string_view name) {
  if (const SearchBackendEntry* b = find_search_backend(name)) return *b;
  std::string known;
  for (const SearchBackendEntry* b : kBackends)
    known += std::string(known.empty() ? "" : ", ") + std::string(b->name);
  throw UsageError("unknown search backend '" + std::string(name) + "' (known: " + known + ")");
}

std::unique_ptr<NeighborSearch> make_search(std::string_view name, const SearchParams& params,
                                            SearchPath path) {
  const SearchBackendEntry& entry = search_backend(name);
  if (path == SearchPath::fast && entry.make_fast) return entry.make_fast(params);
  return entry.make(params);
}

}  // namespace uavtrack
