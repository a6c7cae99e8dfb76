// Bad input: every corruption of scans.utr / recording.json is rejected with
// "<file>: byte N: <what>", never read as data.
#include "test_recording_support.hpp"

namespace uavtrack {
namespace {

using namespace testing_support;
using ::testing::HasSubstr;
using ::testing::StartsWith;

constexpr std::size_t kScans = 4;
constexpr std::size_t kPoints = 100;

class CorruptRecording : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fresh_dir("rec");
    write_recording(dir_, kScans, kPoints);
    bytes_ = read_bytes(scans());
  }
  fs::path scans() const { return dir_ / "scans.utr"; }
  void save() const { write_bytes(scans(), bytes_); }

  /// Saves the bytes and expects open() to fail with "<scans.utr>: byte <at>: ...<what>...".
  void expect_error(std::size_t at, const std::string& what, Verify verify = Verify::all) const {
    save();
    const std::string message = open_error(dir_, verify);
    EXPECT_THAT(message, StartsWith(scans().string() + ": byte " + std::to_string(at) + ": "));
    EXPECT_THAT(message, HasSubstr(what));
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  }

  fs::path dir_;
  std::string bytes_;
  const Layout layout_{kPoints};
};

TEST_F(CorruptRecording, IntactFileOpens) {
  EXPECT_EQ(Recording::open(dir_).scan_count(), kScans);
  EXPECT_EQ(bytes_.size() % 64, 32u) << "blocks are 64-byte aligned, the footer is 32 bytes";
}

TEST_F(CorruptRecording, EmptyFile) {
  bytes_.clear();
  expect_error(0, "empty file");
}

TEST_F(CorruptRecording, TruncatedInsideTheFileHeader) {
  bytes_.resize(40);
  expect_error(40, "truncated: the 64-byte file header is incomplete");
}

TEST_F(CorruptRecording, TruncatedAtABlockBoundary) {
  bytes_.resize(layout_.block(2));
  expect_error(layout_.block(2), "truncated: no footer (the writer did not finish)");
}

TEST_F(CorruptRecording, TruncatedInsideABlock) {
  bytes_.resize(layout_.payload(1) + 123);
  expect_error(bytes_.size(), "truncated: no footer (the writer did not finish)", Verify::lazy);
}

TEST_F(CorruptRecording, TruncatedFooter) {
  bytes_.resize(bytes_.size() - 1);
  expect_error(bytes_.size(), "truncated: no footer");
}

TEST_F(CorruptRecording, WrongMagic) {
  bytes_[3] = 'X';
  expect_error(0, "wrong magic");
}

TEST_F(CorruptRecording, NotAScanFileAtAll) {
  bytes_ = "{\"hello\": 1}\n";
  expect_error(0, "not a uavtrack scan file");
}

TEST_F(CorruptRecording, FutureFileVersion) {
  auto header = get<utr::FileHeader>(bytes_, 0);
  header.version = 2;
  header.checksum = utr::header_checksum(header);
  put(bytes_, 0, header);
  expect_error(8, "format version 2 is newer than this reader (1)");
}

TEST_F(CorruptRecording, FutureMetadataVersion) {
  auto meta = nlohmann::json::parse(read_bytes(dir_ / "recording.json"));
  meta["format_version"] = 7;
  write_bytes(dir_ / "recording.json", meta.dump());
  const std::string message = open_error(dir_);
  EXPECT_THAT(message, StartsWith((dir_ / "recording.json").string() + ": format_version: "));
  EXPECT_THAT(message, HasSubstr("format version 7 is newer than this reader (1)"));
}

TEST_F(CorruptRecording, MalformedMetadata) {
  write_bytes(dir_ / "recording.json", "{\"format_version\": 1,\n \"scan_period_s\": }");
  const std::string message = open_error(dir_);
  EXPECT_THAT(message, StartsWith((dir_ / "recording.json").string() + ": byte "));
  EXPECT_THAT(message, HasSubstr("not valid JSON"));

  write_bytes(dir_ / "recording.json", R"({"format_version": 1, "sensor": {"lasers": "six"}})");
  EXPECT_THAT(open_error(dir_), HasSubstr("sensor.lasers: expected an integer"));
  write_bytes(dir_ / "recording.json", R"({"format_version": 1, "no_return": "kept"})");
  EXPECT_THAT(open_error(dir_), HasSubstr("no_return: expected one of \"dropped\", \"flagged\""));
}

TEST_F(CorruptRecording, MissingScanFile) {
  fs::remove(scans());
  const std::string message = open_error(dir_);
  EXPECT_THAT(message, StartsWith(scans().string() + ": open: "));
}

TEST_F(CorruptRecording, FlippedFileHeaderChecksumByte) {
  bytes_[60] ^= 0x01;
  expect_error(56, "file header checksum mismatch");
}

