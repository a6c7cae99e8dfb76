// The tracking loop (the paper's Algorithm 1) over one window stream shared by every
// configuration of a group: per frame the window is updated and built once, then each
// configuration predicts, searches its radius around the prediction and updates its filter.
#include "uavtrack/track/tracker.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <memory>
#include <stdexcept>

#include "uavtrack/io/error.hpp"
#include "uavtrack/track/filter.hpp"
#include "uavtrack/track/integration.hpp"

namespace uavtrack {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

bool same_search(const SearchParams& a, const SearchParams& b) {
  return json_io::write(a) == json_io::write(b);  // every field, as config.hpp lists them
}

void check_group(std::span<const TrackerConfig> configs) {
  const TrackerConfig& first = configs.front();
  for (const TrackerConfig& c : configs) {
    validate(c);
    if (c.integration.scans != first.integration.scans ||
        c.integration.sliding != first.integration.sliding || c.backend != first.backend ||
        !same_search(c.search, first.search))
      throw UsageError(
          "track_group: every configuration must share integration (N, sliding), backend and "
          "search parameters");
  }
}

// One configuration's state in the lockstep loop.
struct Lane {
  std::unique_ptr<Filter> filter;
  float radius;
  MissPolicy miss;
  std::vector<FrameResult>* out;

  void step(const NeighborSearch& search, double stamp_s, double integrate_s) const {
    FrameResult& r = out->emplace_back();  // reserved: no allocation
    r.stamp_s = stamp_s;
    r.integrate_s = integrate_s;
    const auto t0 = Clock::now();
    r.search_centre = filter->predict(stamp_s);
    const auto t1 = Clock::now();
    const PointSum sum = search.radius_sum(r.search_centre.cast<float>(), radius);
    const auto t2 = Clock::now();
    if (sum.empty()) {
      filter->miss(miss);
    } else {
      filter->update(sum.mean());
    }
    r.estimate = filter->position();
    const auto t3 = Clock::now();
    r.detected = !sum.empty();
    r.points = sum.count;
    r.search_s = seconds(t1, t2);
    r.filter_s = seconds(t0, t1) + seconds(t2, t3);
  }
};

}  // namespace

TrackStart track_start(const RecordingMeta& meta) {
  const Eigen::Affine3d sensor_to_world(meta.sensor_to_world);
  return {meta.initial_time_s, sensor_to_world.inverse() * meta.initial_position_world};
}

std::vector<std::vector<FrameResult>> track_group(std::span<const ScanView> scans,
                                                  const TrackStart& start,
                                                  std::span<const TrackerConfig> configs) {
  if (configs.empty()) return {};
  check_group(configs);
  if (scans.empty()) throw std::invalid_argument("track: no scans");

  const TrackerConfig& shared = configs.front();
  const std::unique_ptr<NeighborSearch> search = make_search(shared.backend, shared.search);
  const WindowStream stream(scans, shared.integration);

  // A start stamp after the first frame (a recording whose clock disagrees with its metadata)
  // would make the first prediction go back in time: the filters then start at that frame.
  const double start_s =
      stream.frame_count() == 0 ? start.stamp_s : std::min(start.stamp_s, stream.stamp_s(0));
  std::vector<std::vector<FrameResult>> results(configs.size());
  std::vector<Lane> lanes;
  lanes.reserve(configs.size());
  for (std::size_t i = 0; i < configs.size(); ++i) {
    results[i].reserve(stream.frame_count());
    lanes.push_back({make_filter(configs[i], start_s, start.position_sensor),
                     static_cast<float>(configs[i].radius_m), configs[i].miss, &results[i]});
  }

  for (std::size_t k = 0; k < stream.frame_count(); ++k) {
    const auto t0 = Clock::now();
    stream.load(k, *search);
    const double integrate_s = seconds(t0, Clock::now());
    const double stamp_s = stream.stamp_s(k);
    for (const Lane& lane : lanes) lane.step(*search, stamp_s, integrate_s);
  }
  return results;
}

std::vector<FrameResult> track(std::span<const ScanView> scans, const TrackStart& start,
                               const TrackerConfig& config) {
  auto results = track_group(scans, start, std::span<const TrackerConfig>(&config, 1));
  return std::move(results.front());
}

}  // namespace uavtrack
