#pragma once
// The scans of a backend's window, oldest first: views into the recording, never copies.
#include <deque>
#include <stdexcept>

#include "uavtrack/io/scan.hpp"

namespace uavtrack {

class ScanWindow {
 public:
  void clear() { scans_.clear(); }
  void add(const ScanView& scan) { scans_.push_back(scan); }
  void evict_oldest() {
    if (scans_.empty()) throw std::logic_error("evict_oldest on an empty window");
    scans_.pop_front();
  }
  std::size_t size() const { return scans_.size(); }
  const ScanView& operator[](std::size_t i) const { return scans_[i]; }
  auto begin() const { return scans_.begin(); }
  auto end() const { return scans_.end(); }
  /// The views themselves (the points belong to the recording).
  std::size_t memory_bytes() const { return scans_.size() * sizeof(ScanView); }
  std::size_t point_count() const {
    std::size_t n = 0;
    for (const auto& s : scans_) n += s.size();
    return n;
  }

 private:
  std::deque<ScanView> scans_;
};

}  // namespace uavtrack
