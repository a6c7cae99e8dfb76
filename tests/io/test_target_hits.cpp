// target_hits.csv: the format, its checks (one-line errors naming file and line), and the
// recording that carries it or not.
#include <gtest/gtest.h>

#include "test_recording_support.hpp"
#include "uavtrack/io/target_hits.hpp"

namespace uavtrack {
namespace {

using namespace testing_support;

constexpr std::uint32_t kMaxOffset = 40'000'000;  // four 10 ms periods
const std::vector<std::uint32_t> kScanPoints = {5, 0, 7, 2};

std::string hits_parse_error(const std::string& body) {
  try {
    parse_target_hits("scan,points,first_offset_ns,last_offset_ns\n" + body, "rec/target_hits.csv",
                      kScanPoints, kMaxOffset);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for: " << body;
  return {};
}

TEST(TargetHits, RoundTrip) {
  const std::vector<TargetHitScan> rows = {{0, 1, 500, 500}, {2, 7, 0, 9'999'583}, {3, 2, 10, 20}};
  const std::string text = format_target_hits(rows);
  EXPECT_EQ(text,
            "scan,points,first_offset_ns,last_offset_ns\n0,1,500,500\n2,7,0,9999583\n3,2,10,20\n");
  EXPECT_EQ(parse_target_hits(text, "x.csv", kScanPoints, kMaxOffset), rows);
  // No hits at all is a header alone; a CRLF file reads the same.
  EXPECT_TRUE(parse_target_hits(format_target_hits({}), "x.csv", kScanPoints, kMaxOffset).empty());
  EXPECT_EQ(parse_target_hits("scan,points,first_offset_ns,last_offset_ns\r\n0,1,500,500\r\n",
                              "x.csv", kScanPoints, kMaxOffset),
            std::vector<TargetHitScan>{rows[0]});
}

TEST(TargetHits, EveryRuleIsAOneLineErrorAtItsLine) {
  EXPECT_EQ(hits_parse_error("0,1,5"),
            "rec/target_hits.csv: line 2: expected 4 comma-separated fields "
            "(scan,points,first_offset_ns,last_offset_ns), found 3");
  EXPECT_EQ(hits_parse_error("0,1,5,5,1"),
            "rec/target_hits.csv: line 2: expected 4 comma-separated fields "
            "(scan,points,first_offset_ns,last_offset_ns), found 5");
  EXPECT_EQ(hits_parse_error("0,x,5,5"),
            "rec/target_hits.csv: line 2: points 'x' is not an unsigned integer in range");
  EXPECT_EQ(
      hits_parse_error("0,1,-5,5"),
      "rec/target_hits.csv: line 2: first_offset_ns '-5' is not an unsigned integer in range");
  EXPECT_EQ(
      hits_parse_error("0,1, 5,5"),
      "rec/target_hits.csv: line 2: first_offset_ns ' 5' is not an unsigned integer in range");
  EXPECT_EQ(hits_parse_error("0,1,5,99999999999"),
            "rec/target_hits.csv: line 2: last_offset_ns '99999999999' is not an unsigned integer "
            "in range");
  EXPECT_EQ(hits_parse_error("2,1,5,5\n2,1,6,6"),
            "rec/target_hits.csv: line 3: scan 2 is not after the previous row's 2");
  EXPECT_EQ(hits_parse_error("4,1,5,5"),
            "rec/target_hits.csv: line 2: scan 4 is beyond the recording's 4 scans");
  EXPECT_EQ(hits_parse_error("0,0,5,5"),
            "rec/target_hits.csv: line 2: scan 0: points must be at least "
            "1 (scans without hits are not listed)");
  EXPECT_EQ(hits_parse_error("3,3,5,6"),
            "rec/target_hits.csv: line 2: scan 3: points 3 exceed the scan's 2 points");
  EXPECT_EQ(hits_parse_error("0,2,9,8"),
            "rec/target_hits.csv: line 2: scan 0: first_offset_ns 9 is after last_offset_ns 8");
  EXPECT_EQ(hits_parse_error("0,2,9,40000001"),
            "rec/target_hits.csv: line 2: scan 0: last_offset_ns 40000001 is beyond four scan "
            "periods (40000000 ns)");
  EXPECT_EQ(hits_parse_error("0,1,8,9"),
            "rec/target_hits.csv: line 2: scan 0: one point, but "
            "first_offset_ns and last_offset_ns differ");
}

TEST(TargetHits, HeaderRequired) {
  auto error = [](const std::string& text) {
    try {
      parse_target_hits(text, "h.csv", kScanPoints, kMaxOffset);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error(""),
            "h.csv: line 1: empty file (expected the header "
            "'scan,points,first_offset_ns,last_offset_ns')");
  EXPECT_EQ(error("scan,points\n0,1,5,5\n"),
            "h.csv: line 1: expected the header 'scan,points,first_offset_ns,last_offset_ns'");
}

TEST(TargetHits, RecordingWithAndWithout) {
  const fs::path without = fresh_dir("without");
  write_recording(without, 3, 10);
  EXPECT_FALSE(Recording::open(without).target_hits().has_value());

  const fs::path with = fresh_dir("with");
  const std::vector<TargetHitScan> hits = {{1, 3, 100, 900}};
  {
    RecordingWriter writer(with, test_meta());
    for (std::size_t k = 0; k < 3; ++k) writer.write_scan(synthetic_scan(k, 10).view());
    writer.set_target_hits(hits);
    writer.finish();
  }
  const Recording rec = Recording::open(with, Verify::lazy);
  ASSERT_TRUE(rec.target_hits().has_value());
  EXPECT_EQ(*rec.target_hits(), hits);

  // A corrupted file is refused with its name and line.
  write_bytes(with / "target_hits.csv",
              "scan,points,first_offset_ns,last_offset_ns\n1,11,100,900\n");
  EXPECT_EQ(open_error(with, Verify::lazy),
            (with / "target_hits.csv").string() +
                ": line 2: scan 1: points 11 exceed the scan's 10 points");
}

TEST(TargetHits, WriterRefusesWhatTheReaderWouldAndLeavesNothing) {
  const fs::path dir = fresh_dir("refused");
  {
    RecordingWriter writer(dir, test_meta());
    for (std::size_t k = 0; k < 2; ++k) writer.write_scan(synthetic_scan(k, 10).view());
    writer.set_target_hits({{2, 1, 5, 5}});  // there is no scan 2
    try {
      writer.finish();
      ADD_FAILURE() << "finish() accepted a hit in a scan that does not exist";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(),
                   "RecordingWriter: target hits: scan 2 is beyond the recording's 2 scans");
    }
  }
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace uavtrack
