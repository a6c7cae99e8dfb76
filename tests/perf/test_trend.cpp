// The trend PNG: one panel per series, flagged runs marked.
#include <gtest/gtest.h>

#include <filesystem>

#include "uavtrack/perf/trend.hpp"
#include "uavtrack/plot/png.hpp"

namespace uavtrack::perf {
namespace {

Record run(std::uint64_t instructions) {
  Record r;
  r.commit = "0123456789abcdef";
  r.date = "2026-12-13T16:00:00Z";
  r.reference = kReferenceKernel;
  r.times[kReferenceKernel] = time_stat({500, 505, 495});
  r.times["Search/brute/tumbling/N:10/Q:10"] = time_stat({1e6, 1.01e6, 0.99e6});
  r.instructions["Replay/brute"] = instructions;
  return r;
}

/// Pixels close to the flag colour (vermillion, BGR 0 94 213).
int flag_pixels(const cv::Mat& img) {
  int n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      n += (std::abs(p[0] - 0) < 40 && std::abs(p[1] - 94) < 40 && std::abs(p[2] - 213) < 40);
    }
  return n;
}

TEST(PerfPlot, OnePanelPerSeriesAndFlagsMarked) {
  const auto dir = std::filesystem::path(::testing::TempDir());
  const auto steady = dir / "perf-trend-steady.png", flagged = dir / "perf-trend-flagged.png";
  write_trend_png(steady, {run(1'000'000), run(1'000'000), run(1'000'000)});
  write_trend_png(flagged, {run(1'000'000), run(1'100'000), run(1'100'000)});
  const cv::Mat a = plot::read_png(steady), b = plot::read_png(flagged);
  ASSERT_FALSE(a.empty());
  ASSERT_FALSE(b.empty());
  const TrendOptions o;
  EXPECT_EQ(a.cols, o.columns * o.panel_width);  // 3 panels: reference, search, replay
  EXPECT_EQ(a.rows, 72 + o.panel_height);
  EXPECT_GT(flag_pixels(b), flag_pixels(a) + 20);  // the +10 % run carries a cross
  std::filesystem::remove(steady);
  std::filesystem::remove(flagged);
}

TEST(PerfPlot, EmptyHistoryStillWritesAnImage) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "perf-trend-empty.png";
  write_trend_png(path, {});
  EXPECT_FALSE(plot::read_png(path).empty());
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace uavtrack::perf
