// docs/tracking.md: "the hot loop allocates nothing per frame". Counted with the replaced global
// operator new (allocation_counter.cpp): tracking twice as many frames must not allocate more than
// tracking half of them (set-up and the warm-up of the first frames allocate the same in both).
#include <gtest/gtest.h>
#include <unistd.h>

#include "engine/allocation_counter.hpp"
#include "engine/synthetic_recording.hpp"
#include "uavtrack/engine/run_record.hpp"
#include "uavtrack/track/tracker.hpp"

namespace uavtrack::engine {
namespace {
namespace fs = std::filesystem;

std::size_t allocations_of(std::span<const ScanView> scans, std::size_t count,
                           const TrackStart& start, const TrackerConfig& config) {
  const std::span<const ScanView> some = scans.first(count);
  testing_support::count_allocations(true);
  const auto frames = track(some, start, config);
  testing_support::count_allocations(false);
  EXPECT_GT(frames.size(), 10u);
  return testing_support::allocations_counted();
}

class HotLoopTest : public ::testing::TestWithParam<std::string> {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(fs::path(::testing::TempDir()) /
                        ("uavtrack_hot_loop_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    testing_support::write_synthetic_recording(*dir_, 2.0, 7);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static fs::path* dir_;
};
fs::path* HotLoopTest::dir_ = nullptr;

TEST_P(HotLoopTest, TrackingMoreFramesAllocatesNothingMore) {
  const Recording rec = Recording::open(*dir_);
  const ScratchVector<ScanView> scans = rec.scans();
  ASSERT_EQ(scans.size(), 200u);
  const TrackStart start = track_start(rec.meta());
  for (const bool sliding : {false, true}) {
    TrackerConfig config;
    config.backend = GetParam();
    config.integration = {5, sliding};
    const std::size_t half = allocations_of(scans, 100, start, config);
    const std::size_t all = allocations_of(scans, 200, start, config);
    EXPECT_EQ(all, half) << GetParam() << (sliding ? " sliding" : " tumbling") << ": " << half
                         << " allocations for 100 scans, " << all << " for 200";
  }
}

// Brute force only: it builds nothing, so what it counts is the tracking loop's own (window,
// search, filter, results). The index backends allocate in build() by design (a kd-tree, an
// octree or a voxel map per scan or per window; measured over 100 more scans, N = 5 tumbling:
// nanoflann +315, voxel-hash +275, pcl-voxelgrid +360, pcl-kdtree +8200, pcl-octree +23100,
// octomap +39900).
INSTANTIATE_TEST_SUITE_P(Backends, HotLoopTest, ::testing::Values("brute"));

}  // namespace
}  // namespace uavtrack::engine
