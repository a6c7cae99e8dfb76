#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "track/synthetic.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/track/integration.hpp"
#include "uavtrack/track/kf.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack {
namespace {

using test::SyntheticTarget;

struct Scenario {
  SyntheticTarget target;
  std::vector<ScanBuffer> buffers = target.make();
  std::vector<ScanView> scans = test::views(buffers);
  TrackStart start{target.start_s(), target.centre(target.start_s())};
};

// Error against the true centre at the frame stamp: mean and maximum over the frames.
std::pair<double, double> errors(const FrameResults& frames, const SyntheticTarget& t) {
  double sum = 0, max = 0;
  for (const FrameResult& f : frames) {
    const double e = (f.estimate - t.centre(f.stamp_s)).norm();
    sum += e;
    max = std::max(max, e);
  }
  return {sum / static_cast<double>(frames.size()), max};
}

struct TrackerCase {
  FilterKind filter;
  int scans_per_frame;
  bool sliding;
};

class TracksTheSyntheticTarget : public testing::TestWithParam<TrackerCase> {};

TEST_P(TracksTheSyntheticTarget, WithSmallError) {
  const Scenario s;
  TrackerConfig config;
  config.filter = GetParam().filter;
  config.integration = {GetParam().scans_per_frame, GetParam().sliding};
  const auto frames = track(s.scans, s.start, config);
  const std::size_t n = s.scans.size(), N = static_cast<std::size_t>(GetParam().scans_per_frame);
  ASSERT_EQ(frames.size(), GetParam().sliding ? n - N + 1 : n / N);
  const auto [mean, max] = errors(frames, s.target);
  // The surface points' centroid sits ~r/2 in front of the centre; the window adds its lag.
  EXPECT_LT(mean, 0.2) << to_string(config.filter);
  EXPECT_LT(max, 0.45) << to_string(config.filter);  // never lost
  for (const FrameResult& f : frames) EXPECT_TRUE(f.detected || N == 1);
}

INSTANTIATE_TEST_SUITE_P(
    FiltersAndWindows, TracksTheSyntheticTarget,
    testing::Values(TrackerCase{FilterKind::kf, 2, false}, TrackerCase{FilterKind::ekf, 2, false},
                    TrackerCase{FilterKind::cv, 2, false}, TrackerCase{FilterKind::kf, 5, false},
                    TrackerCase{FilterKind::ekf, 5, false}, TrackerCase{FilterKind::cv, 5, false},
                    TrackerCase{FilterKind::kf, 5, true}, TrackerCase{FilterKind::ekf, 5, true},
                    TrackerCase{FilterKind::cv, 5, true}, TrackerCase{FilterKind::imm, 2, false},
                    TrackerCase{FilterKind::imm, 5, false}, TrackerCase{FilterKind::imm, 5, true},
                    TrackerCase{FilterKind::cv_naive, 2, false},
                    TrackerCase{FilterKind::cv_naive, 5, true}),
    [](const auto& info) {
      std::string name = to_string(info.param.filter);
      std::replace(name.begin(), name.end(), '-', '_');  // a test name has no '-'
      return name + "_N" + std::to_string(info.param.scans_per_frame) +
             (info.param.sliding ? "_sliding" : "_tumbling");
    });

TEST(Tracker, FramesAreStampedAtTheWindowsEnd) {
  const Scenario s;
  TrackerConfig config;
  config.integration.scans_per_frame = 5;
  const auto frames = track(s.scans, s.start, config);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const ScanView& last = s.scans[k * 5 + 4];
    ASSERT_FALSE(last.empty());
    const auto newest = *std::max_element(last.offset_ns.begin(), last.offset_ns.end());
    EXPECT_DOUBLE_EQ(frames[k].stamp_s, static_cast<double>(last.start_ns + newest) * 1e-9);
  }
}

