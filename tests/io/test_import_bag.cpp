// ROS bags written with rosbag::Bag (CustomMsg in both driver layouts, PointCloud2, PoseStamped,
// Odometry; uncompressed, bz2, lz4), imported and compared bit for bit.
#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <boost/array.hpp>
#include <cstring>

#include "import_test_support.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/importers.hpp"
#include "uavtrack/io/recording.hpp"

// Debian's generated message headers (and ROS's vector serializer) use
// std::allocator<T>::rebind, gone in C++20. So messages are encoded here by their definitions
// and written as raw messages carrying the real type names, md5sums and definitions, as
// rosbag's own MessageInstance / ShapeShifter do.
namespace {
struct RawMessage {
  std::string type, md5, definition;
  std::vector<std::uint8_t> bytes;
};

/// ROS 1 wire encoding: little-endian scalars, u32-length strings and arrays.
struct Wire {
  std::vector<std::uint8_t> bytes;
  template <class T>
  Wire& put(T v) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
    bytes.insert(bytes.end(), p, p + sizeof v);
    return *this;
  }
  Wire& str(const std::string& s) {
    put(static_cast<std::uint32_t>(s.size()));
    bytes.insert(bytes.end(), s.begin(), s.end());
    return *this;
  }
  Wire& header(std::int64_t stamp_ns, const std::string& frame = "livox_frame") {
    put<std::uint32_t>(0);
    put(static_cast<std::uint32_t>(stamp_ns / 1'000'000'000));
    put(static_cast<std::uint32_t>(stamp_ns % 1'000'000'000));
    return str(frame);
  }
};

constexpr const char* kHeaderDefinition =
    "================================================================================\n"
    "MSG: std_msgs/Header\n"
    "# Standard metadata for higher-level stamped data types.\n"
    "# sequence ID: consecutively increasing ID \n"
    "uint32 seq\n"
    "#Two-integer timestamp that is expressed as:\n"
    "# * stamp.sec: seconds (stamp_secs) since epoch (in Python the variable is called 'secs')\n"
    "time stamp\n"
    "#Frame this data is associated with\n"
    "string frame_id\n"
    "\n";
// livox_ros_driver/CustomMsg as the common driver defines it (its real definition and md5sum).
const std::string kCustomMsgDefinition =
    std::string(
        "# Livox publish pointcloud msg format.\n"
        "\n"
        "Header header             # ROS standard message header\n"
        "uint64 timebase           # The time of first point\n"
        "uint32 point_num          # Total number of pointclouds\n"
        "uint8  lidar_id           # Lidar device id number\n"
        "uint8[3]  rsvd            # Reserved use\n"
        "CustomPoint[] points      # Pointcloud data\n"
        "\n") +
    kHeaderDefinition +
    "================================================================================\n"
    "MSG: livox_ros_driver/CustomPoint\n"
    "# Livox costom pointcloud format.\n"
    "\n"
    "uint32 offset_time      # offset time relative to the base time\n"
    "float32 x               # X axis, unit:m\n"
    "float32 y               # Y axis, unit:m\n"
    "float32 z               # Z axis, unit:m\n"
    "uint8 reflectivity      # reflectivity, 0~255\n"
    "uint8 tag               # livox tag\n"
    "uint8 line              # laser number in lidar\n";
constexpr const char* kCustomMsgMd5 = "e4d6829bdfe657cb6c21a746c86b21a6";
// The older layout: a message-level timestep, points without offset_time and tag (md5sum by
// genmsg's rule from this definition).
const std::string kOldCustomMsgDefinition =
    std::string(
        "Header header\n"
        "uint64 timebase\n"
        "uint32 timestep         # ns between points\n"
        "uint32 point_num\n"
        "uint8  lidar_id\n"
        "uint8[3]  rsvd\n"
        "CustomPoint[] points\n") +
    kHeaderDefinition +
    "================================================================================\n"
    "MSG: livox_ros_driver/CustomPoint\n"
    "float32 x\n"
    "float32 y\n"
    "float32 z\n"
    "uint8 reflectivity\n"
    "uint8 line\n";
constexpr const char* kOldCustomMsgMd5 = "a3e5532e86bb82ac2085ba9c8e7e4e45";
}  // namespace

namespace ros::message_traits {
template <>
struct MD5Sum<RawMessage> {
  static const char* value(const RawMessage& m) { return m.md5.c_str(); }
};
template <>
struct DataType<RawMessage> {
  static const char* value(const RawMessage& m) { return m.type.c_str(); }
};
template <>
struct Definition<RawMessage> {
  static const char* value(const RawMessage& m) { return m.definition.c_str(); }
};
}  // namespace ros::message_traits

namespace ros::serialization {
template <>
struct Serializer<RawMessage> {
  template <typename Stream>
  static void write(Stream& stream, const RawMessage& m) {
    if (!m.bytes.empty())
      std::memcpy(stream.advance(m.bytes.size()), m.bytes.data(), m.bytes.size());
  }
  static std::uint32_t serializedLength(const RawMessage& m) {
    return static_cast<std::uint32_t>(m.bytes.size());
  }
};
}  // namespace ros::serialization

namespace uavtrack {
namespace {
namespace fs = std::filesystem;
using testing_support::expect_same_scan;
using testing_support::fresh_dir;
using testing_support::timed_frame;

constexpr std::int64_t kStart = 1'644'735'354'000'000'000;  // a TIERS-era stamp
constexpr std::int64_t kFramePeriod = 100'000'000;          // 10 Hz

ros::Time to_ros(std::int64_t ns) {
  return ros::Time(static_cast<std::uint32_t>(ns / 1'000'000'000),
                   static_cast<std::uint32_t>(ns % 1'000'000'000));
}

std::vector<ScanBuffer> frames(std::size_t n, std::size_t points = 300) {
  std::vector<ScanBuffer> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(timed_frame(kStart + static_cast<std::int64_t>(k) * kFramePeriod, points,
                              kFramePeriod - 1000, static_cast<unsigned>(k + 1)));
  return out;
}

RawMessage custom_msg(const ScanBuffer& f) {
  Wire w;
  w.header(f.start_ns).put(static_cast<std::uint64_t>(f.start_ns));
  w.put(static_cast<std::uint32_t>(f.size())).put<std::uint8_t>(0);
  w.put<std::uint8_t>(0).put<std::uint8_t>(0).put<std::uint8_t>(0);  // rsvd
  w.put(static_cast<std::uint32_t>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i)
    w.put(f.offset_ns[i])
        .put(f.x[i])
        .put(f.y[i])
        .put(f.z[i])
        .put(f.reflectivity[i])
        .put(f.tag[i])
        .put(f.line[i]);
  return {"livox_ros_driver/CustomMsg", kCustomMsgMd5, kCustomMsgDefinition, std::move(w.bytes)};
}

RawMessage old_custom_msg(const ScanBuffer& f, std::uint32_t timestep,
                          const std::string& definition = kOldCustomMsgDefinition) {
  Wire w;
  w.header(f.start_ns).put(static_cast<std::uint64_t>(f.start_ns)).put(timestep);
  w.put(static_cast<std::uint32_t>(f.size())).put<std::uint8_t>(0);
  w.put<std::uint8_t>(0).put<std::uint8_t>(0).put<std::uint8_t>(0);
  w.put(static_cast<std::uint32_t>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i)
    w.put(f.x[i]).put(f.y[i]).put(f.z[i]).put(f.reflectivity[i]).put(f.line[i]);
  return {"livox_ros_driver/CustomMsg", kOldCustomMsgMd5, definition, std::move(w.bytes)};
}

RawMessage pointcloud2(const ScanBuffer& f) {
  // x y z intensity(float) offset_time(u32) tag line(u8): the Livox driver's own PointCloud2.
  Wire w;
  w.header(f.start_ns).put<std::uint32_t>(1).put(static_cast<std::uint32_t>(f.size()));
  const std::pair<const char*, std::pair<std::uint32_t, std::uint8_t>> fields[] = {
      {"x", {0, 7}},
      {"y", {4, 7}},
      {"z", {8, 7}},
      {"intensity", {12, 7}},
      {"offset_time", {16, 6}},
      {"tag", {20, 2}},
      {"line", {21, 2}}};
  w.put<std::uint32_t>(7);
  for (const auto& [name, where] : fields)
    w.str(name).put(where.first).put(where.second).put<std::uint32_t>(1);
  const std::uint32_t step = 22;
  w.put<std::uint8_t>(0).put(step).put(static_cast<std::uint32_t>(step * f.size()));
  w.put(static_cast<std::uint32_t>(step * f.size()));
  for (std::size_t i = 0; i < f.size(); ++i)
    w.put(f.x[i])
        .put(f.y[i])
        .put(f.z[i])
        .put(static_cast<float>(f.reflectivity[i]))
        .put(f.offset_ns[i])
        .put(f.tag[i])
        .put(f.line[i]);
  w.put<std::uint8_t>(1);
  return {"sensor_msgs/PointCloud2", "1158d486dd51d683ce2f1be655c3c181",
          "Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\n"
          "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n",
          std::move(w.bytes)};
}

std::int64_t pose_ns(std::size_t k) {
  return kStart + static_cast<std::int64_t>(k) * 10'000'000;
}

Trajectory ground_truth(std::size_t n) {
  Trajectory gt;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(pose_ns(k)) * 1e-9;
    gt.push_back(t, {1.0 + 0.01 * k, -2.0, 3.0 + 0.5 * k},
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ())));
  }
  return gt;
}

RawMessage pose_stamped(const Trajectory& gt, std::size_t k) {
  Wire w;
  w.header(pose_ns(k), "world");  // a bag holds integer ns; gt.stamps[k] is their double
  for (int i = 0; i < 3; ++i) w.put(gt.positions[k][i]);
  const Eigen::Quaterniond& q = gt.orientations[k];
  w.put(q.x()).put(q.y()).put(q.z()).put(q.w());
  return {"geometry_msgs/PoseStamped", "d3812c3cbc69362b77dc0b19b345f8f5",
          "Header header\ngeometry_msgs/Pose pose\n", std::move(w.bytes)};
}

RawMessage odometry(std::int64_t stamp_ns, double x) {
  Wire w;
  w.header(stamp_ns, "world").str("uav");
  w.put(x).put(0.0).put(0.0).put(0.0).put(0.0).put(0.0).put(1.0);
  for (int i = 0; i < 36 + 6 + 36; ++i) w.put(0.0);  // covariance, twist, covariance
  return {"nav_msgs/Odometry", "cd5e73d190d741a2f92e81eda573aca7",
          "Header header\nstring child_frame_id\ngeometry_msgs/PoseWithCovariance pose\n"
          "geometry_msgs/TwistWithCovariance twist\n",
          std::move(w.bytes)};
}

/// Writes the frames (with `make`) on /livox/lidar and the poses on /mocap/pose.
template <class Make>
void write_bag(const fs::path& path, const std::vector<ScanBuffer>& fs, Make make,
               const Trajectory& gt, rosbag::compression::CompressionType compression) {
  fs::create_directories(path.parent_path());
  rosbag::Bag bag(path.string(), rosbag::bagmode::Write);
  bag.setCompression(compression);
  bag.setChunkThreshold(64 * 1024);  // several chunks even for small test bags
  std::size_t k = 0;
  for (const ScanBuffer& f : fs) {
    // Received 5 ms after the frame's start; poses interleaved by their own stamps.
    const std::int64_t received = f.start_ns + 5'000'000;
    for (; k < gt.size() && gt.stamps[k] * 1e9 < static_cast<double>(received); ++k)
      bag.write("/mocap/pose", ros::Time(gt.stamps[k]), pose_stamped(gt, k));
    bag.write("/livox/lidar", to_ros(received), make(f));
  }
  for (; k < gt.size(); ++k) bag.write("/mocap/pose", ros::Time(gt.stamps[k]), pose_stamped(gt, k));
  bag.close();
}

void expect_recording(const fs::path& dir, const std::vector<ScanBuffer>& want,
                      const Trajectory& gt) {
  const Recording rec = Recording::open(dir);
  ASSERT_EQ(rec.scan_count(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k)
    expect_same_scan(rec.scan(k), want[k].view(), "scan " + std::to_string(k));
  ASSERT_EQ(rec.ground_truth().size(), gt.size());
  for (std::size_t k = 0; k < gt.size(); ++k) {
    EXPECT_EQ(rec.ground_truth().stamps[k], gt.stamps[k]);
    EXPECT_EQ(rec.ground_truth().positions[k], gt.positions[k]);
  }
  EXPECT_EQ(rec.meta().initial_position_world, gt.positions.front());
  EXPECT_EQ(rec.meta().initial_time_s, gt.stamps.front());
  EXPECT_NEAR(rec.meta().scan_period_s, 0.1, 1e-9);
  EXPECT_EQ(rec.meta().provenance.at("importer"), "rosbag");
  EXPECT_EQ(rec.meta().provenance.at("lidar_topic"), "/livox/lidar");
  EXPECT_EQ(rec.meta().provenance.at("source_xxh3").get<std::string>().size(), 16u);
}

class BagCompression : public ::testing::TestWithParam<rosbag::compression::CompressionType> {};

TEST_P(BagCompression, CustomMsgAndPoseStampedRoundTripBitForBit) {
  const fs::path bag = fresh_dir("in") / "tiers.bag";
  const auto want = frames(4);
  const Trajectory gt = ground_truth(40);
  write_bag(bag, want, custom_msg, gt, GetParam());
  const fs::path out = fresh_dir("rec");
  const ImportSummary s = import_bag(bag, out, {});
  EXPECT_EQ(s.frames, 4u);
  EXPECT_EQ(s.ground_truth_poses, 40u);
  expect_recording(out, want, gt);
}

TEST_P(BagCompression, PointCloud2RoundTripsBitForBit) {
  const fs::path bag = fresh_dir("in") / "pc2.bag";
  const auto want = frames(3);
  const Trajectory gt = ground_truth(30);
  write_bag(bag, want, pointcloud2, gt, GetParam());
  const fs::path out = fresh_dir("rec");
  import_bag(bag, out, {});
  expect_recording(out, want, gt);
}

INSTANTIATE_TEST_SUITE_P(Chunks, BagCompression,
                         ::testing::Values(rosbag::compression::Uncompressed,
                                           rosbag::compression::BZ2, rosbag::compression::LZ4),
                         [](const auto& info) {
                           return info.param == rosbag::compression::Uncompressed ? "none"
                                  : info.param == rosbag::compression::BZ2        ? "bz2"
                                                                                  : "lz4";
                         });

TEST(ImportBag, OlderCustomMsgLayoutUsesTimestep) {
  const fs::path bag = fresh_dir("in") / "old.bag";
  fs::create_directories(bag.parent_path());
  std::vector<ScanBuffer> want = frames(3, 100);
  {
    rosbag::Bag b(bag.string(), rosbag::bagmode::Write);
    for (ScanBuffer& f : want) {
      b.write("/livox/lidar", to_ros(f.start_ns), old_custom_msg(f, 4167));
      for (std::size_t i = 0; i < f.size(); ++i) {
        f.tag[i] = 0;  // this layout has none
        f.offset_ns[i] = static_cast<std::uint32_t>(4167 * i);
      }
    }
  }
  const fs::path out = fresh_dir("rec");
  import_bag(bag, out, {});
  const Recording rec = Recording::open(out);
  ASSERT_EQ(rec.scan_count(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k)
    expect_same_scan(rec.scan(k), want[k].view(), "scan " + std::to_string(k));
  EXPECT_TRUE(rec.ground_truth().empty());
}

TEST(ImportBag, RecutsTenHertzFramesIntoHundredHertzScansByPointTime) {
  const fs::path bag = fresh_dir("in") / "recut.bag";
  const auto in = frames(3, 1000);
  write_bag(bag, in, custom_msg, ground_truth(30), rosbag::compression::LZ4);
  BagImportOptions options;
  options.settings.scan_period_s = 0.01;
  const fs::path out = fresh_dir("rec");
  import_bag(bag, out, options);

  std::vector<ScanBuffer> want(30);
  for (const ScanBuffer& f : in)
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::int64_t t = f.start_ns + f.offset_ns[i];
      const std::size_t bin = static_cast<std::size_t>((t - kStart) / 10'000'000);
      PointRecord p = f.view().point(i);
      want[bin].start_ns = kStart + static_cast<std::int64_t>(bin) * 10'000'000;
      p.offset_ns = static_cast<std::uint32_t>(t - want[bin].start_ns);
      want[bin].push_back(p);
    }
  const Recording rec = Recording::open(out);
  EXPECT_DOUBLE_EQ(rec.meta().scan_period_s, 0.01);
  ASSERT_EQ(rec.scan_count(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k)
    expect_same_scan(rec.scan(k), want[k].view(), "scan " + std::to_string(k));
}

TEST(ImportBag, OrdersFramesByStampNotByReceiveTime) {
  const fs::path bag = fresh_dir("in") / "shuffled.bag";
  fs::create_directories(bag.parent_path());
  const auto want = frames(4, 50);
  {
    rosbag::Bag b(bag.string(), rosbag::bagmode::Write);
    const std::size_t order[] = {1, 0, 3, 2};
    for (std::size_t i = 0; i < 4; ++i)
      b.write("/livox/lidar", to_ros(kStart + static_cast<std::int64_t>(i) * kFramePeriod),
              custom_msg(want[order[i]]));
  }
  const fs::path out = fresh_dir("rec");
  import_bag(bag, out, {});
  const Recording rec = Recording::open(out);
  ASSERT_EQ(rec.scan_count(), 4u);
  for (std::size_t k = 0; k < 4; ++k) expect_same_scan(rec.scan(k), want[k].view(), "scan");
}

TEST(ImportBag, AmbiguousTopicsNeedAChoice) {
  const fs::path bag = fresh_dir("in") / "two.bag";
  fs::create_directories(bag.parent_path());
  const auto want = frames(2, 20);
  {
    rosbag::Bag b(bag.string(), rosbag::bagmode::Write);
    for (const ScanBuffer& f : want) {
      b.write("/a/points", to_ros(f.start_ns), pointcloud2(f));
      b.write("/b/points", to_ros(f.start_ns), pointcloud2(f));
      b.write("/odom", to_ros(f.start_ns), odometry(f.start_ns, 7.5));
    }
  }
  const fs::path out = fresh_dir("rec");
  try {
    import_bag(bag, out, {});
    FAIL() << "expected a SettingError";
  } catch (const SettingError& e) {  // the field, which the CLI maps to --lidar-topic
    EXPECT_EQ(e.field(), "lidar_topic");
    EXPECT_NE(e.problem().find("/a/points, /b/points"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  BagImportOptions options;
  options.lidar_topic = "/b/points";
  import_bag(bag, out, options);
  const Recording rec = Recording::open(out);
  EXPECT_EQ(rec.scan_count(), 2u);
  EXPECT_EQ(rec.meta().initial_position_world.x(), 7.5);
  EXPECT_EQ(rec.meta().provenance.at("gt_type"), "nav_msgs/Odometry");
}

TEST(ImportBag, UnmappableDefinitionIsRejectedClearly) {
  const fs::path bag = fresh_dir("in") / "weird.bag";
  fs::create_directories(bag.parent_path());
  {
    rosbag::Bag b(bag.string(), rosbag::bagmode::Write);
    // The old layout's bytes under a definition whose points have no z.
    std::string def = kOldCustomMsgDefinition;
    def.replace(def.rfind("float32 z"), 9, "float32 w");
    b.write("/livox/lidar", to_ros(kStart), old_custom_msg(frames(1, 3)[0], 4167, def));
  }
  const fs::path out = fresh_dir("rec");
  try {
    import_bag(bag, out, {});
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("message definition"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("x, y and z"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

TEST(ImportBag, CliRejectsACorruptBagWithExitTwoAndNoOutput) {
  const fs::path dir = fresh_dir("in");
  const fs::path bag = dir / "corrupt.bag";
  write_bag(bag, frames(3), custom_msg, ground_truth(5), rosbag::compression::Uncompressed);
  {  // Truncate in the middle: the index at the end is gone.
    const auto size = fs::file_size(bag);
    fs::resize_file(bag, size / 2);
  }
  const fs::path out = fresh_dir("rec");
  std::string log;
  EXPECT_EQ(testing_support::run_cli("import bag " + bag.string() + " -o " + out.string(), &log),
            2);
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 1) << log;
  EXPECT_NE(log.find(bag.string()), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace uavtrack
