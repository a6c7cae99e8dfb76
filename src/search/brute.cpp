// The reference and the physical baseline: one vectorised pass over every point of the window
// (kernel.cpp), nothing built, nothing copied.
#include "backend_entry.hpp"
#include "kernel.hpp"
#include "window.hpp"

namespace uavtrack {
namespace {

class BruteSearch final : public WindowSearch {
 public:
  std::string_view name() const override { return kReferenceBackend; }
  bool exact() const override { return true; }
  void build() override {}

  PointSum radius_sum(const Eigen::Vector3f& c, float radius) const override {
    PointSum sum;
    const Ball ball = make_ball(c, radius);
    for (const ScanView& s : window_) add_ball_sum(s.x, s.y, s.z, {}, ball, sum);
    return sum;
  }

  std::vector<PointRef> radius_points(const Eigen::Vector3f& c, float radius) const override {
    std::vector<PointRef> out;
    std::vector<std::uint32_t> hits;
    const Ball ball = make_ball(c, radius);
    for (std::uint32_t k = 0; k < window_.size(); ++k) {
      hits.clear();
      append_ball_hits(window_[k].x, window_[k].y, window_[k].z, ball, hits);
      for (const std::uint32_t i : hits) out.push_back({k, i});
    }
    return out;
  }

  std::size_t memory_bytes() const override { return sizeof(*this) + window_.memory_bytes(); }
};

}  // namespace

extern constinit const SearchBackendEntry kBruteBackend =
    backend_entry<BruteSearch>(kReferenceBackend, true);

}  // namespace uavtrack
