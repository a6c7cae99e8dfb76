// The registry: every filter's entry, defined in the filter's own file.
#include "uavtrack/track/filter_registry.hpp"

#include <array>
#include <vector>

#include "uavtrack/core/error.hpp"
#include "uavtrack/track/config.hpp"

namespace uavtrack {

extern const FilterEntry kKfFilter, kEkfFilter, kCvFilter, kCvEkfFilter, kImmFilter, kCvNaiveFilter;

namespace {

constexpr std::array kFilters{&kKfFilter,    &kEkfFilter, &kCvFilter,
                              &kCvEkfFilter, &kImmFilter, &kCvNaiveFilter};

}  // namespace

std::span<const FilterEntry* const> filter_entries() {
  return kFilters;
}

const FilterEntry& filter_entry(FilterKind kind) {
  for (const FilterEntry* f : kFilters)
    if (f->kind == kind) return *f;
  throw std::logic_error("filter_entry: a FilterKind without a registry entry");
}

std::string filter_names_help(std::string_view separator) {
  std::string help;
  for (const FilterEntry* f : kFilters)
    help += (help.empty() ? "" : std::string(separator)) + std::string(f->name);
  return help;
}

std::span<const json_io::Name<FilterKind>> names(FilterKind) {
  static const std::vector<json_io::Name<FilterKind>> table = [] {
    std::vector<json_io::Name<FilterKind>> all;
    for (const FilterEntry* f : kFilters) all.push_back({f->kind, f->name});
    return all;
  }();
  return table;
}

FilterParams::FilterParams() {
  for (const FilterEntry* f : kFilters)
    if (f->params) params_.push_back(f->params());
}

FilterParams::FilterParams(const FilterParams& other) {
  params_.reserve(other.params_.size());
  for (const auto& p : other.params_) params_.push_back(p->clone());
}

FilterParams& FilterParams::operator=(const FilterParams& other) {
  if (this != &other) *this = FilterParams(other);
  return *this;
}

FilterParams::~FilterParams() = default;

double measurement_sigma(const TrackerConfig& config) {
  return filter_entry(config.filter).measurement_sigma(config.filter_params);
}

std::unique_ptr<Filter> make_filter(const TrackerConfig& config, double stamp_s,
                                    const Eigen::Vector3d& position) {
  return filter_entry(config.filter).make(config.filter_params, stamp_s, position);
}

}  // namespace uavtrack
