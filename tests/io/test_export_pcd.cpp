// export pcd -> import pcd gives the recording back bit for bit; windows integrate N scans.
#include <gtest/gtest.h>

#include <sstream>

#include "import_test_support.hpp"
#include "uavtrack/io/export.hpp"
#include "uavtrack/io/importers.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {
namespace fs = std::filesystem;
using namespace testing_support;

fs::path write_pcd_recording(std::size_t scans) {
  const fs::path dir = fresh_dir("source");
  RecordingMeta meta;
  meta.scan_period_s = 0.01;
  meta.sensor_to_world(0, 3) = 10.0;
  RecordingWriter writer(dir, meta);
  for (std::size_t k = 0; k < scans; ++k)
    writer.write_scan(timed_frame(1'000'000'000 + static_cast<std::int64_t>(k) * 10'000'000, 50,
                                  9'000'000, static_cast<unsigned>(k))
                          .view());
  writer.finish();
  return dir;
}

class ExportEncoding : public ::testing::TestWithParam<PcdEncoding> {};

TEST_P(ExportEncoding, ScansRoundTripThroughImportPcd) {
  const Recording rec = Recording::open(write_pcd_recording(5));
  const fs::path pcd = fresh_dir("pcd");
  PcdExportOptions options;
  options.encoding = GetParam();
  EXPECT_EQ(export_pcd(rec, pcd, options), 5u);
  const fs::path back = fresh_dir("back");
  import_pcd(pcd, back, {});
  const Recording again = Recording::open(back);
  ASSERT_EQ(again.scan_count(), 5u);
  for (std::size_t k = 0; k < 5; ++k) expect_same_scan(again.scan(k), rec.scan(k), "scan");
  EXPECT_NEAR(again.meta().scan_period_s, 0.01, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Pcd, ExportEncoding,
                         ::testing::Values(PcdEncoding::ascii, PcdEncoding::binary),
                         [](const auto& info) {
                           return info.param == PcdEncoding::ascii ? "ascii" : "binary";
                         });

TEST(ExportPcd, WindowsIntegrateConsecutiveScansInTheWorldFrame) {
  const Recording rec = Recording::open(write_pcd_recording(5));
  const fs::path pcd = fresh_dir("pcd");
  EXPECT_EQ(export_pcd(rec, pcd, {2, PcdEncoding::binary, true}), 2u);  // the 5th scan is left over
  const fs::path first = pcd / "1.000000000.pcd";  // scan 0 starts at 1 s
  std::ifstream in(first, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  const PcdCloud cloud = parse_pcd(text, first);
  ASSERT_EQ(cloud.scan.size(), 100u);
  EXPECT_EQ(cloud.scan.x[0], rec.scan(0).x[0] + 10.0f);
  EXPECT_EQ(cloud.scan.x[50], rec.scan(1).x[0] + 10.0f);
  EXPECT_EQ(cloud.scan.offset_ns[50], rec.scan(1).offset_ns[0] + 10'000'000u);
}

TEST(ExportPcd, WritesPclReadableHeader) {
  ScanBuffer scan = timed_frame(0, 2, 100, 1);
  std::ostringstream out;
  write_pcd(out, scan.view(), PcdEncoding::ascii);
  EXPECT_EQ(out.str().substr(0, out.str().find("DATA")),
            "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n"
            "FIELDS x y z intensity t tag line\nSIZE 4 4 4 4 4 1 1\nTYPE F F F F U U U\n"
            "COUNT 1 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\n");
}

TEST(ExportTum, CliWritesTheGroundTruth) {
  const fs::path dir = fresh_dir("source");
  RecordingMeta meta;
  RecordingWriter writer(dir, meta);
  writer.write_scan(timed_frame(1'000'000'000, 10, 1000, 1).view());
  Trajectory gt;
  gt.push_back(1.0, {1, 2, 3});
  gt.push_back(1.5, {1.25, 2, 3});
  writer.set_ground_truth(gt);
  writer.finish();
  const fs::path tum = fresh_dir("out") / "gt.tum";
  std::string log;
  ASSERT_EQ(run_cli("export tum " + dir.string() + " -o " + tum.string(), &log), 0) << log;
  const Trajectory back = read_tum(tum);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back.positions[1], gt.positions[1]);
}

}  // namespace
}  // namespace uavtrack
