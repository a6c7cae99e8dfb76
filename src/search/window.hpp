#pragma once
// The scans of a backend's window, oldest first: views into the recording, never copies.
#include <cstddef>
#include <stdexcept>
#include <vector>

#include "uavtrack/io/scan.hpp"
#include "uavtrack/search/neighbor_search.hpp"

namespace uavtrack {

// A vector with a moving front instead of a deque: a deque allocates a block every few scans
// pushed (and frees one every few evicted), i.e. in the tracking loop; this reuses the evicted
// slots once its capacity covers the largest window, so it allocates nothing after warm-up.
class ScanWindow {
 public:
  void clear() {
    scans_.clear();
    front_ = 0;
  }
  void add(const ScanView& scan) {
    if (front_ > 0 && scans_.size() == scans_.capacity()) {
      scans_.erase(scans_.begin(), scans_.begin() + static_cast<std::ptrdiff_t>(front_));
      front_ = 0;
    }
    scans_.push_back(scan);
  }
  void evict_oldest() {
    if (size() == 0) throw std::logic_error("evict_oldest on an empty window");
    if (++front_ == scans_.size()) clear();
  }
  std::size_t size() const { return scans_.size() - front_; }
  const ScanView& operator[](std::size_t i) const { return scans_[front_ + i]; }
  auto begin() const { return scans_.begin() + static_cast<std::ptrdiff_t>(front_); }
  auto end() const { return scans_.end(); }
  /// The views themselves (the points belong to the recording).
  std::size_t memory_bytes() const { return size() * sizeof(ScanView); }
  std::size_t point_count() const {
    std::size_t n = 0;
    for (const auto& s : *this) n += s.size();
    return n;
  }

 private:
  std::vector<ScanView> scans_;
  std::size_t front_ = 0;  // scans_[0, front_) are evicted
};

/// The window bookkeeping of a backend that keeps nothing per scan beyond the window itself
/// (it reads the window in build() or at query time).
class WindowSearch : public NeighborSearch {
 public:
  void clear() override { window_.clear(); }
  void add_scan(const ScanView& scan) override { window_.add(scan); }
  void evict_oldest() override { window_.evict_oldest(); }
  std::size_t window_scans() const override { return window_.size(); }

 protected:
  ScanWindow window_;
};

}  // namespace uavtrack
