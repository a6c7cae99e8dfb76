// The reference: one linear pass over every point of the window with the canonical in_ball().
#include "backends.hpp"
#include "window.hpp"

namespace uavtrack {
namespace {

class BruteSearch final : public NeighborSearch {
 public:
  std::string_view name() const override { return "brute"; }
  bool exact() const override { return true; }
  void clear() override { window_.clear(); }
  void add_scan(const ScanView& scan) override { window_.add(scan); }
  void evict_oldest() override { window_.evict_oldest(); }
  std::size_t window_scans() const override { return window_.size(); }
  void build() override {}

  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    PointSum sum;
    const float r2 = radius * radius;
    for (const ScanView& s : window_)
      for (std::size_t i = 0; i < s.size(); ++i)
        if (in_ball(s.x[i], s.y[i], s.z[i], c.x(), c.y(), c.z(), r2)) sum.add(s.x[i], s.y[i], s.z[i]);
    return sum;
  }

  std::vector<PointRef> radius_points(const Eigen::Vector3f& c, float radius) const override {
    std::vector<PointRef> out;
    const float r2 = radius * radius;
    for (std::uint32_t k = 0; k < window_.size(); ++k) {
      const ScanView& s = window_[k];
      for (std::uint32_t i = 0; i < s.size(); ++i)
        if (in_ball(s.x[i], s.y[i], s.z[i], c.x(), c.y(), c.z(), r2)) out.push_back({k, i});
    }
    return out;
  }

  std::size_t memory_bytes() const override { return sizeof(*this); }

 private:
  ScanWindow window_;
};

}  // namespace

std::unique_ptr<NeighborSearch> make_brute_search(const SearchParams&) {
  return std::make_unique<BruteSearch>();
}

}  // namespace uavtrack