TEST_F(CorruptRecording, FlippedBlockHeaderByte) {
  bytes_[layout_.block(1) + 17] ^= 0x40;  // inside start_ns
  expect_error(layout_.block(1) + 56, "scan 1: block header checksum mismatch", Verify::lazy);
}

TEST_F(CorruptRecording, FlippedPayloadByte) {
  bytes_[layout_.payload(2) + 4 * 10 + 1] ^= 0x01;
  expect_error(layout_.payload(2), "scan 2: payload checksum mismatch");
  // The lazy reader checks structure only: it opens and sees the flipped value.
  EXPECT_EQ(Recording::open(dir_, Verify::lazy).scan_count(), kScans);
}

TEST_F(CorruptRecording, FlippedPayloadChecksumByte) {
  bytes_[layout_.block(3) + 41] ^= 0x01;  // the stored payload checksum (header then mismatches)
  expect_error(layout_.block(3) + 56, "scan 3: block header checksum mismatch");
}

TEST_F(CorruptRecording, FlippedIndexByte) {
  const auto footer = get<utr::Footer>(bytes_, bytes_.size() - 32);
  bytes_[footer.index_offset + 16 + 24 + 9] ^= 0x01;
  expect_error(bytes_.size() - 8, "footer checksum mismatch");
}

void forge_coordinate(std::string& bytes, const Layout& layout, std::size_t scan, float value,
                      std::size_t column) {
  const utr::PayloadLayout payload(layout.points);
  put(bytes, layout.payload(scan) + column * payload.float_column + 4 * 17, value);
  reseal_block(bytes, layout.block(scan));  // a correct checksum: the value check must catch it
}

TEST_F(CorruptRecording, NaNCoordinateWithValidChecksum) {
  forge_coordinate(bytes_, layout_, 1, std::numeric_limits<float>::quiet_NaN(), 1);
  expect_error(layout_.payload(1), "scan 1: point 17: y is nan");
}

TEST_F(CorruptRecording, InfCoordinateWithValidChecksum) {
  forge_coordinate(bytes_, layout_, 0, std::numeric_limits<float>::infinity(), 2);
  expect_error(layout_.payload(0), "scan 0: point 17: z is inf");
}

TEST_F(CorruptRecording, HugeCoordinateWithValidChecksum) {
  forge_coordinate(bytes_, layout_, 3, -3e5f, 0);
  expect_error(layout_.payload(3), "scan 3: point 17: x = -300000");
}

TEST_F(CorruptRecording, LineBeyondTheLasersWithValidChecksum) {
  put(bytes_, layout_.payload(2) + utr::PayloadLayout(kPoints).line + 5, std::uint8_t{9});
  reseal_block(bytes_, layout_.block(2));
  expect_error(layout_.payload(2), "scan 2: point 5: line 9 but the sensor has 6 lasers");
}

TEST_F(CorruptRecording, ScanTimesGoingBack) {
  // Forge scan 2 to start before scan 1, in the block and in the index, all checksums valid.
  const std::int64_t earlier = get<std::int64_t>(bytes_, layout_.block(1) + 16) - 1;
  put(bytes_, layout_.block(2) + 16, earlier);
  reseal_block(bytes_, layout_.block(2));
  const auto footer = get<utr::Footer>(bytes_, bytes_.size() - 32);
  put(bytes_, footer.index_offset + 16 + 2 * 24 + 8, earlier);
  reseal_index(bytes_);
  expect_error(layout_.block(2) + 16, "scan 2: start time", Verify::lazy);
  EXPECT_THAT(open_error(dir_), HasSubstr("scans must be in time order"));
}

TEST_F(CorruptRecording, PointCountLargerThanTheFile) {
  put(bytes_, layout_.block(1) + 24, std::uint32_t{4'000'000'000u});
  reseal_block(bytes_, layout_.block(1));
  expect_error(layout_.block(1) + 24, "scan 1: point count 4000000000 needs", Verify::lazy);
}

TEST_F(CorruptRecording, IndexDisagreesWithTheBlock) {
  const auto footer = get<utr::Footer>(bytes_, bytes_.size() - 32);
  const std::size_t entry = footer.index_offset + 16 + 3 * 24;
  put(bytes_, entry + 16, std::uint32_t{kPoints - 1});
  reseal_index(bytes_);
  expect_error(entry, "scan 3: index entry", Verify::lazy);
}

TEST_F(CorruptRecording, LyingScanCountInTheFooter) {
  put(bytes_, bytes_.size() - 16, std::uint64_t{1} << 60);
  expect_error(bytes_.size() - 16, "footer: scan count 1152921504606846976 cannot fit");
}

TEST_F(CorruptRecording, LyingIndexOffsetInTheFooter) {
  put(bytes_, bytes_.size() - 24, std::uint64_t{64 * 3});
  expect_error(bytes_.size() - 24, "footer: index offset 192 does not fit");
}

}  // namespace
}  // namespace uavtrack
