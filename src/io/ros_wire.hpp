#pragma once
// Pieces of the ROS 1 wire format shared by the message decoders.
#include <cstdint>
#include <limits>
#include <string>

#include "byte_reader.hpp"

namespace uavtrack::detail {

/// A ROS time (uint32 sec, uint32 nsec) in nanoseconds. ROS 2's Time.sec is an int32 (the
/// transcoder copies its bits), so a second count past 2^31 - 1 is a negative ROS 2 stamp, or a
/// ROS 1 one after 2038-01-19: either way not a recording's time, and an error rather than a
/// recording that starts in 2106. Nanoseconds must be below one second.
inline std::int64_t read_ros_time(ByteReader& in) {
  const std::size_t at = in.offset();
  const auto sec = in.read<std::uint32_t>("time.sec");
  const auto nsec = in.read<std::uint32_t>("time.nsec");
  if (sec > std::numeric_limits<std::int32_t>::max())
    in.fail_at(at, "time.sec " + std::to_string(sec) + " (" +
                       std::to_string(static_cast<std::int32_t>(sec)) +
                       " as ROS 2's int32) is not a time after 1970 and before 2038");
  if (nsec >= 1'000'000'000)
    in.fail_at(at, "time.nsec " + std::to_string(nsec) + " is not below one second");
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
