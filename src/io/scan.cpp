#include "uavtrack/io/scan.hpp"

#include <algorithm>

#include "scratch_map.hpp"

namespace uavtrack {
namespace {

/// The returns' columns back to back in one block of n points.
struct Columns {
  float *x, *y, *z;
  std::uint32_t* offset_ns;
  std::uint8_t *reflectivity, *tag, *line;

  static constexpr std::size_t kBytesPerPoint = 3 * sizeof(float) + sizeof(std::uint32_t) + 3;

  Columns(std::byte* block, std::size_t n)
      : x(reinterpret_cast<float*>(block)),
        y(x + n),
        z(y + n),
        offset_ns(reinterpret_cast<std::uint32_t*>(z + n)),
        reflectivity(reinterpret_cast<std::uint8_t*>(offset_ns + n)),
        tag(reflectivity + n),
        line(tag + n) {}

  void set(std::size_t at, const PointRecord& p) const {
    x[at] = p.x;
    y[at] = p.y;
    z[at] = p.z;
    offset_ns[at] = p.offset_ns;
    reflectivity[at] = p.reflectivity;
    tag[at] = p.tag;
    line[at] = p.line;
  }

  ScanView view(const ScanView& raw, std::size_t from, std::size_t n) const {
    return {raw.start_ns,
            {x + from, n},
            {y + from, n},
            {z + from, n},
            {offset_ns + from, n},
            {reflectivity + from, n},
            {tag + from, n},
            {line + from, n},
            raw.last_shot_offset_ns};
  }
};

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
  // A copy as long as the recording: file-backed (scratch_map), so that it is paged like the
  // recording's own map instead of growing the process's anonymous memory with the recording.
  const std::size_t returns = total - dropped_;
  storage_ = scratch_map(returns * Columns::kBytesPerPoint);
  const Columns columns(storage_.get(), returns);
  views_.reserve(scans.size());
  std::size_t at = 0;
  for (const ScanView& raw : scans) {
    const std::size_t from = at;
    for (std::size_t i = 0; i < raw.size(); ++i)
      if (!is_no_return(raw.x[i], raw.y[i], raw.z[i])) columns.set(at++, raw.point(i));
    ScanView& view = views_.emplace_back(columns.view(raw, from, at - from));
    if (at - from < raw.size() && !view.last_shot_offset_ns)
      view.last_shot_offset_ns = *std::max_element(raw.offset_ns.begin(), raw.offset_ns.end());
  }
}

}  // namespace uavtrack
