#pragma once
// One Livox scan as columns (SoA). Every consumer on the hot path (the neighbour-search backends)
// reads x, y and z as separate contiguous float arrays, which vectorises a distance test without
// gathers; the per-point metadata columns are only touched by importers and exporters.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "uavtrack/io/scratch_vector.hpp"

namespace uavtrack {

/// Readers and writers reject coordinates that are not finite or beyond this (a corrupt file:
/// the Horizon reaches 260 m); it also keeps fixed-point sums of points far from overflow.
inline constexpr float kMaxCoordinateM = 1e4f;

/// The Livox driver's CustomMsg point fields, so real data imports without loss.
struct PointRecord {
  float x = 0, y = 0, z = 0;  // metres, sensor frame (x forward, y left, z up)
  std::uint8_t reflectivity = 0;
  std::uint8_t tag = 0;
  std::uint8_t line = 0;        // laser 0..5
  std::uint32_t offset_ns = 0;  // from the scan's start
};

/// A read-only view of one scan; for a recording it points straight into the memory map.
struct ScanView {
  std::int64_t start_ns = 0;  // since the epoch of the recording's clock
  std::span<const float> x, y, z;
  std::span<const std::uint32_t> offset_ns;
  std::span<const std::uint8_t> reflectivity, tag, line;
  /// The offset of the scan's last shot when that shot is not among the points (ReturnScans
  /// dropped it); unset: the largest offset_ns. Frame stamps are the sensor's time, whatever
  /// returned.
  std::optional<std::uint32_t> last_shot_offset_ns;

  std::size_t size() const { return x.size(); }
  bool empty() const { return x.empty(); }
  double start_s() const { return static_cast<double>(start_ns) * 1e-9; }
  /// When point i was measured, in seconds on the recording's clock.
  double point_time_s(std::size_t i) const {
    return start_s() + static_cast<double>(offset_ns[i]) * 1e-9;
  }
  PointRecord point(std::size_t i) const {
    return {x[i], y[i], z[i], reflectivity[i], tag[i], line[i], offset_ns[i]};
  }
};

/// An owning scan, for writers, simulators and tests.
struct ScanBuffer {
  std::int64_t start_ns = 0;
  std::vector<float> x, y, z;
  std::vector<std::uint32_t> offset_ns;
  std::vector<std::uint8_t> reflectivity, tag, line;

  std::size_t size() const { return x.size(); }
  void clear() {
    x.clear();
    y.clear();
    z.clear();
    offset_ns.clear();
    reflectivity.clear();
    tag.clear();
    line.clear();
  }
  void reserve(std::size_t n) {
    x.reserve(n);
    y.reserve(n);
    z.reserve(n);
    offset_ns.reserve(n);
    reflectivity.reserve(n);
    tag.reserve(n);
    line.reserve(n);
  }
  void push_back(const PointRecord& p) {
    x.push_back(p.x);
    y.push_back(p.y);
    z.push_back(p.z);
    offset_ns.push_back(p.offset_ns);
    reflectivity.push_back(p.reflectivity);
    tag.push_back(p.tag);
    line.push_back(p.line);
  }
  ScanView view() const {
    return {start_ns, x, y, z, offset_ns, reflectivity, tag, line, std::nullopt};
  }
};

/// A shot that saw nothing: Livox drivers (and the simulator, `no_return: flagged`) keep it as
/// a point at the sensor's origin.
inline bool is_no_return(float x, float y, float z) {
  return x == 0 && y == 0 && z == 0;
}

/// The scans without their no-return shots, every column kept: what the tracker integrates.
/// Such a shot sits at the sensor, so it can never be near a target, yet over open sky it is
/// half of a Livox scan, and every backend would index it every frame. Each scan is cleaned
/// once, as a real tracker would on its arrival, so no frame's latency pays for it. When no
/// scan has a no-return, the views are copies of the input's and no point is copied: what they
/// view (a recording's memory map) must then outlive this object.
/// The returns are copied into memory mapped from an unlinked temporary file, not the heap: a
/// recording's worth of points (about 2.2 MB per second of the default preset) is then paged like
/// the recording itself, and the process's anonymous memory does not grow with its length.
class ReturnScans {
 public:
  explicit ReturnScans(std::span<const ScanView> scans);
  ReturnScans(const ReturnScans&) = delete;  // the views point into this object's storage
  ReturnScans& operator=(const ReturnScans&) = delete;
  ReturnScans(ReturnScans&&) = default;  // the storage and the views move unchanged
  ReturnScans& operator=(ReturnScans&&) = default;

  std::span<const ScanView> scans() const { return views_; }
  std::size_t dropped() const { return dropped_; }

 private:
  std::shared_ptr<std::byte> storage_;  // every scan's returns, column by column
  ScratchVector<ScanView> views_;       // one per scan: file-backed too
  std::size_t dropped_ = 0;
};

}  // namespace uavtrack
