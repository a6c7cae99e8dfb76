// livox_ros_driver/CustomMsg decoded by its stored definition (see ros_messages.hpp).
#include <algorithm>
#include <optional>

#include "byte_reader.hpp"
#include "point_fields.hpp"
#include "ros_wire.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/ros_messages.hpp"

namespace uavtrack {
namespace {

using detail::ByteReader;
using detail::Scalar;

constexpr int kMaxDepth = 16;
constexpr std::size_t kMaxFixedBytes = std::size_t{1} << 32;

bool is_time(std::string_view type) {
  return type == "time" || type == "duration";
}

/// Sizes of types in one definition. Recursive (malicious) definitions end at kMaxDepth.
class TypeSizes {
 public:
  TypeSizes(const MsgDefinition& def, const std::filesystem::path& source)
      : def_(def), source_(source) {}

  const MsgType& type(const std::string& name) const {
    const MsgType* t = def_.find(name);
    if (!t) fail("type '" + name + "' is used but not defined");
    return *t;
  }

  /// Bytes of one element of `type`, or nullopt when variable-size.
  std::optional<std::size_t> element_size(const std::string& type_name, int depth = 0) const {
    if (depth > kMaxDepth) fail("types nest deeper than " + std::to_string(kMaxDepth));
    if (auto s = detail::ros_scalar(type_name)) return detail::scalar_size(*s);
    if (is_time(type_name)) return 8;
    if (type_name == "string") return std::nullopt;
    std::size_t total = 0;
    for (const MsgField& f : type(type_name).fields) {
      auto s = field_size(f, depth + 1);
      if (!s) return std::nullopt;
      total += *s;
      if (total > kMaxFixedBytes) fail("type '" + type_name + "' is implausibly large");
    }
    return total;
  }

  std::optional<std::size_t> field_size(const MsgField& f, int depth = 0) const {
    if (f.array == 0) return std::nullopt;
    auto s = element_size(f.type, depth);
    if (!s) return std::nullopt;
    const std::size_t n = f.array < 0 ? 1 : static_cast<std::size_t>(f.array);
    if (*s > 0 && n > kMaxFixedBytes / *s) fail("field '" + f.name + "' is implausibly large");
    return *s * n;
  }

  /// Least bytes one element takes (a variable-length part takes at least its 4-byte length),
  /// so a count can be checked against the bytes left before looping over it.
  std::size_t min_element_size(const std::string& type_name, int depth = 0) const {
    if (auto s = element_size(type_name, depth)) return *s;
    if (type_name == "string") return 4;
    std::size_t total = 0;
    for (const MsgField& f : type(type_name).fields)
      total += f.array == 0 ? 4
                            : min_element_size(f.type, depth + 1) *
                                  static_cast<std::size_t>(f.array < 0 ? 1 : f.array);
    return total;
  }

  void skip_field(ByteReader& in, const MsgField& f, int depth = 0) const {
    if (auto s = field_size(f, depth)) return in.skip(*s, f.name.c_str());
    const std::size_t n =
        f.array == 0
            ? in.count(std::max<std::size_t>(1, min_element_size(f.type, depth)), f.name.c_str())
            : static_cast<std::size_t>(f.array < 0 ? 1 : f.array);
    for (std::size_t i = 0; i < n; ++i) skip_element(in, f.type, depth);
  }

  void skip_element(ByteReader& in, const std::string& type_name, int depth) const {
    if (depth > kMaxDepth) fail("types nest deeper than " + std::to_string(kMaxDepth));
    if (auto s = element_size(type_name, depth)) return in.skip(*s, type_name.c_str());
    if (type_name == "string") {
      in.string("string");
      return;
    }
    for (const MsgField& f : type(type_name).fields) skip_field(in, f, depth + 1);
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, "message definition", what);
  }

 private:
  const MsgDefinition& def_;
  const std::filesystem::path& source_;
};

enum class Role { skip, header, timebase, timestep, points };

}  // namespace

struct CustomMsgDecoder::Plan {
  MsgDefinition def;
  std::vector<std::pair<const MsgField*, Role>> steps;
  detail::PointLayout point;
  long fixed_points = -1;  // the point array's fixed length, or -1 when variable
  Scalar timebase_type = Scalar::u64;
  Scalar timestep_type = Scalar::u32;
  bool has_header = false, has_timebase = false;
};

