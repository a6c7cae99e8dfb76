#pragma once
// Packed point records described by named, typed fields: what PointCloud2 messages and PCD files
// have in common. Both importers map the same names to PointRecord, so a cloud converted from
// one to the other imports identically.
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "uavtrack/io/scan.hpp"

namespace uavtrack::detail {

enum class Scalar : std::uint8_t { i8, u8, i16, u16, i32, u32, i64, u64, f32, f64 };

std::size_t scalar_size(Scalar type);
bool is_integer(Scalar type);
/// A ROS message field's primitive type ("uint8", "float32", ...; bool, byte and char as bytes).
std::optional<Scalar> ros_scalar(std::string_view type);

/// Calls `f(T{})` with the C++ type of `type`: the one place that maps Scalar to a type.
template <class F>
decltype(auto) visit_scalar(Scalar type, F&& f) {
  switch (type) {
    case Scalar::i8:
      return f(std::int8_t{});
    case Scalar::u8:
      return f(std::uint8_t{});
    case Scalar::i16:
      return f(std::int16_t{});
    case Scalar::u16:
      return f(std::uint16_t{});
    case Scalar::i32:
      return f(std::int32_t{});
    case Scalar::u32:
      return f(std::uint32_t{});
    case Scalar::i64:
      return f(std::int64_t{});
    case Scalar::u64:
      return f(std::uint64_t{});
    case Scalar::f32:
      return f(float{});
    case Scalar::f64:
      break;
  }
  return f(double{});
}

inline double read_scalar(Scalar type, const std::uint8_t* p) {
  return visit_scalar(type, [p]<class T>(T) {
    T v;
    std::memcpy(&v, p, sizeof v);
    return static_cast<double>(v);
  });
}

/// Integer fields read exactly (a double would round 64-bit nanosecond times); 0 for floats.
/// u64 wraps above 2^63: rejected later as a span.
inline std::int64_t read_integer(Scalar type, const std::uint8_t* p) {
  return visit_scalar(type, [p]<class T>(T) -> std::int64_t {
    if constexpr (std::is_floating_point_v<T>) {
      return 0;
    } else {
      T v;
      std::memcpy(&v, p, sizeof v);
      return static_cast<std::int64_t>(v);
    }
  });
}

struct FieldSlot {
  Scalar type = Scalar::f32;
  std::uint32_t offset = 0;
};

/// Where the fields a scan needs sit in one record. x, y and z are required.
struct PointLayout {
  std::uint32_t stride = 0;
  FieldSlot x, y, z;
  std::optional<FieldSlot> intensity;  // float 0..255 (PCL) or integer: rounded into reflectivity
  std::optional<FieldSlot> reflectivity;
  std::optional<FieldSlot> tag;
  std::optional<FieldSlot> line;  // "line" (Livox) or "ring" (Velodyne, Ouster)
  std::optional<FieldSlot> time;  // integer: ns; floating: s; relative to the frame's stamp
};

struct NamedField {
  std::string name;
  Scalar type;
  std::uint32_t offset;
};

/// Maps field names to a layout; nullopt-free: throws InputError(source, where, ...) when x, y
/// or z is missing or a field does not fit in `stride`.
PointLayout map_point_fields(const std::vector<NamedField>& fields, std::uint32_t stride,
                             const std::filesystem::path& source, const std::string& where);

/// Decodes `count` records into a frame starting at `stamp_ns`. Per-point times may be negative
/// (Velodyne stamps the end of a sweep): the frame then starts at its earliest point. Without a
/// time field, point i is at i * step_ns (CustomMsg's older "timestep" layout). Points
/// with a non-finite coordinate are dropped (PCL's "no return"); coordinates beyond
/// kMaxCoordinateM are an InputError.
struct DecodedFrame {
  ScanBuffer scan;
  std::size_t dropped_non_finite = 0;
};
DecodedFrame decode_records(const PointLayout& layout, const std::uint8_t* data, std::size_t count,
                            std::int64_t stamp_ns, const std::filesystem::path& source,
                            const std::string& where, std::int64_t step_ns = 0);

/// Builds the scan from points and their times relative to `stamp_ns` (shared with CustomMsg).
class FrameAssembler {
 public:
  FrameAssembler(std::int64_t stamp_ns, std::size_t expected);
  void add(const PointRecord& p, std::int64_t relative_ns);
  DecodedFrame finish(const std::filesystem::path& source, const std::string& where);
  std::size_t dropped = 0;

 private:
  std::int64_t stamp_ns_;
  std::vector<PointRecord> points_;
  std::vector<std::int64_t> times_;
};

std::uint8_t to_byte(double value);  // clamped, rounded; NaN -> 0

}  // namespace uavtrack::detail