TEST(Tracker, MissesPredictAndAreCounted) {
  Scenario s;
  // Remove every target point from 1.0 s to 1.1 s (CV's velocity, a difference of two noisy
  // centroids, does not carry much further than that).
  for (std::size_t k = 100; k < 110; ++k) {
    ScanBuffer kept;
    kept.start_ns = s.buffers[k].start_ns;
    for (std::size_t i = 0; i < s.buffers[k].size(); ++i) {
      const PointRecord p = s.buffers[k].view().point(i);
      if ((Eigen::Vector3d(p.x, p.y, p.z) - s.target.centre(1.0 + s.target.start_s())).norm() > 3)
        kept.push_back(p);
    }
    s.buffers[k] = kept;
  }
  s.scans = test::views(s.buffers);
  for (const FilterKind filter :
       {FilterKind::kf, FilterKind::ekf, FilterKind::cv, FilterKind::cv_naive}) {
    TrackerConfig config;
    config.filter = filter;
    const auto frames = track(s.scans, s.start, config);
    std::size_t misses = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
      const FrameResult& f = frames[k];
      const bool in_gap = k >= 50 && k < 55;
      EXPECT_EQ(f.detected, !in_gap) << to_string(filter) << " frame " << k;
      if (!f.detected) {
        ++misses;
        EXPECT_EQ(f.points, 0u);
        if (filter == FilterKind::cv) {
          EXPECT_EQ(f.estimate, frames[49].estimate);  // the last detection is held
        } else {
          EXPECT_EQ(f.estimate, f.search_centre);  // the prediction (or extrapolation) stands
        }
      }
    }
    EXPECT_EQ(misses, 5u);
    // Coasting over the gap and picked up again afterwards.
    const auto [mean, max] = errors({frames.begin() + 56, frames.end()}, s.target);
    EXPECT_LT(max, 0.45) << to_string(filter);
    EXPECT_LT(mean, 0.2) << to_string(filter);
  }
}

TEST(Tracker, GroupEqualsSeparateRuns) {
  const Scenario s;
  for (const bool sliding : {false, true}) {
    std::vector<TrackerConfig> configs(5);
    for (TrackerConfig& c : configs) c.integration = {3, sliding};
    configs[1].filter = FilterKind::ekf;
    configs[1].radius_m = 0.4;
    configs[2].filter = FilterKind::cv;
    configs[2].radius_m = 0.7;
    configs[3].miss = MissPolicy::hold;
    configs[4].filter_params.get<KfParams>().sigma_a = 0.5;
    const auto group = track_group(s.scans, s.start, configs);
    ASSERT_EQ(group.size(), configs.size());
    for (std::size_t i = 0; i < configs.size(); ++i) {
      const auto alone = track(s.scans, s.start, configs[i]);
      ASSERT_EQ(group[i].size(), alone.size());
      for (std::size_t k = 0; k < alone.size(); ++k) {
        EXPECT_EQ(group[i][k].stamp_s, alone[k].stamp_s);
        EXPECT_EQ(group[i][k].estimate, alone[k].estimate);
        EXPECT_EQ(group[i][k].search_centre, alone[k].search_centre);
        EXPECT_EQ(group[i][k].detected, alone[k].detected);
        EXPECT_EQ(group[i][k].points, alone[k].points);
      }
    }
    // The configurations really differ (the comparison above is not vacuous).
    EXPECT_NE(group[0].back().estimate, group[1].back().estimate);
    // One shared window: the same integration time for every configuration.
    EXPECT_EQ(group[0][7].integrate_s, group[2][7].integrate_s);
  }
}

TEST(Tracker, GroupRejectsConfigurationsThatCannotShareAWindow) {
  const Scenario s;
  std::vector<TrackerConfig> configs(2);
  configs[1].integration.scans_per_frame = 5;
  EXPECT_THROW(track_group(s.scans, s.start, configs), UsageError);
  configs[1] = {};
  configs[1].integration.sliding = true;
  EXPECT_THROW(track_group(s.scans, s.start, configs), UsageError);
  configs[1] = {};
  json_io::read(nlohmann::json{{"kdtree_leaf_size", 4}}, "test", configs[1].search);
  EXPECT_THROW(track_group(s.scans, s.start, configs), UsageError);
  EXPECT_TRUE(track_group(s.scans, s.start, {}).empty());
}

TEST(Tracker, RecordsTheTimeOfEachPart) {
  const Scenario s;
  const auto frames = track(s.scans, s.start, TrackerConfig{});
  double search = 0, filter = 0;
  for (const FrameResult& f : frames) {
    EXPECT_GE(f.integrate_s, 0.0);
    search += f.search_s;
    filter += f.filter_s;
  }
  EXPECT_GT(search, 0.0);
  EXPECT_GT(filter, 0.0);
}

