#pragma once
// A backend's registry entry (neighbor_search.hpp), made in the backend's own file:
//   extern const SearchBackendEntry kNanoflannBackend =
//       backend_entry<NanoflannSearch, NanoflannParams>("nanoflann", true);
// The backend is constructed from its parameters struct (or from nothing when it has none).
#include <memory>
#include <string_view>
#include <type_traits>

#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {
namespace detail {

template <class Search, class P>
std::unique_ptr<NeighborSearch> make_backend([[maybe_unused]] const SearchParams& params) {
  if constexpr (std::is_void_v<P>)
    return std::make_unique<Search>();
  else
    return std::make_unique<Search>(params.get<P>());
}

}  // namespace detail

/// The entry of backend Search, whose parameters are P (void: it has none), with its fast path
/// (SearchBackendEntry::make_fast) when it has one.
template <class Search, class P = void>
constexpr SearchBackendEntry backend_entry(
    std::string_view name, bool exact,
    std::unique_ptr<NeighborSearch> (*make_fast)(const SearchParams&) = nullptr) {
  if constexpr (std::is_void_v<P>)
    return {name, exact, &detail::make_backend<Search, P>, nullptr, make_fast};
  else
    return {name, exact, &detail::make_backend<Search, P>, &default_params<P>, make_fast};
}

}  // namespace uavtrack
