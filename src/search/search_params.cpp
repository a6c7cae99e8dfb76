#include "uavtrack/search/search_params.hpp"

#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

SearchParams::SearchParams() {
  for (const SearchBackendEntry* b : search_backends())
    if (b->params) params_.push_back(b->params());
}

SearchParams::SearchParams(const SearchParams& other) {
  params_.reserve(other.params_.size());
  for (const auto& p : other.params_) params_.push_back(p->clone());
}

SearchParams& SearchParams::operator=(const SearchParams& other) {
  if (this != &other) *this = SearchParams(other);
  return *this;
}

SearchParams::~SearchParams() = default;

}  // namespace uavtrack
