// Frames out of order and frames that overlap in time: the importers' reorder window and the
// re-cutting of frames into fixed-period scans.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "import_test_support.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/importers.hpp"
#include "uavtrack/io/recut.hpp"

namespace uavtrack {
namespace {
namespace fs = std::filesystem;
using namespace testing_support;
using ::testing::HasSubstr;

constexpr std::int64_t kMs = 1'000'000;

// A frame of one point per offset (milliseconds after the start); x tells the points apart.
ScanBuffer frame_at(std::int64_t start_ns, const std::vector<int>& offsets_ms = {0},
                    float x = 1.0f) {
  ScanBuffer f;
  f.start_ns = start_ns;
  for (const int ms : offsets_ms)
    f.push_back({x + 0.001f * static_cast<float>(ms), 2, 3, 50, 0, 0,
                 static_cast<std::uint32_t>(ms * kMs)});
  return f;
}

// Frames 1..late at 10 ms spacing, then frame 0: `late` frames overtook it.
std::string import_with_frame_zero_after(std::size_t late) {
  const fs::path source = fresh_dir("source.bag");
  std::ofstream(source) << "frames";  // the recording's provenance hashes its source
  RecordingImport import(fresh_dir("reorder-rec"), source, ImportSettings{});
  try {
    for (std::size_t k = 1; k <= late; ++k)
      import.add_frame(frame_at(static_cast<std::int64_t>(k) * 10 * kMs), 0,
                       "frame " + std::to_string(k));
    import.add_frame(frame_at(0), 0, "frame 0");
    const ImportSummary summary = import.finish({});
    return "imported " + std::to_string(summary.scan_count) + " scans";
  } catch (const InputError& e) {
    return e.what();
  }
}

TEST(ImportOrder, AFrameMayComeAfterAsManyLaterOnesAsTheReorderWindowHolds) {
  EXPECT_EQ(import_with_frame_zero_after(64), "imported 65 scans");
  EXPECT_THAT(import_with_frame_zero_after(65),
              HasSubstr("source.bag: frame 0: starts before frame 1 (beyond the reorder window "
                        "of 64 frames)"));
}

TEST(ScanCutter, OverlappingFramesAreCutByPointTime) {
  // 10 ms scans from frames that overlap: frame A (0 ms) has points up to 25 ms, frame B
  // (10 ms) points at 10, 13 and 22 ms. Each scan holds the points of its 10 ms, from both
  // frames, in time order, with offsets from the scan's own start.
  std::vector<ScanBuffer> scans;
  ScanCutter cutter(10 * kMs, [&](const ScanBuffer& s) { scans.push_back(s); });
  cutter.push(frame_at(0, {0, 5, 15, 25}, 1.0f));
  cutter.push(frame_at(10 * kMs, {0, 3, 12}, 2.0f));
  cutter.finish();
  ASSERT_EQ(scans.size(), 3u);
  const std::vector<std::vector<std::pair<float, int>>> expected = {
      {{1.000f, 0}, {1.005f, 5}},                 // [0, 10): A's first two
      {{2.000f, 0}, {2.003f, 3}, {1.015f, 5}},    // [10, 20): B's two, then A's at 15 ms
      {{2.012f, 2}, {1.025f, 5}}};                // [20, 30): B's at 22 ms, A's at 25 ms
  for (std::size_t k = 0; k < scans.size(); ++k) {
    SCOPED_TRACE(k);
    EXPECT_EQ(scans[k].start_ns, static_cast<std::int64_t>(k) * 10 * kMs);
    ASSERT_EQ(scans[k].size(), expected[k].size());
    for (std::size_t i = 0; i < scans[k].size(); ++i) {
      EXPECT_FLOAT_EQ(scans[k].x[i], expected[k][i].first) << i;
      EXPECT_EQ(scans[k].offset_ns[i], static_cast<std::uint32_t>(expected[k][i].second * kMs))
          << i;
    }
  }
}

TEST(ScanCutter, AFrameStartingBeforeThePreviousIsAnError) {
  ScanCutter cutter(10 * kMs, [](const ScanBuffer&) {});
  cutter.push(frame_at(20 * kMs));
  EXPECT_THROW(cutter.push(frame_at(10 * kMs)), std::invalid_argument);
}

}  // namespace
}  // namespace uavtrack
