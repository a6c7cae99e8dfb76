#pragma once
// The filters' registry, as the search backends have one (neighbor_search.hpp): each filter
// defines its entry in its own source (src/track/<filter>.cpp) with its name, a line of help,
// its factory, its measurement noise and its own parameters; the registry (filter_registry.cpp)
// lists the entries. Names, help texts, the config's per-filter objects and the contract tests
// (tests/track/test_filter_contract.cpp) all come from this list.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/track/filter.hpp"
#include "uavtrack/track/filter_params.hpp"

namespace uavtrack {

/// A search radius that widens while the target is unseen: base + growth_mps x (the time since
/// the filter's last update), at most max(base, max_radius_m). The loop applies it (lane.hpp).
struct SearchWidening {
  double growth_mps = 0;
  double max_radius_m = 0;
};

struct FilterEntry {
  FilterKind kind;
  std::string_view name;  // as --filter and a config's "filter" spell it
  std::string_view help;  // one line: what it is
  /// The filter with its parameters, at rest at `position` at `stamp_s`.
  std::unique_ptr<Filter> (*make)(const FilterParams& params, double stamp_s,
                                  const Eigen::Vector3d& position);
  /// Its measurement noise (sigma_z, m); 0 for a filter without one.
  double (*measurement_sigma)(const FilterParams& params);
  /// Its own parameters' defaults (filter_params<P>), nullptr: it has none of its own.
  std::unique_ptr<detail::FilterParamsBase> (*params)() = nullptr;
  /// The loop widens the search radius of this filter while the target is unseen (cv, the
  /// paper's method); nullptr: the configured radius (or the gate's) whatever the time.
  SearchWidening (*widening)(const FilterParams& params) = nullptr;
};

/// For a filter's registry entry: the defaults of its parameters P, the object `key` of a
/// tracker config, owned by filter `owner`.
template <class P>
std::unique_ptr<detail::FilterParamsBase> own_params(std::string_view key, FilterKind owner,
                                                     ParamsWritten written) {
  return std::make_unique<detail::FilterParamsOf<P>>(key, owner, written);
}

/// Every registered filter, in the order of --filter's help.
std::span<const FilterEntry* const> filter_entries();
const FilterEntry& filter_entry(FilterKind kind);
/// The registered names joined by `separator` ("kf | ekf | cv | ..."), for a command's help.
std::string filter_names_help(std::string_view separator = " | ");

}  // namespace uavtrack