CustomMsgDecoder::CustomMsgDecoder(std::string_view definition, std::string_view datatype,
                                   const std::filesystem::path& source)
    : plan_(std::make_unique<Plan>()), source_(source) {
  Plan& plan = *plan_;
  plan.def = parse_msg_definition(definition, datatype, source);
  const TypeSizes sizes(plan.def, source_);
  bool has_points = false;
  for (const MsgField& f : plan.def.types.front().fields) {
    Role role = Role::skip;
    if (f.name == "header" && f.array < 0 && f.type.ends_with("/Header")) {
      role = Role::header;
      plan.has_header = true;
    } else if ((f.name == "timebase" || f.name == "timestep") && f.array < 0) {
      const auto s = detail::ros_scalar(f.type);
      if (!s || !detail::is_integer(*s)) sizes.fail("'" + f.name + "' is not an integer");
      role = f.name == "timebase" ? Role::timebase : Role::timestep;
      (role == Role::timebase ? plan.timebase_type : plan.timestep_type) = *s;
      plan.has_timebase |= role == Role::timebase;
    } else if (f.name == "points" && f.array >= 0 && !has_points) {
      if (detail::ros_scalar(f.type) || is_time(f.type) || f.type == "string")
        sizes.fail("'points' is an array of " + f.type + ", not of a point type");
      const MsgType& point = sizes.type(f.type);
      std::vector<detail::NamedField> named;
      std::size_t offset = 0;
      for (const MsgField& pf : point.fields) {
        const auto s = sizes.field_size(pf);
        if (!s) sizes.fail("point field '" + pf.name + "' is not of fixed size");
        if (const auto scalar = detail::ros_scalar(pf.type); scalar && pf.array < 0)
          named.push_back({pf.name, *scalar, static_cast<std::uint32_t>(offset)});
        offset += *s;
      }
      if (offset == 0 || offset > kMaxFixedBytes) sizes.fail("point type has no usable size");
      plan.point = detail::map_point_fields(named, static_cast<std::uint32_t>(offset), source_,
                                            "message definition, type " + point.name);
      plan.fixed_points = f.array > 0 ? f.array : -1;
      role = Role::points;
      has_points = true;
    }
    if (role == Role::skip) sizes.field_size(f);  // validates nesting and that types exist
    plan.steps.emplace_back(&f, role);
  }
  if (!has_points) sizes.fail("no 'points' array");
  if (!plan.has_header && !plan.has_timebase) sizes.fail("neither a header stamp nor a timebase");
}

CustomMsgDecoder::~CustomMsgDecoder() = default;
CustomMsgDecoder::CustomMsgDecoder(CustomMsgDecoder&&) noexcept = default;
CustomMsgDecoder& CustomMsgDecoder::operator=(CustomMsgDecoder&&) noexcept = default;

CloudMessage CustomMsgDecoder::decode(std::span<const std::uint8_t> bytes,
                                      const std::string& where) const {
  const Plan& plan = *plan_;
  const TypeSizes sizes(plan.def, source_);
  ByteReader in(bytes, source_, where);
  std::int64_t stamp_ns = 0, timebase_ns = 0, step_ns = 0;
  const std::uint8_t* points = nullptr;
  std::size_t point_count = 0;
  for (const auto& [field, role] : plan.steps) {
    switch (role) {
      case Role::skip:
        sizes.skip_field(in, *field);
        break;
      case Role::header: {
        for (const MsgField& hf : sizes.type(field->type).fields) {
          if (hf.name == "stamp" && hf.type == "time" && hf.array < 0)
            stamp_ns = detail::read_ros_time(in);
          else
            sizes.skip_field(in, hf);
        }
        break;
      }
      case Role::timebase:
      case Role::timestep: {
        const Scalar type = role == Role::timebase ? plan.timebase_type : plan.timestep_type;
        const std::size_t n = detail::scalar_size(type);
        const std::int64_t v = detail::read_integer(type, in.take(n, field->name.c_str()));
        (role == Role::timebase ? timebase_ns : step_ns) = v;
        break;
      }
      case Role::points: {
        point_count = plan.fixed_points > 0 ? static_cast<std::size_t>(plan.fixed_points)
                                            : in.count(plan.point.stride, "points");
        points = in.take(point_count * plan.point.stride, "points");
        break;
      }
    }
  }
  const std::int64_t frame_ns = plan.has_header ? stamp_ns : timebase_ns;
  detail::DecodedFrame frame = detail::decode_records(
      plan.point, points, point_count, frame_ns, source_, where, plan.point.time ? 0 : step_ns);
  return {std::move(frame.scan), frame.dropped_non_finite};
}

}  // namespace uavtrack
