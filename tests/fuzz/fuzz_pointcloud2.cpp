// sensor_msgs/PointCloud2, PoseStamped and Odometry from raw message bytes.
#include "fuzz_support.hpp"
#include "uavtrack/io/ros_messages.hpp"

UAVTRACK_FUZZ_TARGET(pointcloud2) {
  using namespace uavtrack;
  const std::span<const std::uint8_t> bytes(data, size);
  fuzz::guarded([&] { (void)decode_pointcloud2(bytes, "fuzz.bag", "message 0"); });
  fuzz::guarded([&] { (void)decode_pose_stamped(bytes, "fuzz.bag", "message 0"); });
  return fuzz::guarded([&] { (void)decode_odometry(bytes, "fuzz.bag", "message 0"); });
}
