// ROS 1 message definitions as bags store them (gendeps --cat): the main type's fields, then
// each embedded type after a line of '=' and a "MSG: pkg/Type" line.
#include <array>
#include <cctype>
#include <charconv>

#include "text_file.hpp"
#include "uavtrack/core/error.hpp"
#include "uavtrack/io/ros_messages.hpp"

namespace uavtrack {
namespace {

constexpr std::array<std::string_view, 16> kBuiltins = {
    "bool",   "int8",    "uint8",   "int16",  "uint16", "int32",    "uint32", "int64",
    "uint64", "float32", "float64", "string", "time",   "duration", "byte",   "char"};

bool is_builtin(std::string_view type) {
  for (std::string_view b : kBuiltins)
    if (b == type) return true;
  return false;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

bool is_name(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '/') return false;
  return true;
}

std::string_view package_of(std::string_view type) {
  const std::size_t slash = type.find('/');
  return slash == std::string_view::npos ? std::string_view{} : type.substr(0, slash);
}

std::string resolve(std::string_view type, std::string_view package) {
  if (is_builtin(type) || type.find('/') != std::string_view::npos) return std::string(type);
  if (type == "Header") return "std_msgs/Header";
  return std::string(package) + "/" + std::string(type);
}

bool is_separator(std::string_view line) {
  return line.size() >= 3 && line.find_first_not_of('=') == std::string_view::npos;
}

std::string_view short_type_name(std::string_view name) {
  const std::size_t slash = name.rfind('/');
  return slash == std::string_view::npos ? name : name.substr(slash + 1);
}

}  // namespace

const MsgType* MsgDefinition::find(std::string_view name) const {
  if (const auto it = by_name.find(name); it != by_name.end()) return &types[it->second];
  // Some writers name embedded types without their package; match on the short name then.
  if (const auto it = by_short_name.find(short_type_name(name)); it != by_short_name.end())
    return &types[it->second];
  return nullptr;
}

MsgDefinition parse_msg_definition(std::string_view text, std::string_view datatype,
                                   const std::filesystem::path& source) {
  MsgDefinition def;
  def.types.push_back({std::string(datatype), {}});
  bool expect_msg_line = false;
  for_each_line(text, [&](std::string_view raw, std::size_t line_no) {
    auto fail = [&](const std::string& what) {
      throw InputError(source, "message definition " + at_line(line_no), what);
    };
    std::string_view line = trim(raw);
    if (is_separator(line)) {
      expect_msg_line = true;
      return;
    }
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = trim(line.substr(0, hash));
    if (line.empty()) return;
    if (expect_msg_line) {
      if (!line.starts_with("MSG:")) fail("expected 'MSG: pkg/Type' after a separator");
      const std::string_view name = trim(line.substr(4));
      if (!is_name(name)) fail("bad type name '" + std::string(name) + "'");
      def.types.push_back({std::string(name), {}});
      expect_msg_line = false;
      return;
    }
    const std::size_t space = line.find_first_of(" \t");
    if (space == std::string_view::npos) fail("expected 'type name'");
    std::string_view type = line.substr(0, space);
    std::string_view name = trim(line.substr(space));
    if (name.find('=') != std::string_view::npos) return;  // a constant: not serialized
    if (name.find_first_of(" \t") != std::string_view::npos) fail("expected 'type name'");
    MsgField field;
    if (const std::size_t bracket = type.find('['); bracket != std::string_view::npos) {
      if (type.back() != ']') fail("bad array type '" + std::string(type) + "'");
      const std::string_view length = type.substr(bracket + 1, type.size() - bracket - 2);
      field.array = 0;
      if (!length.empty()) {
        const auto [end, ec] =
            std::from_chars(length.data(), length.data() + length.size(), field.array);
        if (ec != std::errc{} || end != length.data() + length.size() || field.array <= 0 ||
            field.array > (1L << 30))
          fail("bad array length '" + std::string(length) + "'");
      }
      type = type.substr(0, bracket);
    }
    if (!is_name(type) || !is_name(name)) fail("bad field '" + std::string(line) + "'");
    field.type = resolve(type, package_of(def.types.back().name));
    field.name = std::string(name);
    def.types.back().fields.push_back(std::move(field));
  });
  for (std::size_t i = 0; i < def.types.size(); ++i) {
    def.by_name.try_emplace(def.types[i].name, i);
    def.by_short_name.try_emplace(std::string(short_type_name(def.types[i].name)), i);
  }
  return def;
}

}  // namespace uavtrack
