// CDR messages by a ROS 2 definition: the input is "<ros2msg text>\0<CDR bytes>", parsed as a
// livox_ros_driver2 CustomMsg, transcoded to ROS 1 bytes and decoded, so the ros2msg parser, the
// CDR transcoder and the CustomMsg decoder it feeds are fuzzed together.
#include "fuzz_support.hpp"
#include "ros2_msg.hpp"

UAVTRACK_FUZZ_TARGET(cdr) {
  using namespace uavtrack;
  const auto [definition, message] = fuzz::split_at_nul(fuzz::as_text(data, size));
  return fuzz::guarded([&, definition = definition, message = message] {
    const MsgDefinition def =
        detail::parse_ros2_definition(definition, "livox_ros_driver2/CustomMsg", "fuzz.mcap");
    const detail::CdrTranscoder transcoder(def, "fuzz.mcap");
    std::vector<std::uint8_t> ros1;
    transcoder.transcode({reinterpret_cast<const std::uint8_t*>(message.data()), message.size()},
                         ros1, "message 0");
    const CustomMsgDecoder decoder(transcoder.ros1_definition(), "livox_ros_driver2/CustomMsg",
                                   "fuzz.mcap");
    fuzz::check_stamp(decoder.decode(ros1, "message 0"));
  });
}
