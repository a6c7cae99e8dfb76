#pragma once
// Frames with known content for the importer tests, and bit-exact scan comparison.
#include <unistd.h>

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "test_recording_support.hpp"
#include "uavtrack/io/scan.hpp"

namespace uavtrack::testing_support {

/// `points` points over [start, start + span), offsets increasing, every column varied.
/// Coordinates are float values of whole millimetres when `millimetres` (what LVX can hold).
inline ScanBuffer timed_frame(std::int64_t start_ns, std::size_t points, std::uint32_t span_ns,
                              unsigned seed, bool millimetres = false) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> mm(-200000, 200000);
  std::uniform_real_distribution<float> m(-200.0f, 200.0f);
  ScanBuffer scan;
  scan.start_ns = start_ns;
  for (std::size_t i = 0; i < points; ++i) {
    PointRecord p;
    if (millimetres) {
      p.x = static_cast<float>(mm(rng) / 1000.0);
      p.y = static_cast<float>(mm(rng) / 1000.0);
      p.z = static_cast<float>(mm(rng) / 1000.0);
    } else {
      p.x = m(rng), p.y = m(rng), p.z = m(rng);
    }
    p.reflectivity = static_cast<std::uint8_t>(rng());
    p.tag = static_cast<std::uint8_t>(rng());
    p.line = static_cast<std::uint8_t>(i % 6);
    p.offset_ns = static_cast<std::uint32_t>(static_cast<std::uint64_t>(span_ns) * i / points);
    scan.push_back(p);
  }
  return scan;
}

/// Column by column, floats by their bits.
inline void expect_same_scan(const ScanView& got, const ScanView& want, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(got.start_ns, want.start_ns);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    const PointRecord g = got.point(i), w = want.point(i);
    ASSERT_EQ(std::bit_cast<std::uint32_t>(g.x), std::bit_cast<std::uint32_t>(w.x))
        << "point " << i;
    ASSERT_EQ(std::bit_cast<std::uint32_t>(g.y), std::bit_cast<std::uint32_t>(w.y))
        << "point " << i;
    ASSERT_EQ(std::bit_cast<std::uint32_t>(g.z), std::bit_cast<std::uint32_t>(w.z))
        << "point " << i;
    ASSERT_EQ(g.reflectivity, w.reflectivity) << "point " << i;
    ASSERT_EQ(g.tag, w.tag) << "point " << i;
    ASSERT_EQ(g.line, w.line) << "point " << i;
    ASSERT_EQ(g.offset_ns, w.offset_ns) << "point " << i;
  }
}

inline void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

/// Runs the CLI; returns the exit code and fills `output` with stdout + stderr.
inline int run_cli(const std::string& args, std::string* output) {
  const std::string log =
      (std::filesystem::path(::testing::TempDir()) /
       ("uavtrack_cli_log-" + std::to_string(::getpid()) + ".txt"))
          .string();  // per process: ctest runs tests in parallel
  const int status =
      std::system((std::string(UAVTRACK_CLI_PATH) + " " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  output->assign(std::istreambuf_iterator<char>(in), {});
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace uavtrack::testing_support

namespace uavtrack::testing_support {

struct TimedPoint {
  std::int64_t t_ns;
  PointRecord p;
};

/// What re-cutting must give: non-empty bins of `period` from `origin`, points in time order.
inline std::vector<ScanBuffer> cut_expected(std::vector<TimedPoint> points, std::int64_t origin,
                                            std::int64_t period) {
  std::stable_sort(points.begin(), points.end(),
                   [](const TimedPoint& a, const TimedPoint& b) { return a.t_ns < b.t_ns; });
  std::vector<ScanBuffer> scans;
  std::int64_t current = -1;
  for (TimedPoint tp : points) {
    const std::int64_t bin = (tp.t_ns - origin) / period;
    if (bin != current) {
      scans.emplace_back();
      scans.back().start_ns = origin + bin * period;
      current = bin;
    }
    tp.p.offset_ns = static_cast<std::uint32_t>(tp.t_ns - scans.back().start_ns);
    scans.back().push_back(tp.p);
  }
  return scans;
}

}  // namespace uavtrack::testing_support
