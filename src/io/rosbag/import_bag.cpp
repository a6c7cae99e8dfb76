// ROS 1 bags through Debian's librosbag-storage: the official reader, no ROS runtime. Messages
// are read as raw bytes and mapped by bag_messages.hpp, CustomMsg by its stored definition.
#include <ros/serialization.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>

#include <map>

#include "bag_records.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/bag_messages.hpp"
#include "uavtrack/io/importers.hpp"

namespace uavtrack {
namespace fs = std::filesystem;
namespace {

/// Topic -> type of every connection.
std::map<std::string, std::string> topics_of(const rosbag::Bag& bag) {
  rosbag::View view(bag);
  std::map<std::string, std::string> topics;
  for (const rosbag::ConnectionInfo* c : view.getConnections()) topics[c->topic] = c->datatype;
  return topics;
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
  const BagTopics chosen = choose_bag_topics(topics, options, path);

  RecordingImport import(output, path, options.settings);
  BagMessageSink sink(import, path, chosen);
  std::vector<std::uint8_t> buffer;
  std::size_t index = 0;
  std::vector<std::string> wanted{chosen.lidar};
  if (!chosen.gt.empty()) wanted.push_back(chosen.gt);
  try {
    rosbag::View view(bag, rosbag::TopicQuery(wanted));
    for (const rosbag::MessageInstance& m : view) {
      const std::string where = "message " + std::to_string(index++) + " on " + m.getTopic();
      buffer.resize(m.size());
      ros::serialization::OStream stream(buffer.data(), static_cast<std::uint32_t>(buffer.size()));
      m.write(stream);
      const std::string& definition = m.getMessageDefinition();
      sink.add(m.getTopic(), m.getDataType(), m.getMD5Sum() + "\n" + definition, definition, buffer,
               where);
    }
  } catch (const rosbag::BagException& e) {
    throw InputError(path, "message " + std::to_string(index), e.what());
  } catch (const ros::Exception& e) {  // e.g. a stream overrun from a corrupt record
    throw InputError(path, "message " + std::to_string(index), e.what());
  }
  return import.finish(sink.provenance("rosbag", topics));
}

}  // namespace uavtrack
