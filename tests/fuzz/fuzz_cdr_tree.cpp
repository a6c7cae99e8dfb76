// CDR against ROS 2 definitions by structure (msg_tree.hpp): a CustomMsg with random type graphs
// or deep and wide type trees, a CDR message written by walking it, transcoded to ROS 1 and
// decoded by the ROS 1 definition the transcoder gives (every element takes a byte, so counts
// are bounded; the depth is checked on every path, so the recursion is bounded).
#include "fuzz_support.hpp"
#include "msg_tree.hpp"
#include "ros2_msg.hpp"

UAVTRACK_FUZZ_TARGET(cdr_tree) {
  using namespace uavtrack;
  fuzz::Choices choices(data, size);
  const std::string definition = fuzz::generated_definition(choices, true);
  return fuzz::guarded([&] {
    const MsgDefinition def = detail::parse_ros2_definition(definition, "pkg/Cloud", "fuzz.mcap");
    const detail::CdrTranscoder transcoder(def, "fuzz.mcap");
    const std::vector<std::uint8_t> cdr = fuzz::MessageWriter(choices, def, true).write();
    std::vector<std::uint8_t> ros1;
    transcoder.transcode(cdr, ros1, "message 0");
    const CustomMsgDecoder decoder(transcoder.ros1_definition(), "pkg/Cloud", "fuzz.mcap");
    fuzz::check_stamp(decoder.decode(ros1, "message 0"));
  });
}
