#pragma once
// The filters' parameters, as a tracker config's per-filter objects ("kf", "ekf", "imm", "cv").
// Each filter declares its own struct in its own header and its `fields` list in its own source
// (src/track/<filter>.cpp), and names the struct in its registry entry (filter_registry.hpp);
// FilterParams holds one of each, so the tracker config reads, writes and validates them all
// without naming any, as SearchParams does for the backends. A filter may read another's struct
// (cv-ekf and the covariance-only EKF run on the KF's).
#include <memory>
#include <stdexcept>
#include <string_view>
#include <typeinfo>
#include <utility>
#include <vector>

#include "uavtrack/io/json_reader.hpp"
#include "uavtrack/track/filter_kind.hpp"

namespace uavtrack {

/// When the writer (summary.json, the sweep's config hashes) includes a filter's object.
enum class ParamsWritten {
  always,       // whatever the filter: kf, ekf and imm were always written, and keep their bytes
  when_chosen,  // only when its filter is the chosen one
};

namespace detail {

/// One filter's parameters behind the three visitors of json_io (read, write, validate).
class FilterParamsBase {
 public:
  FilterParamsBase(std::string_view key, FilterKind owner, ParamsWritten written)
      : key_(key), owner_(owner), written_(written) {}
  virtual ~FilterParamsBase() = default;
  virtual std::unique_ptr<FilterParamsBase> clone() const = 0;
  virtual void visit(json_io::Reader& v) = 0;
  virtual void visit(json_io::Writer& v) const = 0;
  virtual void visit(json_io::Validator& v) const = 0;
  /// The parameters if they are a `type`, else null. FilterParams::get asks through this
  /// rather than a dynamic_cast to FilterParamsOf<P>: naming that class instantiates its
  /// visitors, which need P's field list, and only the filter's own source has it (clang
  /// instantiates them at the cast, GCC did not).
  virtual const void* value_if(const std::type_info& type) const = 0;

  /// The writer leaves out the object of a filter not chosen unless it is always written.
  bool written_for(FilterKind chosen) const {
    return written_ == ParamsWritten::always || chosen == owner_;
  }

 protected:
  std::string_view key_;  // the config's key, e.g. "kf"

 private:
  FilterKind owner_;
  ParamsWritten written_;
};

template <class P>
class FilterParamsOf final : public FilterParamsBase {
 public:
  using FilterParamsBase::FilterParamsBase;
  P value;

  std::unique_ptr<FilterParamsBase> clone() const override {
    return std::make_unique<FilterParamsOf>(*this);
  }
  void visit(json_io::Reader& v) override { v(key_.data(), value); }
  void visit(json_io::Writer& v) const override { v(key_.data(), value); }
  void visit(json_io::Validator& v) const override { v(key_.data(), value); }
  const void* value_if(const std::type_info& type) const override {
    return type == typeid(P) ? &value : nullptr;
  }
};

}  // namespace detail

class FilterParams {
 public:
  FilterParams();  // every registered filter's defaults
  FilterParams(const FilterParams& other);
  FilterParams& operator=(const FilterParams& other);
  FilterParams(FilterParams&&) noexcept = default;
  FilterParams& operator=(FilterParams&&) noexcept = default;
  ~FilterParams();

  /// The parameters of the filter whose entry declared P.
  template <class P>
  const P& get() const {
    for (const auto& p : params_)
      if (const void* value = p->value_if(typeid(P))) return *static_cast<const P*>(value);
    throw std::logic_error("FilterParams: no registered filter declares these parameters");
  }
  template <class P>
  P& get() {
    return const_cast<P&>(std::as_const(*this).get<P>());
  }

  /// Every filter's object, for json_io; the writer only those written for `chosen`.
  template <class V>
  void visit(V& v, FilterKind chosen) {
    for (const auto& p : params_) p->visit(v);
    (void)chosen;
  }
  template <class V>
  void visit(V& v, FilterKind chosen) const {
    for (const auto& p : params_)
      if (!json_io::writing<V> || p->written_for(chosen)) std::as_const(*p).visit(v);
  }

 private:
  std::vector<std::unique_ptr<detail::FilterParamsBase>> params_;  // registry order
};

}  // namespace uavtrack
