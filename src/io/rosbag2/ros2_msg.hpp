#pragma once
// ROS 2 message definitions ("ros2msg": the main type's .msg text, then each embedded type after
// a line of '=' and "MSG: pkg/Type", as rosbag2 stores them in MCAP schemas) and CDR, read by
// turning both into their ROS 1 equivalents so that the ROS 1 decoders map the messages.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "uavtrack/io/ros_messages.hpp"

namespace uavtrack::detail {

/// "pkg/msg/Type" -> "pkg/Type" (the ROS 1 spelling the decoders and topic choice use).
std::string ros1_type_name(std::string_view ros2_type);

/// The built-in ros2msg text of a type the importer maps ("sensor_msgs/msg/PointCloud2", ...),
/// for storage that carries only type names (SQLite); empty for any other type.
std::string_view builtin_ros2_definition(std::string_view ros1_type);

/// Parses ros2msg text (field defaults and bounds dropped: they do not change the wire format).
MsgDefinition parse_ros2_definition(std::string_view text, std::string_view ros1_type,
                                    const std::filesystem::path& source);

/// InputError(source, "message definition", ...) naming the first field of `wanted` (a built-in
/// definition) that `got` lacks or types differently: the fixed-layout decoders need it exactly.
void check_conforms(const MsgDefinition& got, const MsgDefinition& wanted,
                    const std::filesystem::path& source);

/// One ROS 2 type compiled for transcoding CDR (XCDR1, either endianness) to ROS 1 bytes.
class CdrTranscoder {
 public:
  /// InputError for a definition that uses what ROS 1 has no equivalent for (wstring) or that
  /// nests too deep or refers to undefined types.
  CdrTranscoder(const MsgDefinition& definition, const std::filesystem::path& source);
  ~CdrTranscoder();
  CdrTranscoder(CdrTranscoder&&) noexcept;
  CdrTranscoder& operator=(CdrTranscoder&&) noexcept;

  /// The definition in ROS 1 text: builtin_interfaces/Time as time, std_msgs/Header with seq.
  const std::string& ros1_definition() const;

  /// Appends the ROS 1 encoding of one CDR message (with its 4-byte encapsulation header) to
  /// `out` (cleared first). InputError(source, where + byte offset, ...) on malformed bytes.
  void transcode(std::span<const std::uint8_t> cdr, std::vector<std::uint8_t>& out,
                 const std::string& where) const;

  struct Plan;  // compiled types (cdr.cpp)

 private:
  std::unique_ptr<Plan> plan_;
};

}  // namespace uavtrack::detail
