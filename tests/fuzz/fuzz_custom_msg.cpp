// livox_ros_driver/CustomMsg by definition: the input is "<definition text>\0<message bytes>",
// so both the definition parser and the decoder it compiles are fuzzed.
#include "fuzz_support.hpp"
#include "uavtrack/io/ros_messages.hpp"

UAVTRACK_FUZZ_TARGET(custom_msg) {
  using namespace uavtrack;
  const auto [definition, message] = fuzz::split_at_nul(fuzz::as_text(data, size));
  return fuzz::guarded([&, definition = definition, message = message] {
    const CustomMsgDecoder decoder(definition, "livox_ros_driver/CustomMsg", "fuzz.bag");
    fuzz::check_stamp(decoder.decode(
        {reinterpret_cast<const std::uint8_t*>(message.data()), message.size()}, "message 0"));
  });
}
