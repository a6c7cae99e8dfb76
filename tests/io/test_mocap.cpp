// The motion-capture CSV importer: synthetic cases inline, the 17 real files when present.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "uavtrack/core/error.hpp"
#include "uavtrack/io/mocap.hpp"

namespace uavtrack {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

constexpr const char* kHeader =
    "rosbagTimestamp,header,seq,stamp,secs,nsecs,frame_id,pose,position,x,y,z\n";

fs::path write_csv(const std::string& name, const std::string& text) {
  const fs::path path = fs::path(::testing::TempDir()) / ("uavtrack_mocap_" + name + ".csv");
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

std::string row(long secs, long nsecs, double x, double y = 0.0, double z = 1.0) {
  return "1," + std::string(",") + "7,," + std::to_string(secs) + "," + std::to_string(nsecs) +
         ",\"\"\"world\"\"\",,," + std::to_string(x) + "," + std::to_string(y) + "," +
         std::to_string(z) + "\n";
}

/// 100 Hz samples along x at 1 m/s starting at 1690461928.0 s.
std::string steady(int from, int to) {
  std::string text;
  for (int i = from; i < to; ++i)
    text += row(1690461928 + i / 100, (i % 100) * 10'000'000, 0.01 * i);
  return text;
}

std::string import_error(const std::string& name, const std::string& text) {
  const fs::path path = write_csv(name, text);
  try {
    read_mocap_csv(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e.what();
  }
  ADD_FAILURE() << "accepted " << name;
  return {};
}

TEST(Mocap, ReadsTimeFromSecsAndNsecsAndPositionOnly) {
  MocapReport report;
  const Trajectory t = read_mocap_csv(write_csv("steady", kHeader + steady(0, 50)), {}, &report);
  ASSERT_EQ(t.size(), 50u);
  EXPECT_DOUBLE_EQ(t.stamps[0], 1690461928.0);
  EXPECT_NEAR(t.stamps[49] - t.stamps[0], 0.49, 1e-6);
  EXPECT_NEAR(t.positions[10].x(), 0.1, 1e-12);
  EXPECT_EQ(t.positions[10].z(), 1.0);
  EXPECT_EQ(t.orientations[10].coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(report.rows, 50u);
  EXPECT_EQ(report.kept, 50u);
  EXPECT_EQ(report.gaps, 0u);
  EXPECT_EQ(report.summary(),
            "50 rows, 50 poses kept; dropped 0 near-duplicates and 0 glitches; 0 gaps (longest "
            "0.000 s)");
}

TEST(Mocap, FindsColumnsByName) {
  const std::string text = "z,y,x,nsecs,secs\n1,2,3,500000000,100\n1,2,4,510000000,100\n";
  const Trajectory t = read_mocap_csv(write_csv("reordered", text));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t.positions[1], Eigen::Vector3d(4, 2, 1));
  EXPECT_DOUBLE_EQ(t.stamps[0], 100.5);
}

TEST(Mocap, DropsNearDuplicates) {
  // Row 2 is 0.5 ms after row 1 (dropped), row 4 is 0.9 ms after row 3's kept sample.
  const std::string text = kHeader + row(100, 0, 0.0) + row(100, 500'000, 0.0) +
                           row(100, 10'000'000, 0.01) + row(100, 10'900'000, 0.01) +
                           row(100, 20'000'000, 0.02);
  MocapReport report;
  const Trajectory t = read_mocap_csv(write_csv("dups", text), {}, &report);
  EXPECT_EQ(report.near_duplicates, 2u);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_DOUBLE_EQ(t.stamps[1], 100.01);
}

TEST(Mocap, RemovesSingleSampleGlitches) {
  std::string text = kHeader + steady(0, 20);
  text += row(1690461928, 200'000'000, 5.0);  // 5 m away for one sample: 480 m/s out and back
  text += steady(21, 40);
  MocapReport report;
  const Trajectory t = read_mocap_csv(write_csv("glitch", text), {}, &report);
  EXPECT_EQ(report.glitches, 1u);
  EXPECT_EQ(t.size(), 39u);
  for (const auto& p : t.positions) EXPECT_LT(p.x(), 0.5);
  // A real step (no return) is kept.
  const std::string step = kHeader + steady(0, 20) + row(1690461928, 200'000'000, 5.0) +
                           row(1690461928, 210'000'000, 5.01);
  const Trajectory kept = read_mocap_csv(write_csv("step", step), {}, &report);
  EXPECT_EQ(report.glitches, 0u);
  EXPECT_EQ(kept.size(), 22u);
}

TEST(Mocap, ReportsGapsWithoutFillingThem) {
  const std::string text = kHeader + steady(0, 10) + steady(85, 95) + steady(300, 310);
  MocapReport report;
  const Trajectory t = read_mocap_csv(write_csv("gaps", text), {}, &report);
  EXPECT_EQ(t.size(), 30u);
  EXPECT_EQ(report.gaps, 2u);
  EXPECT_NEAR(report.longest_gap_s, 2.06, 1e-9);
  EXPECT_THAT(report.summary(), HasSubstr("2 gaps (longest 2.060 s)"));
}

TEST(Mocap, MissingColumn) {
  const std::string message = import_error("nocol", "rosbagTimestamp,secs,x,y,z\n1,100,0,0,0\n");
  EXPECT_THAT(message, HasSubstr(": line 1: missing column 'nsecs'"));
  EXPECT_THAT(import_error("noz", "secs,nsecs,x,y\n"), HasSubstr(": line 1: missing column 'z'"));
}

TEST(Mocap, TimeGoingBack) {
  const std::string text = kHeader + row(100, 20'000'000, 0) + row(100, 10'000'000, 0);
  EXPECT_THAT(import_error("back", text), HasSubstr(": line 3: time goes back"));
}

TEST(Mocap, MalformedRows) {
  EXPECT_THAT(import_error("empty", ""), HasSubstr(": line 1: empty file"));
  EXPECT_THAT(import_error("header_only", kHeader), HasSubstr(": line 2: no data rows"));
  EXPECT_THAT(import_error("short", kHeader + std::string("1,,2,,100,0,w,,,1,2\n")),
              HasSubstr(": line 2: expected 12 fields as in the header, found 11"));
  EXPECT_THAT(import_error("nan", kHeader + std::string("1,,2,,100,0,w,,,1,nan,3\n")),
              HasSubstr(": line 2: column 'y' is not finite"));
  EXPECT_THAT(import_error("text", kHeader + std::string("1,,2,,100,zero,w,,,1,2,3\n")),
              HasSubstr(": line 2: column 'nsecs': not a number: 'zero'"));
  EXPECT_THAT(import_error("nsecs", kHeader + std::string("1,,2,,100,1000000000,w,,,1,2,3\n")),
              HasSubstr(": line 2: nsecs 1000000000 not in 0..999999999"));
}

TEST(Mocap, ReadsAllRealSequences) {
  const fs::path dir = fs::path(UAVTRACK_SOURCE_DIR) / "datasets" / "mocap";
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() != ".csv") continue;
    ++files;
    MocapReport report;
    const Trajectory t = read_mocap_csv(entry.path(), {}, &report);
    SCOPED_TRACE(entry.path().filename().string() + ": " + report.summary());
    EXPECT_GT(t.size(), 500u);
    EXPECT_EQ(report.kept, t.size());
    EXPECT_EQ(report.rows, report.kept + report.near_duplicates + report.glitches);
    EXPECT_LT(report.glitches, report.rows / 100) << "glitch removal must stay exceptional";
    EXPECT_GT(t.stamps.front(), 1.6e9);
    for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GT(t.stamps[i], t.stamps[i - 1]);
  }
  EXPECT_EQ(files, 17);
}

}  // namespace
}  // namespace uavtrack
