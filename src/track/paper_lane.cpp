// The paper's Algorithm 1, one frame at a time: predict to the window's end, take the mean of
// the points within the radius as the measurement, update (or miss).
#include <chrono>

#include "lane.hpp"
#include "uavtrack/track/filter.hpp"

namespace uavtrack::detail {
namespace {

class PaperLane final : public Lane {
 public:
  PaperLane(const TrackerConfig& config, const TrackStart& start, std::vector<FrameResult>& out)
      : filter_(make_filter(config, start.stamp_s, start.position_sensor)),
        radius_m_(config.radius_m),
        radius_(static_cast<float>(config.radius_m)),
        widens_(config.filter == FilterKind::cv),
        miss_(config.miss),
        out_(out) {}

  void step(const NeighborSearch& search, const FrameInput& frame) override {
    FrameResult& r = out_.emplace_back();  // reserved: no allocation
    r.stamp_s = frame.stamp_s;
    r.integrate_s = frame.integrate_s;
    const auto t0 = Clock::now();
    r.search_centre = filter_->predict(frame.stamp_s);
    const auto t1 = Clock::now();
    const float radius =
        widens_ ? static_cast<float>(filter_->search_radius(frame.stamp_s, radius_m_)) : radius_;
    const PointSum sum = search.radius_sum(r.search_centre.cast<float>(), radius);
    const auto t2 = Clock::now();
    if (sum.empty()) {
      filter_->miss(miss_);
    } else {
      filter_->update(sum.mean());
    }
    r.estimate = filter_->position();
    const auto t3 = Clock::now();
    r.detected = !sum.empty();
    r.points = sum.count;
    r.search_s = seconds(t1, t2);
    r.filter_s = seconds(t0, t1) + seconds(t2, t3);
  }

  Motion motion() const override { return motion_of(*filter_); }

 private:
  std::unique_ptr<Filter> filter_;
  double radius_m_;
  float radius_;
  bool widens_;  // the paper's CV: the radius grows with the time since the last detection
  MissPolicy miss_;
  std::vector<FrameResult>& out_;
};

}  // namespace

Motion motion_of(const Filter& filter) {
  const double t = filter.stamp();
  const Eigen::Vector3d p = filter.extrapolate(t);
  return {p, (filter.extrapolate(t + 1.0) - p).norm()};
}

std::unique_ptr<Lane> make_paper_lane(const TrackerConfig& config, const TrackStart& start,
                                      std::vector<FrameResult>& out) {
  return std::make_unique<PaperLane>(config, start, out);
}

}  // namespace uavtrack::detail
