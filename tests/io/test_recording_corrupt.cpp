// Bad input: every corruption of scans.utr / recording.json is rejected with
// "<file>: byte N: <what>", never read as data.
#include <sys/stat.h>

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

// Issue 25 #10: only finiteness was checked, so a scan period of 4 s or 1e308 and a point rate,
// field of view or start position of 1e308 were read as metadata.
TEST_F(CorruptRecording, NumbersOutsideTheirPhysicalRange) {
  const nlohmann::json good = nlohmann::json::parse(read_bytes(dir_ / "recording.json"));
  const auto error_with = [&](const nlohmann::json::json_pointer& key, const nlohmann::json& value) {
    nlohmann::json meta = good;
    meta[key] = value;
    write_bytes(dir_ / "recording.json", meta.dump());
    const std::string message = open_error(dir_);
    write_bytes(dir_ / "recording.json", good.dump());
    return message.substr(message.find(": ") + 2);  // after the file
  };
  using P = nlohmann::json::json_pointer;
  EXPECT_EQ(error_with(P("/scan_period_s"), 4.0),
            "scan_period_s: must be within [0.0001, 1], found 4.0");
  EXPECT_EQ(error_with(P("/scan_period_s"), 1e308),
            "scan_period_s: must be within [0.0001, 1], found 1e+308");
  EXPECT_EQ(error_with(P("/scan_period_s"), 1e-9),
            "scan_period_s: must be within [0.0001, 1], found 1e-09");
  EXPECT_EQ(error_with(P("/sensor/point_rate_hz"), 1e308),
            "sensor.point_rate_hz: must be within (0, 1e+08], found 1e+308");
  EXPECT_EQ(error_with(P("/sensor/fov_horizontal_deg"), 1e308),
            "sensor.fov_horizontal_deg: must be within (0, 360], found 1e+308");
  EXPECT_EQ(error_with(P("/sensor/fov_vertical_deg"), -5),
            "sensor.fov_vertical_deg: must be within (0, 180], found -5.0");
  EXPECT_EQ(error_with(P("/sensor/elevation_range_deg"), nlohmann::json::array({10, -7})),
            "sensor.elevation_range_deg: the low end must be below the high end");
  EXPECT_EQ(error_with(P("/sensor/elevation_range_deg"), nlohmann::json::array({-95, 7})),
            "sensor.elevation_range_deg: must be within [-90, 90], found -95.0");
  EXPECT_EQ(error_with(P("/target/size_m"), 1e300),
            "target.size_m: must be within (0, 100], found 1e+300");
  EXPECT_EQ(error_with(P("/target/bounding_radius_m"), 0.0),
            "target.bounding_radius_m: must be within (0, 100], found 0.0");
  EXPECT_THAT(error_with(P("/initial_position_world/1"), 1e308),
              StartsWith("initial_position_world: must be within [-1e+07, 1e+07], found"));
  EXPECT_THAT(error_with(P("/initial_time_s"), -1e300), StartsWith("initial_time_s: must be within"));
  EXPECT_THAT(error_with(P("/sensor/parameters/range_noise_m"), 1e308),
              StartsWith("sensor.parameters.range_noise_m: must be within"));
  EXPECT_EQ(Recording::open(dir_).scan_count(), kScans) << "the good metadata still reads";
}

