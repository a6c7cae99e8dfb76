#pragma once
// ROS 1 bags written with rosbag::Bag for the importer tests: CustomMsg in both driver layouts,
// PointCloud2, PoseStamped, Odometry (the ROS 2 tests write the same data to compare).
#include <gtest/gtest.h>
#include <rosbag/bag.h>

#include <boost/array.hpp>
#include <cstring>

#include "import_test_support.hpp"
#include "livox_cloud.hpp"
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

namespace uavtrack::testing_support::ros1 {
namespace fs = std::filesystem;

inline constexpr std::int64_t kStart = 1'644'735'354'000'000'000;  // a TIERS-era stamp
inline constexpr std::int64_t kFramePeriod = 100'000'000;          // 10 Hz

inline ros::Time to_ros(std::int64_t ns) {
  return ros::Time(static_cast<std::uint32_t>(ns / 1'000'000'000),
                   static_cast<std::uint32_t>(ns % 1'000'000'000));
}

inline std::vector<ScanBuffer> frames(std::size_t n, std::size_t points = 300) {
  std::vector<ScanBuffer> out;
  for (std::size_t k = 0; k < n; ++k)
    out.push_back(timed_frame(kStart + static_cast<std::int64_t>(k) * kFramePeriod, points,
                              kFramePeriod - 1000, static_cast<unsigned>(k + 1)));
  return out;
}

inline RawMessage custom_msg(const ScanBuffer& f) {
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

inline RawMessage old_custom_msg(const ScanBuffer& f, std::uint32_t timestep,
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

inline RawMessage pointcloud2(const ScanBuffer& f) {
  Wire w;
  w.header(f.start_ns).put<std::uint32_t>(1).put(static_cast<std::uint32_t>(f.size()));
  w.put<std::uint32_t>(std::size(kLivoxCloudFields));
  for (const CloudField& c : kLivoxCloudFields)
    w.str(c.name).put(c.offset).put(c.datatype).put<std::uint32_t>(1);
  const std::vector<std::uint8_t> data = livox_cloud_data(f);
  w.put<std::uint8_t>(0).put(kLivoxCloudStep).put(static_cast<std::uint32_t>(data.size()));
  w.put(static_cast<std::uint32_t>(data.size()));
  w.bytes.insert(w.bytes.end(), data.begin(), data.end());
  w.put<std::uint8_t>(1);
  return {"sensor_msgs/PointCloud2", "1158d486dd51d683ce2f1be655c3c181",
          "Header header\nuint32 height\nuint32 width\nPointField[] fields\nbool is_bigendian\n"
          "uint32 point_step\nuint32 row_step\nuint8[] data\nbool is_dense\n",
          std::move(w.bytes)};
}

inline std::int64_t pose_ns(std::size_t k) {
  return kStart + static_cast<std::int64_t>(k) * 10'000'000;
}

inline Trajectory ground_truth(std::size_t n) {
  Trajectory gt;
  for (std::size_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(pose_ns(k)) * 1e-9;
    gt.push_back(t, {1.0 + 0.01 * k, -2.0, 3.0 + 0.5 * k},
                 Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * k, Eigen::Vector3d::UnitZ())));
  }
  return gt;
}

inline RawMessage pose_stamped(const Trajectory& gt, std::size_t k) {
  Wire w;
  w.header(pose_ns(k), "world");  // a bag holds integer ns; gt.stamps[k] is their double
  for (int i = 0; i < 3; ++i) w.put(gt.positions[k][i]);
  const Eigen::Quaterniond& q = gt.orientations[k];
  w.put(q.x()).put(q.y()).put(q.z()).put(q.w());
  return {"geometry_msgs/PoseStamped", "d3812c3cbc69362b77dc0b19b345f8f5",
          "Header header\ngeometry_msgs/Pose pose\n", std::move(w.bytes)};
}

inline RawMessage odometry(std::int64_t stamp_ns, double x) {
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
inline void write_bag(const fs::path& path, const std::vector<ScanBuffer>& fs, Make make,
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

}  // namespace uavtrack::testing_support::ros1
