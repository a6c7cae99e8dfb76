#pragma once
// Structure-aware inputs for the ROS message harnesses: the fuzz bytes are read as choices that
// build a message definition (a CustomMsg whose extra types form random graphs, or trees of up
// to 40 levels and 12 fields a level, with cycles, undefined types, empty types, sequences and
// fixed arrays up to 2^30) and then a message written by walking that definition (ROS 1 or CDR),
// with a count now and then a lie. Random bytes thus reach the sizing, depth checks and skipping
// of definitions that parse, instead of stopping at the text parser.
#include <cstdint>
#include <string>
#include <vector>

#include "point_fields.hpp"
#include "uavtrack/io/ros_messages.hpp"

namespace uavtrack::fuzz {

/// The fuzz input read as a stream of choices (zeros once it runs out).
class Choices {
 public:
  Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  unsigned below(unsigned n) { return n == 0 ? 0 : byte() % n; }
  bool done() const { return pos_ >= size_; }

 private:
  const std::uint8_t* data_;
  std::size_t size_, pos_ = 0;
};

inline const char* const kSeparator =
    "================================================================================\n";

inline std::string array_suffix(Choices& c) {
  switch (c.below(6)) {
    case 3:
      return "[]";
    case 4:
      return "[" + std::to_string(1 + c.below(4)) + "]";
    case 5:
      return "[" + std::to_string(1L << c.below(31)) + "]";
    default:
      return "";
  }
}

/// The fields of type `i` of `types`: a tree level (`width` fields of the next type) or random.
inline std::string type_fields(Choices& c, bool ros2, unsigned i, unsigned types, unsigned width) {
  static const char* const kScalars[] = {"uint8", "int32", "float32", "float64", "uint64", "bool"};
  std::string text;
  const unsigned fields = width > 0 ? width : c.below(6);
  for (unsigned k = 0; k < fields; ++k) {
    std::string type;
    const unsigned kind = width > 0 ? 6 : c.below(10);
    if (kind < 4) {
      type = kScalars[c.below(6)];
    } else if (kind == 4) {
      type = "string";
    } else if (kind == 5) {
      type = ros2 ? "builtin_interfaces/Time" : "time";
    } else if (kind == 9) {
      type = "std_msgs/Header";
    } else {  // mostly deeper; sometimes back up (a cycle), or past the last (undefined)
      const unsigned j = width > 0         ? i + 1
                         : c.below(4) == 0 ? c.below(types)
                                           : i + 1 + c.below(types - i);
      type = "pkg/T" + std::to_string(j);
    }
    text += type + (width > 0 ? "" : array_suffix(c)) + " f" + std::to_string(k) + "\n";
  }
  return text;
}

/// A CustomMsg definition (main type pkg/Cloud) drawn from `c`, in ROS 1 or ROS 2 (ros2msg) text.
inline std::string generated_definition(Choices& c, bool ros2) {
  const bool tree = c.below(3) == 0;
  const unsigned types = tree ? 2 + c.below(40) : 1 + c.below(12);
  const unsigned width = tree ? 1 + c.below(12) : 0;
  std::string text = "std_msgs/Header header\nuint64 timebase\npkg/T0 extra\n" +
                     type_fields(c, ros2, 0, types, 0) + "pkg/P[] points\n";
  text +=
      std::string(kSeparator) + "MSG: pkg/P\nuint32 offset_time\nfloat32 x\nfloat32 y\nfloat32 z\n";
  if (c.below(4) == 0) text += "uint8 reflectivity\n";
  for (unsigned i = 0; i < types; ++i)
    text += std::string(kSeparator) + "MSG: pkg/T" + std::to_string(i) + "\n" +
            (tree && i + 1 == types ? "" : type_fields(c, ros2, i, types, width));
  text += std::string(kSeparator) + "MSG: std_msgs/Header\n";
  if (!ros2) return text + "uint32 seq\ntime stamp\nstring frame_id\n";
  return text + "builtin_interfaces/Time stamp\nstring frame_id\n" + kSeparator +
         "MSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n";
}

/// A message of a parsed definition, written by walking it: ROS 1 (packed, Header with seq) or
/// CDR (encapsulation 00 01, aligned, strings with their NUL, an empty type one byte). Counts
/// are small, but now and then 2^32 - 1; the walk stops at 24 levels, 64 KiB or 2^16 values (a
/// tree of empty types writes no byte for its 10^15 values).
class MessageWriter {
 public:
  MessageWriter(Choices& c, const MsgDefinition& def, bool cdr) : c_(c), def_(def), cdr_(cdr) {
    if (cdr_) out_ = {0, 1, 0, 0};
  }

  std::vector<std::uint8_t> write() {
    value(def_.types.front().name, 0);
    return std::move(out_);
  }

 private:
  Choices& c_;
  const MsgDefinition& def_;
  bool cdr_;
  std::vector<std::uint8_t> out_;
  std::size_t values_left_ = 1u << 16;

  void align(std::size_t n) {
    while (cdr_ && (out_.size() - 4) % n != 0) out_.push_back(0);
  }
  void bytes(std::size_t n) {
    align(n);
    for (std::size_t i = 0; i < n; ++i) out_.push_back(c_.byte());
  }
  void u32(std::uint32_t v) {
    align(4);
    for (int i = 0; i < 4; ++i) out_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  std::uint32_t count() {
    const std::uint32_t n = c_.below(32) == 0 ? 0xffffffffu : c_.below(5);
    u32(n);
    return n;
  }
  void string() {
    const std::uint32_t n = c_.below(6);
    u32(cdr_ ? n + 1 : n);
    for (std::uint32_t i = 0; i < n; ++i) out_.push_back('a');
    if (cdr_) out_.push_back(0);
  }

  void value(const std::string& type, int depth) {
    if (depth > 24 || out_.size() > (1u << 16) || values_left_ == 0) return;
    --values_left_;
    if (const auto s = detail::ros_scalar(type)) return bytes(detail::scalar_size(*s));
    if (type == "string") return string();
    if (type == "time" || type == "duration") {
      u32(c_.below(3) == 0 ? 0xffffffffu : 1'700'000'000u);
      return u32(c_.below(3) == 0 ? 1'000'000'000u : 5);
    }
    const MsgType* t = def_.find(type);
    if (!t) return;
    if (!cdr_ && t->name == "std_msgs/Header") u32(0);
    if (cdr_ && t->fields.empty()) out_.push_back(0);
    for (const MsgField& f : t->fields) {
      const std::uint32_t n = f.array < 0   ? 1
                              : f.array > 0 ? static_cast<std::uint32_t>(f.array)
                                            : count();
      for (std::uint32_t i = 0; i < n && i < 64; ++i) value(f.type, depth + 1);
    }
  }
};

}  // namespace uavtrack::fuzz
