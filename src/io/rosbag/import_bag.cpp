// ROS 1 bags through Debian's librosbag-storage: the official reader, no ROS runtime. Messages
// are read as raw bytes and decoded by ros_messages.hpp, CustomMsg by its stored definition.
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "bag_records.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/importers.hpp"
#include "uavtrack/io/ros_messages.hpp"

namespace uavtrack {
namespace fs = std::filesystem;
namespace {

bool is_custom_msg(const std::string& type) {
  return type == "livox_ros_driver/CustomMsg" || type == "livox_ros_driver2/CustomMsg";
}
bool is_cloud(const std::string& type) {
  return is_custom_msg(type) || type == "sensor_msgs/PointCloud2";
}
bool is_pose(const std::string& type) {
  return type == "geometry_msgs/PoseStamped" || type == "nav_msgs/Odometry";
}

/// Topic -> type of every connection.
std::map<std::string, std::string> topics_of(const rosbag::Bag& bag) {
  rosbag::View view(bag);
  std::map<std::string, std::string> topics;
  for (const rosbag::ConnectionInfo* c : view.getConnections()) topics[c->topic] = c->datatype;
  return topics;
}

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

/// The requested topic (checked), else the only one of the accepted types; a preferred type
/// breaks ties (a Livox CustomMsg over other clouds). Empty when none and not required. A wrong
/// or ambiguous choice is a SettingError naming `field` (BagImportOptions' member).
std::string choose_topic(const std::map<std::string, std::string>& topics,
                         const std::string& wanted, bool (*accept)(const std::string&),
                         bool (*prefer)(const std::string&), const fs::path& bag, const char* what,
                         const char* field, bool required) {
  const std::string in = " in " + bag.string();
  if (!wanted.empty()) {
    const auto it = topics.find(wanted);
    if (it == topics.end()) throw SettingError(field, "no topic " + wanted + in);
    if (!accept(it->second))
      throw SettingError(field, wanted + " is a " + it->second + ", not a " + what + in);
    return wanted;
  }
  std::vector<std::string> all, preferred;
  for (const auto& [topic, type] : topics) {
    if (!accept(type)) continue;
    all.push_back(topic);
    if (prefer(type)) preferred.push_back(topic);
  }
  if (all.size() == 1) return all.front();
  if (preferred.size() == 1) return preferred.front();
  if (all.empty()) {
    if (required) throw InputError(bag, "topics", std::string("no ") + what + " topic");
    return {};
  }
  throw SettingError(
      field, std::string("several ") + what + " topics" + in + " (" + join(all) + "): choose one");
}

}  // namespace

ImportSummary import_bag(const fs::path& path, const fs::path& output,
                         const BagImportOptions& options) {
  check_bag_records(path);
  rosbag::Bag bag;
  try {
    bag.open(path.string(), rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw InputError(path, "open", e.what());
  }
  std::map<std::string, std::string> topics;
  try {
    topics = topics_of(bag);
  } catch (const rosbag::BagException& e) {
    throw InputError(path, "index", e.what());
  }
  const std::string lidar = choose_topic(topics, options.lidar_topic, is_cloud, is_custom_msg, path,
                                         "point cloud", "lidar_topic", true);
  const std::string gt = choose_topic(
      topics, options.gt_topic, is_pose,
      [](const std::string& t) { return t == "geometry_msgs/PoseStamped"; }, path,
      "ground-truth pose", "gt_topic", false);

  RecordingImport import(output, path, options.settings);
  std::map<std::string, CustomMsgDecoder> decoders;  // by md5 + definition: one per layout
  std::vector<std::uint8_t> buffer;
  std::size_t index = 0;
  std::vector<std::string> wanted{lidar};
  if (!gt.empty()) wanted.push_back(gt);
  try {
    rosbag::View view(bag, rosbag::TopicQuery(wanted));
    for (const rosbag::MessageInstance& m : view) {
      const std::string where = "message " + std::to_string(index++) + " on " + m.getTopic();
      buffer.resize(m.size());
      ros::serialization::OStream stream(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
      m.write(stream);
      const std::span<const std::uint8_t> bytes(buffer);
      const std::string& type = m.getDataType();
      if (m.getTopic() == lidar) {
        CloudMessage cloud;
        if (is_custom_msg(type)) {
          const std::string key = m.getMD5Sum() + "\n" + m.getMessageDefinition();
          auto it = decoders.find(key);
          if (it == decoders.end())
            it =
                decoders.emplace(key, CustomMsgDecoder(m.getMessageDefinition(), type, path)).first;
          cloud = it->second.decode(bytes, where);
        } else {
          cloud = decode_pointcloud2(bytes, path, where);
        }
        import.add_frame(std::move(cloud.scan), cloud.dropped_non_finite, where);
      } else {
        const StampedPose pose = type == "nav_msgs/Odometry"
                                     ? decode_odometry(bytes, path, where)
                                     : decode_pose_stamped(bytes, path, where);
        const Eigen::Quaterniond q(pose.orientation[3], pose.orientation[0], pose.orientation[1],
                                   pose.orientation[2]);
        if (!std::isfinite(pose.position[0]) || !std::isfinite(pose.position[1]) ||
            !std::isfinite(pose.position[2]))
          throw InputError(path, where, "position is not finite");
        if (!(std::abs(q.norm() - 1.0) < 1e-3))
          throw InputError(path, where, "orientation is not a unit quaternion");
        import.add_pose(static_cast<double>(pose.stamp_ns) * 1e-9,
                        {pose.position[0], pose.position[1], pose.position[2]}, q);
      }
    }
  } catch (const rosbag::BagException& e) {
    throw InputError(path, "message " + std::to_string(index), e.what());
  } catch (const ros::Exception& e) {  // e.g. a stream overrun from a corrupt record
    throw InputError(path, "message " + std::to_string(index), e.what());
  }
  nlohmann::json provenance = {{"importer", "rosbag"},
                               {"lidar_topic", lidar},
                               {"lidar_type", topics.at(lidar)},
                               {"gt_topic", gt},
                               {"gt_type", gt.empty() ? "" : topics.at(gt)}};
  return import.finish(std::move(provenance));
}

}  // namespace uavtrack
