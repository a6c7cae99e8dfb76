// Hostile ROS message definitions and messages: each a defect of issue 25 (type trees that were
// sized once per use, type chains deeper than the limit through types compiled before, sequences
// of elements of no size, stamps before 1970), rejected at once or decoded in linear work.
#include <gtest/gtest.h>

#include <functional>

#include "ros2_msg.hpp"
#include "rosbag2_writer.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/ros_messages.hpp"

namespace uavtrack {
namespace {

const std::string kSeparator =
    "================================================================================\n";

void expect_input_error(const std::function<void()>& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected an InputError with '" << needle << "'";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

template <class T>
void push_le(std::vector<std::uint8_t>& bytes, T v) {
  const auto* p = reinterpret_cast<const std::uint8_t*>(&v);
  bytes.insert(bytes.end(), p, p + sizeof v);
}

/// A chain of `n` + 1 types pkg/C0 -> C1 -> ... -> Cn, each with a byte, and a main type using
/// every 15th link from the deep end first, so each is first compiled within 16 levels of it
/// while C0 is n levels deep (the same text in ROS 1 and ROS 2).
std::string chain_definition(int n) {
  std::string text;
  for (int k = n - 15; k > 0; k -= 15)
    text += "C" + std::to_string(k) + " c" + std::to_string(k) + "\n";
  text += "C0 c0\n";
  for (int i = 0; i <= n; ++i) {
    text += kSeparator + "MSG: pkg/C" + std::to_string(i) + "\n";
    if (i < n) text += "C" + std::to_string(i + 1) + " next\n";
    text += "uint8 v\n";
  }
  return text;
}

TEST(CdrHostile, TypesCompiledBeforeStillCountTowardsTheDepthLimit) {
  const MsgDefinition def =
      detail::parse_ros2_definition(chain_definition(1000), "pkg/Chain", "bag.mcap");
  expect_input_error([&] { detail::CdrTranscoder(def, "bag.mcap"); },
                     "message definition: types nest deeper than 16");
}

TEST(CdrHostile, SequenceOfElementsOfNoFieldsIsBoundedByTheBytesLeft) {
  // An empty std_msgs/Header emits a ROS 1 seq per element: 2^32 - 1 of them were 16 GB.
  const MsgDefinition def = detail::parse_ros2_definition(
      "std_msgs/Header[] headers\n" + kSeparator + "MSG: std_msgs/Header\n", "pkg/Headers",
      "bag.mcap");
  const detail::CdrTranscoder transcoder(def, "bag.mcap");
  const std::vector<std::uint8_t> cdr = {0, 1, 0, 0, 0xff, 0xff, 0xff, 0xff};
  std::vector<std::uint8_t> out;
  expect_input_error(
      [&] { transcoder.transcode(cdr, out, "message 0"); },
      "headers: 4294967295 items of at least 1 bytes do not fit in the 0 bytes left");
}

TEST(CdrHostile, AnEmptyTypeIsOnePlaceholderByteAsRosidlWritesIt) {
  const MsgDefinition def = detail::parse_ros2_definition(
      "std_msgs/Empty e\nuint8 x\n" + kSeparator + "MSG: std_msgs/Empty\n", "pkg/WithEmpty",
      "bag.mcap");
  const detail::CdrTranscoder transcoder(def, "bag.mcap");
  std::vector<std::uint8_t> out;
  transcoder.transcode(std::vector<std::uint8_t>{0, 1, 0, 0, 0xAB, 7}, out, "message 0");
  EXPECT_EQ(out, std::vector<std::uint8_t>{7});  // ROS 1's Empty takes no byte
  expect_input_error(
      [&] {
        transcoder.transcode(std::vector<std::uint8_t>{0, 1, 0, 0, 7}, out, "message 0");
      },
      "x: needs 1 bytes, 0 left");
}

TEST(CdrHostile, ANegativeRos2StampIsAnErrorNotARecordingIn2106) {
  const std::string type = "geometry_msgs/PoseStamped";
  const MsgDefinition def =
      detail::parse_ros2_definition(detail::builtin_ros2_definition(type), type, "bag.mcap");
  const detail::CdrTranscoder transcoder(def, "bag.mcap");
  std::vector<std::uint8_t> ros1;
  const auto pose = [&](std::int64_t ns) {
    transcoder.transcode(testing_support::ros2::pose_stamped(ns, Eigen::Vector3d(1, 2, 3),
                                                             Eigen::Quaterniond::Identity(), false),
                         ros1, "message 3");
    return decode_pose_stamped(ros1, "bag.mcap", "message 3");
  };
  EXPECT_EQ(pose(1'700'000'000'123'456'789).stamp_ns, 1'700'000'000'123'456'789);
  expect_input_error([&] { pose(-1'000'000'000); },
                     "bag.mcap: message 3, byte 4: time.sec 4294967295 (-1 as ROS 2's int32)");
}

TEST(RosTimeHostile, NanosecondsOfASecondOrMoreAreAnError) {
  std::vector<std::uint8_t> bytes;
  push_le<std::uint32_t>(bytes, 0);              // seq
  push_le<std::uint32_t>(bytes, 1'700'000'000);  // sec
  push_le<std::uint32_t>(bytes, 1'000'000'000);  // nsec
  push_le<std::uint32_t>(bytes, 0);              // frame_id
  for (int i = 0; i < 7; ++i) push_le<double>(bytes, 0.0);
  expect_input_error([&] { decode_pose_stamped(bytes, "x.bag", "message 0"); },
                     "time.nsec 1000000000 is not below one second");
}

const std::string kHeaderAndPoint =
    kSeparator + "MSG: std_msgs/Header\nuint32 seq\ntime stamp\nstring frame_id\n" + kSeparator +
    "MSG: pkg/P\nfloat32 x\nfloat32 y\nfloat32 z\n";

/// A CustomMsg whose `tree` field is a 16-level tree of 10 fields a level, of an empty type at
/// the leaves: 10^15 uses of types that a sizing done per use visited one by one.
std::string custom_msg_with_tree() {
  std::string text = "Header header\nT0 tree\nP[] points\n" + kHeaderAndPoint;
  for (int level = 0; level < 15; ++level) {
    text += kSeparator + "MSG: pkg/T" + std::to_string(level) + "\n";
    const std::string child = level == 14 ? "E" : "T" + std::to_string(level + 1);
    for (int i = 0; i < 10; ++i) text += child + " f" + std::to_string(i) + "\n";
  }
  return text + kSeparator + "MSG: pkg/E\n";
}

TEST(CustomMsgHostile, AWideDeepTypeTreeIsSizedOncePerType) {
  const CustomMsgDecoder decoder(custom_msg_with_tree(), "pkg/Cloud", "x.bag");
  std::vector<std::uint8_t> bytes;
  push_le<std::uint32_t>(bytes, 0);              // seq
  push_le<std::uint32_t>(bytes, 1'700'000'000);  // stamp
  push_le<std::uint32_t>(bytes, 5);
  push_le<std::uint32_t>(bytes, 0);  // frame_id; the tree takes no byte
  push_le<std::uint32_t>(bytes, 1);  // one point
  for (const float v : {1.5f, 2.5f, 3.5f}) push_le(bytes, v);
  const CloudMessage cloud = decoder.decode(bytes, "message 0");
  ASSERT_EQ(cloud.scan.size(), 1u);
  EXPECT_EQ(cloud.scan.start_ns, 1'700'000'000'000'000'005);
  EXPECT_EQ(cloud.scan.z[0], 3.5f);
}

TEST(CustomMsgHostile, TypesSizedBeforeStillCountTowardsTheDepthLimit) {
  const std::string text = "Header header\nP[] points\n" + chain_definition(1000) + kHeaderAndPoint;
  expect_input_error([&] { CustomMsgDecoder(text, "pkg/Cloud", "x.bag"); },
                     "x.bag: message definition: types nest deeper than 16");
}

TEST(CustomMsgHostile, ATypeThatContainsItselfIsNamed) {
  const std::string text = "Header header\nP[] points\nA a\n" + kHeaderAndPoint + kSeparator +
                           "MSG: pkg/A\nB b\n" + kSeparator + "MSG: pkg/B\nA a\nB[] more\n";
  expect_input_error([&] { CustomMsgDecoder(text, "pkg/Cloud", "x.bag"); },
                     "type 'pkg/A' contains itself");
}

}  // namespace
}  // namespace uavtrack
