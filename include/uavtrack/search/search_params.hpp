#pragma once
// The backends' parameters, as a tracker config's `search` object. Each backend declares its
// own struct with its `fields` list in its own file (src/search/<backend>.cpp) and names the
// struct in its registry entry (neighbor_search.hpp); SearchParams holds one of each, so the
// tracker config reads, writes and validates them all without naming any, and make_search hands
// each backend its own. The keys of all backends stand side by side in the one `search` object
// (`{"kdtree_leaf_size": 10, "voxel_cell_m": 1.0, ...}`), so each key names one backend's field.
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "uavtrack/io/json_reader.hpp"

namespace uavtrack {

namespace detail {

/// One backend's parameters behind the three visitors of json_io (read, write, validate).
class BackendParams {
 public:
  virtual ~BackendParams() = default;
  virtual std::unique_ptr<BackendParams> clone() const = 0;
  virtual void visit(json_io::Reader& v) = 0;
  virtual void visit(json_io::Writer& v) const = 0;
  virtual void visit(json_io::Validator& v) const = 0;
};

template <class P>
class BackendParamsOf final : public BackendParams {
 public:
  P value;

  std::unique_ptr<BackendParams> clone() const override {
    return std::make_unique<BackendParamsOf>(*this);
  }
  void visit(json_io::Reader& v) override { fields(v, value); }
  void visit(json_io::Writer& v) const override { fields(v, value); }
  void visit(json_io::Validator& v) const override { fields(v, value); }
};

}  // namespace detail

/// For a backend's registry entry: its parameters' defaults.
template <class P>
std::unique_ptr<detail::BackendParams> default_params() {
  return std::make_unique<detail::BackendParamsOf<P>>();
}

class SearchParams {
 public:
  SearchParams();  // every registered backend's defaults
  SearchParams(const SearchParams& other);
  SearchParams& operator=(const SearchParams& other);
  SearchParams(SearchParams&&) noexcept = default;
  SearchParams& operator=(SearchParams&&) noexcept = default;
  ~SearchParams();

  /// The parameters of the backend whose entry declared P.
  template <class P>
  const P& get() const {
    for (const auto& p : params_)
      if (const auto* of = dynamic_cast<const detail::BackendParamsOf<P>*>(p.get()))
        return of->value;
    throw std::logic_error("SearchParams: no registered backend declares these parameters");
  }

  /// Every backend's fields, for json_io (see `fields` below).
  template <class V>
  void visit(V& v) {
    for (const auto& p : params_) p->visit(v);
  }
  template <class V>
  void visit(V& v) const {
    for (const auto& p : params_) std::as_const(*p).visit(v);
  }

 private:
  std::vector<std::unique_ptr<detail::BackendParams>> params_;  // registry order
};

template <class V, json_io::Either<SearchParams> S>
void fields(V& v, S& search) {
  search.visit(v);
}

}  // namespace uavtrack