TEST(Tracker, BadInputIsRejected) {
  const Scenario s;
  TrackerConfig config;
  config.integration.scans_per_frame = 0;
  EXPECT_THROW(track(s.scans, s.start, config), UsageError);
  config = {};
  config.backend = "no-such-backend";
  EXPECT_THROW(track(s.scans, s.start, config), UsageError);
  config = {};
  config.radius_m = -1;
  EXPECT_THROW(track(s.scans, s.start, config), UsageError);
  EXPECT_THROW(track({}, s.start, TrackerConfig{}), std::invalid_argument);
}

TEST(Tracker, FewerScansThanNGiveNoFrames) {
  const Scenario s;
  TrackerConfig config;
  config.integration.scans_per_frame = 50;
  EXPECT_TRUE(track(std::span(s.scans).first(49), s.start, config).empty());
  config.integration.sliding = true;
  EXPECT_EQ(track(std::span(s.scans).first(50), s.start, config).size(), 1u);
}

TEST(WindowStream, StampsIncreaseStrictlyEvenOverEmptyScans) {
  std::vector<ScanBuffer> buffers(6);
  for (std::size_t k = 0; k < buffers.size(); ++k) buffers[k].start_ns = 1000 * static_cast<int>(k);
  buffers[0].push_back({1, 0, 0, 0, 0, 0, 5000});  // an offset past the next scans' starts
  const auto scans = test::views(buffers);
  const WindowStream tumbling(scans, {2, false});
  ASSERT_EQ(tumbling.frame_count(), 3u);
  EXPECT_EQ(tumbling.stamp_ns(0), 5000);
  EXPECT_EQ(tumbling.stamp_ns(1), 5001);
  EXPECT_EQ(tumbling.stamp_ns(2), 5002);
  const WindowStream sliding(scans, {2, true});
  ASSERT_EQ(sliding.frame_count(), 5u);
  EXPECT_EQ(sliding.first_scan(3), 3u);
  EXPECT_EQ(sliding.stamp_ns(4), 5004);
}

// A no-return shot, (0, 0, 0), before every third point of every scan and one as each scan's
// last shot.
std::vector<ScanBuffer> with_no_returns(const std::vector<ScanBuffer>& scans) {
  std::vector<ScanBuffer> out;
  for (const ScanBuffer& scan : scans) {
    ScanBuffer& b = out.emplace_back();
    b.start_ns = scan.start_ns;
    for (std::size_t i = 0; i < scan.size(); ++i) {
      if (i % 3 == 1) b.push_back({0, 0, 0, 0, 0, static_cast<std::uint8_t>(i % 6), 1});
      b.push_back(scan.view().point(i));
    }
    b.push_back({0, 0, 0, 0, 0, 0, 9'999'999});
  }
  return out;
}

// Cleaning changes nothing but the work: the track over the returns equals the track over the
// full scans (whose no-returns every backend would index, and never find) in every stamp,
// estimate and point count.
TEST(Tracker, NoReturnShotsDoNotChangeTheTrack) {
  const Scenario s;
  const std::vector<ScanBuffer> flagged = with_no_returns(s.buffers);
  const std::vector<ScanView> raw = test::views(flagged);
  const ReturnScans returns(raw);
  ASSERT_GT(returns.dropped(), 0u);
  for (const bool sliding : {false, true}) {
    TrackerConfig config;
    config.integration = {5, sliding};
    const auto full = track(raw, s.start, config);
    const auto cleaned = track(returns.scans(), s.start, config);
    const auto plain = track(s.scans, s.start, config);  // the scans without those shots at all
    ASSERT_EQ(full.size(), cleaned.size());
    for (std::size_t k = 0; k < full.size(); ++k) {
      EXPECT_EQ(cleaned[k].stamp_s, full[k].stamp_s);
      EXPECT_GT(cleaned[k].stamp_s, plain[k].stamp_s);  // the last shots were no-returns
      EXPECT_EQ(cleaned[k].estimate, full[k].estimate) << "frame " << k;
      EXPECT_EQ(cleaned[k].points, full[k].points);
      EXPECT_GT(cleaned[k].points, 0u);
    }
  }
}

}  // namespace
}  // namespace uavtrack
