// The recording round trip: what the writer takes, the reader gives back bit for bit.
#include "test_recording_support.hpp"

namespace uavtrack {
namespace {

using namespace testing_support;
using ::testing::HasSubstr;

template <class T>
bool same_bits(std::span<const T> a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size_bytes()) == 0);
}

void expect_same_scan(const ScanView& read, const ScanBuffer& written) {
  EXPECT_EQ(read.start_ns, written.start_ns);
  ASSERT_EQ(read.size(), written.size());
  EXPECT_TRUE(same_bits(read.x, written.x));
  EXPECT_TRUE(same_bits(read.y, written.y));
  EXPECT_TRUE(same_bits(read.z, written.z));
  EXPECT_TRUE(same_bits(read.offset_ns, written.offset_ns));
  EXPECT_TRUE(same_bits(read.reflectivity, written.reflectivity));
  EXPECT_TRUE(same_bits(read.tag, written.tag));
  EXPECT_TRUE(same_bits(read.line, written.line));
}

Trajectory test_ground_truth() {
  Trajectory gt;
  for (int i = 0; i < 50; ++i) {
    const double t = 1690000000.0 + i * 0.01 + 1e-7 * i;
    gt.push_back(t, {0.1 * i, std::sqrt(2.0) * i, 1.0 / 3.0},
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * i, Eigen::Vector3d::UnitZ())));
  }
  return gt;
}

TEST(Recording, RoundTripIsBitForBit) {
  const auto dir = fresh_dir("rec");
  const Trajectory gt = test_ground_truth();
  const std::size_t sizes[] = {2400, 0, 1, 63, 64, 65, 1000};
  {
    RecordingWriter writer(dir, test_meta());
    for (std::size_t k = 0; k < std::size(sizes); ++k)
      writer.write_scan(synthetic_scan(k, sizes[k]).view());
    writer.set_ground_truth(gt);
    writer.finish();
  }
  const Recording rec = Recording::open(dir);
  ASSERT_EQ(rec.scan_count(), std::size(sizes));
  std::uint64_t total = 0;
  for (std::size_t k = 0; k < std::size(sizes); ++k) {
    expect_same_scan(rec.scan(k), synthetic_scan(k, sizes[k]));
    total += sizes[k];
  }
  EXPECT_EQ(rec.point_count(), total);

  // Columns are 64-byte aligned in the map (SIMD loads).
  for (const ScanView& scan : rec.scans()) {
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(scan.x.data()) % 64, 0u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(scan.z.data()) % 64, 0u);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(scan.line.data()) % 64, 0u);
  }

  const RecordingMeta expected = test_meta();
  EXPECT_EQ(to_json(rec.meta()), to_json(expected));
  EXPECT_EQ(rec.meta().sensor_to_world, expected.sensor_to_world);
  EXPECT_EQ(rec.meta().initial_position_world, expected.initial_position_world);
  EXPECT_EQ(rec.meta().provenance, expected.provenance);
  EXPECT_EQ(rec.meta().no_return, expected.no_return);

  ASSERT_EQ(rec.ground_truth().size(), gt.size());
  for (std::size_t i = 0; i < gt.size(); ++i) {
    EXPECT_EQ(rec.ground_truth().stamps[i], gt.stamps[i]);
    EXPECT_EQ(rec.ground_truth().positions[i], gt.positions[i]);
    EXPECT_EQ(rec.ground_truth().orientations[i].coeffs(), gt.orientations[i].coeffs());
  }
}

TEST(Recording, RandomAccessThroughTheIndex) {
  const auto dir = fresh_dir("rec");
  write_recording(dir, 20, 100);
  const Recording rec = Recording::open(dir, Verify::lazy);
  for (std::size_t k : {19u, 0u, 7u, 13u, 7u})
    expect_same_scan(rec.scan(k), synthetic_scan(k, 100));
  EXPECT_THROW(rec.scan(20), std::out_of_range);
  EXPECT_FALSE(std::filesystem::exists(dir / "groundtruth.tum"));
  EXPECT_TRUE(rec.ground_truth().empty());
}

TEST(Recording, EmptyRecordingAndMetaDefaults) {
  const auto dir = fresh_dir("rec");
  RecordingMeta meta;
  meta.no_return = NoReturnPolicy::flagged;
  RecordingWriter writer(dir, meta);
  writer.finish();
  const Recording rec = Recording::open(dir);
  EXPECT_EQ(rec.scan_count(), 0u);
  EXPECT_EQ(rec.point_count(), 0u);
  EXPECT_EQ(rec.meta().no_return, NoReturnPolicy::flagged);
  EXPECT_EQ(rec.meta().sensor.lasers, 6);
}

TEST(Recording, MetaIsReadableJsonWithFieldNames) {
  const auto dir = fresh_dir("rec");
  write_recording(dir, 1, 10);
  const auto j = nlohmann::json::parse(read_bytes(dir / "recording.json"));
  EXPECT_EQ(j.at("format_version"), 1);
  EXPECT_EQ(j.at("no_return"), "dropped");
  EXPECT_EQ(j.at("sensor_to_world").size(), 4u);
  EXPECT_EQ(j.at("sensor_to_world")[0].size(), 4u);
  EXPECT_EQ(j.at("sensor_to_world")[0][3], 1.5);
  EXPECT_EQ(j.at("sensor").at("model"), "livox-horizon");
  EXPECT_EQ(j.at("target").at("bounding_radius_m"), 0.35);
}

