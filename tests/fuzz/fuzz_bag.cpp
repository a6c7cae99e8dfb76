// ROS 1 bags (rosbag's container, topic selection, the message decoders) into the real import
// back end. The input is the .bag file; its size's low bits pick the options (re-cut into 10 ms
// scans, --lidar-topic, --gt-topic), so a mutation that changes the size reaches every choice.
#include "fuzz_support.hpp"

UAVTRACK_FUZZ_TARGET(bag) {
  using namespace uavtrack;
  const auto bag = fuzz::scratch_dir() / "input.bag";
  fuzz::write_file(bag, fuzz::as_text(data, size));
  const BagImportOptions options = fuzz::bag_options(size);
  return fuzz::guarded([&] { (void)import_bag(bag, fuzz::scratch_dir() / "imported", options); });
}
