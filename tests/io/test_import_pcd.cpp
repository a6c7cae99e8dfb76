// PCD sequences (ASCII and binary), stamps from names or a stamps file.
#include <gtest/gtest.h>

#include <fstream>
#include <limits>

#include "import_test_support.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/importers.hpp"
#include "uavtrack/io/pcd.hpp"
#include "uavtrack/io/recording.hpp"

namespace uavtrack {
namespace {
namespace fs = std::filesystem;
using namespace testing_support;

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string header(const std::string& fields, const std::string& size, const std::string& type,
                   std::size_t n, const std::string& data) {
  std::string count;
  const auto n_fields = static_cast<std::size_t>(std::count(fields.begin(), fields.end(), ' ') + 1);
  for (std::size_t i = 0; i < n_fields; ++i) count += i ? " 1" : "1";
  return "# .PCD v0.7\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " + size + "\nTYPE " + type +
         "\nCOUNT " + count + "\nWIDTH " + std::to_string(n) +
         "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) + "\nDATA " + data +
         "\n";
}

TEST(ImportPcd, AsciiXyzIntensityWithStampsFromNames) {
  const fs::path dir = fresh_dir("pcd");
  write_text(dir / "1644735354.100000000.pcd",
             header("x y z intensity", "4 4 4 4", "F F F F", 2, "ascii") +
                 "1.5 -2.25 3 17.4\n0.1 0.2 0.3 300\n");
  write_text(dir / "1644735354.2.pcd",
             header("x y z", "4 4 4", "F F F", 3, "ascii") + "1 2 3\nnan nan nan\n4 5 6\n");
  const fs::path out = fresh_dir("rec");
  const ImportSummary s = import_pcd(dir, out, {});
  EXPECT_EQ(s.dropped_non_finite, 1u);
  const Recording rec = Recording::open(out);
  ASSERT_EQ(rec.scan_count(), 2u);
  EXPECT_EQ(rec.scan(0).start_ns, 1'644'735'354'100'000'000);
  EXPECT_EQ(rec.scan(1).start_ns, 1'644'735'354'200'000'000);
  ASSERT_EQ(rec.scan(0).size(), 2u);
  EXPECT_EQ(rec.scan(0).x[0], 1.5f);
  EXPECT_EQ(rec.scan(0).y[0], -2.25f);
  EXPECT_EQ(rec.scan(0).z[1], 0.3f);
  EXPECT_EQ(rec.scan(0).reflectivity[0], 17);
  EXPECT_EQ(rec.scan(0).reflectivity[1], 255);  // clamped
  ASSERT_EQ(rec.scan(1).size(), 2u);
  EXPECT_EQ(rec.scan(1).x[1], 4.0f);
  EXPECT_NEAR(rec.meta().scan_period_s, 0.1, 1e-12);
}

TEST(ImportPcd, BinaryWithDoublesAndStampsFile) {
  const fs::path dir = fresh_dir("pcd");
  for (int k : {2, 10}) {  // natural order: frame_2 before frame_10
    std::string text = header("x y z ring t", "8 8 8 2 4", "F F F U F", 1, "binary");
    const double xyz[3] = {k * 1.0, 0.5, -0.25};
    const std::uint16_t ring = 3;
    const float t = -0.002f;  // seconds before the stamp (Velodyne-style)
    text.append(reinterpret_cast<const char*>(xyz), 24);
    text.append(reinterpret_cast<const char*>(&ring), 2);
    text.append(reinterpret_cast<const char*>(&t), 4);
    write_text(dir / ("frame_" + std::to_string(k) + ".pcd"), text);
  }
  write_text(dir / "stamps.txt", "# seconds\n100.5\n100.6\n");
  PcdImportOptions options;
  options.stamps = dir / "stamps.txt";
  const fs::path out = fresh_dir("rec");
  import_pcd(dir, out, options);
  const Recording rec = Recording::open(out);
  ASSERT_EQ(rec.scan_count(), 2u);
  EXPECT_EQ(rec.scan(0).x[0], 2.0f);
  EXPECT_EQ(rec.scan(1).x[0], 10.0f);
  EXPECT_EQ(rec.scan(0).line[0], 3);
  const std::int64_t shift = std::llround(-0.002f * 1e9);
  EXPECT_EQ(rec.scan(0).start_ns, 100'500'000'000 + shift);
  EXPECT_EQ(rec.scan(0).offset_ns[0], 0u);
}

TEST(ImportPcd, StampsFromNames) {
  EXPECT_EQ(stamp_from_name("1644735354.901").ns, 1'644'735'354'901'000'000);
  EXPECT_EQ(stamp_from_name("scan_1644735354.000000001").ns, 1'644'735'354'000'000'001);
  EXPECT_EQ(stamp_from_name("1644735354901234567").ns, 1'644'735'354'901'234'567);
  EXPECT_EQ(stamp_from_name("12").ns, 12'000'000'000);
  EXPECT_EQ(stamp_from_name("cloud").problem, "no stamp in the name");
  EXPECT_EQ(stamp_from_name("1.2.3").ns, std::nullopt);
  EXPECT_EQ(stamp_from_name("99999999999999999999").ns, std::nullopt);
}

// 9999999999 s does not fit int64 nanoseconds: once signed overflow (UB) before any check.
TEST(ImportPcd, StampsPastInt64NanosecondsAreOutOfRange) {
  for (const char* text : {"9999999999", "9223372037", "9223372036.854775808", "123456789012345"}) {
    const ParsedStamp stamp = stamp_from_name(text);
    EXPECT_EQ(stamp.ns, std::nullopt) << text;
    EXPECT_NE(stamp.problem.find("out of range"), std::string::npos) << stamp.problem;
    EXPECT_EQ(parse_seconds_ns(text).ns, std::nullopt) << text;
  }
  EXPECT_EQ(parse_seconds_ns("9223372036.854775807").ns, std::numeric_limits<std::int64_t>::max());
  EXPECT_EQ(parse_seconds_ns("-1").problem, "expected seconds, found '-1'");
}

TEST(ImportPcd, SixteenDigitNamesAreNotTakenForNanoseconds) {
  const ParsedStamp micro = stamp_from_name("1644735354901234");
  EXPECT_EQ(micro.ns, std::nullopt);
  EXPECT_NE(micro.problem.find("16 digits"), std::string::npos) << micro.problem;
  EXPECT_NE(micro.problem.find("microseconds?"), std::string::npos) << micro.problem;
  EXPECT_EQ(stamp_from_name("164473535490123456").ns, std::nullopt);  // 18 digits
}

TEST(ImportPcd, AnOutOfRangeFileNameIsOneErrorLine) {
  const fs::path dir = fresh_dir("far_future"), out = fresh_dir("far_future_rec");
  fs::create_directories(dir);
  write_text(dir / "9999999999.pcd", header("x y z", "4 4 4", "F F F", 1, "ascii") + "1 2 3\n");
  try {
    import_pcd(dir, out, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir / "9999999999.pcd").string() +
                  ": file name: '9999999999' s is out of range (int64 nanoseconds end at "
                  "9223372036 s); no stamps file given");
  }
  write_text(dir / "stamps.txt", "9999999999\n");
  PcdImportOptions options;
  options.stamps = dir / "stamps.txt";
  EXPECT_THROW(import_pcd(dir, out, options), InputError);
  EXPECT_FALSE(fs::exists(out));
}

std::string pcd_error(const std::string& text) {
  try {
    parse_pcd(text, "bad.pcd");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// fuzz_pcd found it (b74cdad): point times at -2^62 and +2^62 overflowed int64 in the span
// check, which then let the frame through. The same input is in the fuzz corpus.
TEST(ImportPcd, PointTimesAtPlusMinusTwoToThe62AreRejectedNotOverflowed) {
  const std::string text = header("x y z t", "4 4 4 8", "F F F I", 2, "ascii") +
                           "1 2 3 -4611686018427387904\n4 5 6 4611686018427387904\n";
  EXPECT_EQ(pcd_error(text), "bad.pcd: data: point times span more than 4.29 s within one frame");
}

TEST(ImportPcd, MalformedFilesNameTheLineOrByte) {
  EXPECT_EQ(pcd_error(header("x y z", "4 4 4", "F F F", 1, "ascii") + "1 2\n"),
            "bad.pcd: line 12: expected 3 values, found 2");
  EXPECT_EQ(pcd_error(header("x y z", "4 4 4", "F F F", 1, "ascii") + "1 2 zz\n"),
            "bad.pcd: line 12: bad value 'zz' for field z");
  EXPECT_EQ(pcd_error(header("x y", "4 4", "F F", 1, "ascii") + "1 2\n"),
            "bad.pcd: header: points need fields x, y and z");
  // A lying POINTS count: checked against the bytes present, nothing allocated for it.
  EXPECT_NE(pcd_error(header("x y z", "4 4 4", "F F F", 4000000000u, "binary") + "abcdefghijkl")
                .find("do not fit"),
            std::string::npos);
  EXPECT_NE(
      pcd_error(header("x y z", "4 4 4", "F F F", 3, "ascii") + "1 2 3\n").find("the file has 1"),
      std::string::npos);
  EXPECT_NE(
      pcd_error(header("x y z", "4 4 4", "F F F", 1, "binary_compressed")).find("not supported"),
      std::string::npos);
  EXPECT_EQ(pcd_error("VERSION 0.7\n"), "bad.pcd: line 2: header without DATA");
  EXPECT_NE(pcd_error(header("x y z", "4 4 4", "F F F", 1, "ascii") + "1e9 0 0\n")
                .find("coordinate beyond"),
            std::string::npos);
}

TEST(ImportPcd, WidthTimesHeightMustNotWrapAndMustBePoints) {
  // Issue 25 #8: 2^64-1 x 2^64-1 wrapped to 1 point, and POINTS disagreeing with it passed.
  const std::string huge = std::to_string(std::numeric_limits<std::uint64_t>::max());
  const std::string fields = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n";
  EXPECT_EQ(pcd_error(fields + "WIDTH " + huge + "\nHEIGHT " + huge + "\nPOINTS 1\nDATA ascii\n" +
                      "1 2 3\n"),
            "bad.pcd: line 8: WIDTH " + huge + " x HEIGHT " + huge + " overflows 64 bits");
  EXPECT_EQ(pcd_error(fields + "WIDTH 2\nHEIGHT 3\nPOINTS 5\nDATA ascii\n"),
            "bad.pcd: line 7: POINTS 5 disagrees with WIDTH x HEIGHT = 2 x 3 = 6");
  EXPECT_EQ(pcd_error(fields + "POINTS 1\nDATA ascii\n1 2 3\n"),
            "bad.pcd: line 5: POINTS 1 disagrees with WIDTH x HEIGHT = 0 x 1 = 0");
}

TEST(ImportPcd, NoStampsIsAClearError) {
  const fs::path dir = fresh_dir("pcd");
  write_text(dir / "cloud.pcd", header("x y z", "4 4 4", "F F F", 1, "ascii") + "1 2 3\n");
  try {
    import_pcd(dir, fresh_dir("rec"), {});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no stamps file"), std::string::npos);
  }
}

}  // namespace
}  // namespace uavtrack