TEST(Recording, FinishReplacesAnExistingRecording) {
  const auto dir = fresh_dir("rec");
  write_recording(dir, 3, 10, test_ground_truth());
  write_recording(dir, 5, 20);
  const Recording rec = Recording::open(dir);
  EXPECT_EQ(rec.scan_count(), 5u);
  EXPECT_TRUE(rec.ground_truth().empty()) << "the old ground truth must not survive";
  for (const auto& entry : std::filesystem::directory_iterator(dir.parent_path()))
    EXPECT_EQ(entry.path(), dir) << "left behind: " << entry.path();
}

TEST(RecordingWriter, UnfinishedWriterLeavesNothing) {
  const auto dir = fresh_dir("rec");
  {
    RecordingWriter writer(dir, test_meta());
    writer.write_scan(synthetic_scan(0, 10).view());
  }
  EXPECT_FALSE(std::filesystem::exists(dir));
  EXPECT_TRUE(std::filesystem::is_empty(dir.parent_path()));
}

TEST(RecordingWriter, DeadWritersStagingIsRejectedAsUnfinished) {
  const auto dir = fresh_dir("rec");
  const auto copy = dir.parent_path() / "killed";
  std::filesystem::remove_all(copy);
  {
    RecordingWriter writer(dir, test_meta());
    for (std::size_t k = 0; k < 3; ++k) writer.write_scan(synthetic_scan(k, 50).view());
    // What a killed process leaves: the staging directory as it is now.
    std::filesystem::path staging;
    for (const auto& entry : std::filesystem::directory_iterator(dir.parent_path()))
      if (entry.path().filename().string().starts_with("rec.partial-")) staging = entry.path();
    ASSERT_FALSE(staging.empty());
    std::filesystem::copy(staging, copy);
  }
  const std::string message = open_error(copy);
  EXPECT_THAT(message, HasSubstr((copy / "scans.utr").string() + ": byte "));
  EXPECT_THAT(message, HasSubstr("truncated: no footer (the writer did not finish)"));
}

ScanBuffer one_point(float x, std::int64_t start_ns = 1000) {
  ScanBuffer scan;
  scan.start_ns = start_ns;
  scan.push_back({x, 1.0f, 2.0f, 10, 0, 1, 5});
  return scan;
}

void expect_rejected(const ScanBuffer& scan, const std::string& what) {
  const RecordingMeta meta;  // a named default: GCC 12 warns falsely on a RecordingMeta{} temporary
  RecordingWriter writer(fresh_dir("rec"), meta);
  writer.write_scan(one_point(1.0f, 0).view());
  try {
    writer.write_scan(scan.view());
    ADD_FAILURE() << "accepted a scan with " << what;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("scan 1"));
    EXPECT_THAT(e.what(), HasSubstr(what));
  }
}

TEST(RecordingWriter, RejectsBadScans) {
  expect_rejected(one_point(std::numeric_limits<float>::quiet_NaN()), "x is nan");
  expect_rejected(one_point(-std::numeric_limits<float>::infinity()), "x is -inf");
  expect_rejected(one_point(2e4f), "beyond 10000 m");
  expect_rejected(one_point(1.0f, 0), "does not increase");
  expect_rejected(one_point(1.0f, -5), "does not increase");
  ScanBuffer bad_line = one_point(1.0f);
  bad_line.line[0] = 6;
  expect_rejected(bad_line, "line 6 but the sensor has 6 lasers");
  ScanBuffer bad_offset = one_point(1.0f);
  bad_offset.offset_ns[0] = 50'000'000;
  expect_rejected(bad_offset, "offset_ns 50000000 exceeds");
  ScanBuffer ragged = one_point(1.0f);
  ragged.tag.push_back(0);
  expect_rejected(ragged, "columns differ in length");
}

TEST(RecordingWriter, RejectsBadMetaAndGroundTruth) {
  RecordingMeta meta;
  meta.scan_period_s = 0;
  EXPECT_THROW(RecordingWriter(fresh_dir("a"), meta), std::invalid_argument);
  const RecordingMeta defaults;
  RecordingWriter writer(fresh_dir("b"), defaults);
  Trajectory backwards;
  backwards.push_back(2.0, Eigen::Vector3d::Zero());
  backwards.push_back(1.0, Eigen::Vector3d::Zero());
  EXPECT_THROW(writer.set_ground_truth(backwards), std::invalid_argument);
  writer.write_scan(one_point(1.0f).view());
  RecordingMeta fewer_lasers;
  fewer_lasers.sensor.lasers = 1;
  writer.set_meta(fewer_lasers);
  EXPECT_THROW(writer.finish(), std::invalid_argument) << "line 1 does not fit 1 laser";
}

}  // namespace
}  // namespace uavtrack
