// ROS 2 MCAP bags (the MCAP reader: records, chunks with zstd / lz4, summary and chunk indexes
// or the linear scan; then CDR transcoding and the shared message mapping) into the real import
// back end. As fuzz_bag: the input's size picks the options (re-cut, --lidar-topic, --gt-topic).
#include "fuzz_support.hpp"

UAVTRACK_FUZZ_TARGET(mcap) {
  using namespace uavtrack;
  const auto bag = fuzz::scratch_dir() / "input.mcap";
  fuzz::write_file(bag, fuzz::as_text(data, size));
  const BagImportOptions options = fuzz::bag_options(size);
  return fuzz::guarded(
      [&] { (void)import_rosbag2(bag, fuzz::scratch_dir() / "imported", options); });
}