TEST_F(CorruptRecording, TheExtrinsicMustBeRigid) {
  const nlohmann::json good = nlohmann::json::parse(read_bytes(dir_ / "recording.json"));
  const auto error_with = [&](const Eigen::Matrix4d& transform) {
    nlohmann::json meta = good;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) meta["sensor_to_world"][r][c] = transform(r, c);
    write_bytes(dir_ / "recording.json", meta.dump());
    const std::string message = open_error(dir_);
    return message.substr(message.find(": ") + 2);
  };
  // The 1e300 entries whose NaN estimate made `run` spin (issue 25 #5), and a mere 1e5.
  Eigen::Matrix4d huge = Eigen::Matrix4d::Identity();
  huge.topLeftCorner<3, 3>() *= 1e300;
  EXPECT_EQ(error_with(huge), "sensor_to_world: beyond +-1e+15, found 1e+300");
  huge = Eigen::Matrix4d::Identity();
  huge.topLeftCorner<3, 3>() *= 1e5;
  EXPECT_EQ(error_with(huge),
            "sensor_to_world: the rotation is not orthonormal (R^T R differs from I by 1e+10, at "
            "most 1e-06)");
  Eigen::Matrix4d loose = Eigen::Matrix4d::Identity();
  loose(0, 1) = 1e-5;
  EXPECT_THAT(error_with(loose), StartsWith("sensor_to_world: the rotation is not orthonormal"));
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(2, 2) = -1;
  EXPECT_EQ(error_with(mirror), "sensor_to_world: the rotation is a reflection (determinant -1)");
  Eigen::Matrix4d far = Eigen::Matrix4d::Identity();
  far(0, 3) = 8000;
  far(1, 3) = 8000;
  EXPECT_EQ(error_with(far), "sensor_to_world: the translation is 1.13e+04 m, beyond 1e+04 m");
  Eigen::Matrix4d projective = Eigen::Matrix4d::Identity();
  projective(3, 0) = 0.5;
  EXPECT_EQ(error_with(projective),
            "sensor_to_world: not a rigid transform (last row must be 0 0 0 1)");
  Eigen::Matrix4d turned = Eigen::Matrix4d::Identity();  // a rotation written to 7 digits reads
  turned.topLeftCorner<2, 2>() << 0.8660254, -0.5, 0.5, 0.8660254;
  turned(0, 3) = 9999;
  write_bytes(dir_ / "recording.json", [&] {
    nlohmann::json meta = good;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) meta["sensor_to_world"][r][c] = turned(r, c);
    return meta.dump();
  }());
  EXPECT_EQ(Recording::open(dir_).meta().sensor_to_world, turned);
}

TEST_F(CorruptRecording, DeepProvenanceIsAnErrorNotAStackOverflow) {
  // Issue 25 #6: 10^6 levels (2 MB) overflowed the stack when the provenance was copied.
  const std::string deep = std::string(1'000'000, '[') + std::string(1'000'000, ']');
  write_bytes(dir_ / "recording.json", R"({"format_version": 1, "provenance": {"source": )" + deep +
                                           "}}");
  EXPECT_THAT(open_error(dir_), StartsWith((dir_ / "recording.json").string() +
                                           ": provenance.source[0][0][0]"));
  EXPECT_THAT(open_error(dir_), HasSubstr("nested deeper than 64 levels"));
}

TEST_F(CorruptRecording, MissingScanFile) {
  fs::remove(scans());
  const std::string message = open_error(dir_);
  EXPECT_THAT(message, StartsWith(scans().string() + ": open: "));
}

TEST_F(CorruptRecording, AFifoOrADeviceIsRefusedWithoutBlocking) {
  // Issue 25 #7: open() came before the regular-file check, and a FIFO's open waits for a
  // writer that never comes.
  for (const char* file : {"scans.utr", "recording.json"}) {
    SCOPED_TRACE(file);
    write_recording(dir_, kScans, kPoints);
    fs::remove(dir_ / file);
    ASSERT_EQ(::mkfifo((dir_ / file).c_str(), 0600), 0);
    EXPECT_EQ(open_error(dir_), (dir_ / file).string() + ": open: not a regular file (a FIFO)");
    fs::remove(dir_ / file);
  }
  write_recording(dir_, kScans, kPoints);
  fs::create_symlink("/dev/null", dir_ / "groundtruth.tum");
  EXPECT_EQ(open_error(dir_),
            (dir_ / "groundtruth.tum").string() + ": open: not a regular file (a character device)");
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
