#pragma once
// Pieces of the ROS 1 wire format shared by the message decoders.
#include <cstdint>

#include "byte_reader.hpp"

namespace uavtrack::detail {

/// A ROS time (uint32 sec, uint32 nsec) in nanoseconds.
inline std::int64_t read_ros_time(ByteReader& in) {
  const auto sec = in.read<std::uint32_t>("time.sec");
  const auto nsec = in.read<std::uint32_t>("time.nsec");
  return static_cast<std::int64_t>(sec) * 1'000'000'000 + nsec;
}

/// std_msgs/Header (seq, stamp, frame_id): the stamp.
inline std::int64_t read_ros_header(ByteReader& in) {
  in.read<std::uint32_t>("header.seq");
  const std::int64_t stamp = read_ros_time(in);
  in.string("header.frame_id");
  return stamp;
}

}  // namespace uavtrack::detail
