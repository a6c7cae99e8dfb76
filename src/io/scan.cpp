#include "uavtrack/io/scan.hpp"

#include <algorithm>

namespace uavtrack {
namespace {

template <class T>
std::span<const T> slice(const std::vector<T>& column, std::size_t from, std::size_t count) {
  return std::span<const T>(column).subspan(from, count);
}

}  // namespace

ReturnScans::ReturnScans(std::span<const ScanView> scans) {
  std::size_t total = 0;
  for (const ScanView& s : scans) {
    total += s.size();
    for (std::size_t i = 0; i < s.size(); ++i) dropped_ += is_no_return(s.x[i], s.y[i], s.z[i]);
  }
  if (dropped_ == 0) {
    views_.assign(scans.begin(), scans.end());
    return;
  }
  points_.reserve(total - dropped_);  // one allocation per column
  std::vector<std::size_t> begin;
  begin.reserve(scans.size());
  for (const ScanView& s : scans) {
    begin.push_back(points_.size());
    for (std::size_t i = 0; i < s.size(); ++i)
      if (!is_no_return(s.x[i], s.y[i], s.z[i])) points_.push_back(s.point(i));
  }
  views_.reserve(scans.size());
  for (std::size_t k = 0; k < scans.size(); ++k) {
    const std::size_t from = begin[k];
    const std::size_t n = (k + 1 < scans.size() ? begin[k + 1] : points_.size()) - from;
    const ScanView& raw = scans[k];
    ScanView& view = views_.emplace_back(
        ScanView{raw.start_ns, slice(points_.x, from, n), slice(points_.y, from, n),
                 slice(points_.z, from, n), slice(points_.offset_ns, from, n),
                 slice(points_.reflectivity, from, n), slice(points_.tag, from, n),
                 slice(points_.line, from, n), raw.last_shot_offset_ns});
    if (n < raw.size() && !view.last_shot_offset_ns)
      view.last_shot_offset_ns = *std::max_element(raw.offset_ns.begin(), raw.offset_ns.end());
  }
}

}  // namespace uavtrack
