// ROS 1 message definitions by structure (msg_tree.hpp): a CustomMsg with random type graphs or
// deep and wide type trees, and a message written by walking it, through CustomMsgDecoder (the
// sizing of every type once, the depth checks on every path, the skipping of unused fields).
#include "fuzz_support.hpp"
#include "msg_tree.hpp"

UAVTRACK_FUZZ_TARGET(msg_tree) {
  using namespace uavtrack;
  fuzz::Choices choices(data, size);
  const std::string definition = fuzz::generated_definition(choices, false);
  return fuzz::guarded([&] {
    const CustomMsgDecoder decoder(definition, "pkg/Cloud", "fuzz.bag");
    const MsgDefinition def = parse_msg_definition(definition, "pkg/Cloud", "fuzz.bag");
    const std::vector<std::uint8_t> message = fuzz::MessageWriter(choices, def, false).write();
    fuzz::check_stamp(decoder.decode(message, "message 0"));
  });
}
