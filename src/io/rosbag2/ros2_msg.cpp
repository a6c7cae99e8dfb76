// ros2msg text into the ROS 1 definition model, and the conformance check of standard types.
#include "ros2_msg.hpp"

#include <cctype>

#include "text_file.hpp"
#include "uavtrack/core/error.hpp"

namespace uavtrack::detail {
namespace {

constexpr int kMaxDepth = 16;

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

/// "string<=8" -> "string", "float64[<=3]" -> "float64[]", "pkg/msg/T" -> "pkg/T": bounds are
/// checks on the writer's side, the encoding of a bounded field is the unbounded one.
std::string unbounded(std::string_view type) {
  std::string t = ros1_type_name(type);
  if (const auto b = t.find("[<="); b != std::string::npos) t = t.substr(0, b) + "[]";
  if (const auto b = t.find("<="); b != std::string::npos) {
    const auto bracket = t.find('[', b);
    t = t.substr(0, b) + (bracket == std::string::npos ? "" : t.substr(bracket));
  }
  return t;
}

/// One line of ros2msg as the ROS 1 parser reads it: constants and defaults dropped.
std::string ros1_line(std::string_view raw, std::size_t line_no,
                      const std::filesystem::path& source) {
  std::string_view line = trim(raw);
  if (line.starts_with("MSG:")) return "MSG: " + ros1_type_name(trim(line.substr(4)));
  if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
    line = trim(line.substr(0, hash));
  const std::size_t space = line.find_first_of(" \t");
  if (line.empty() || line.find_first_not_of('=') == std::string_view::npos ||
      space == std::string_view::npos)
    return std::string(line);  // a separator, blank, or malformed: the parser reports it
  const std::string_view type = line.substr(0, space);
  const std::string_view rest = trim(line.substr(space));
  const std::size_t name_end = rest.find_first_of(" \t=");
  const std::string_view name = rest.substr(0, name_end);
  if (name_end != std::string_view::npos && trim(rest.substr(name_end)).starts_with('='))
    return {};  // a constant: not serialized
  if (type.starts_with("wstring"))
    throw InputError(source, "message definition " + at_line(line_no),
                     "wstring field '" + std::string(name) + "' is not supported");
  return unbounded(type) + " " + std::string(name);
}

bool is_builtin_interface(const std::string& type) {
  return type.starts_with("builtin_interfaces/");
}

std::string_view short_name(std::string_view type) {
  const std::size_t slash = type.rfind('/');
  return slash == std::string_view::npos ? type : type.substr(slash + 1);
}

class Conformance {
 public:
  Conformance(const MsgDefinition& got, const MsgDefinition& wanted,
              const std::filesystem::path& source)
      : got_(got), wanted_(wanted), source_(source) {}

  void check(const MsgType& g, const MsgType& w, const std::string& prefix, int depth) const {
    if (depth > kMaxDepth) fail("types nest deeper than " + std::to_string(kMaxDepth));
    for (std::size_t i = 0; i < w.fields.size(); ++i) {
      const MsgField& wf = w.fields[i];
      const std::string path = prefix + wf.name;
      if (i >= g.fields.size() || g.fields[i].name != wf.name)
        fail("field '" + path + "' is missing" +
             (i < g.fields.size() ? " (found '" + g.fields[i].name + "' in its place)" : ""));
      const MsgField& gf = g.fields[i];
      const bool nested = wf.type.find('/') != std::string::npos && !is_builtin_interface(wf.type);
      if (gf.array != wf.array ||
          (nested ? short_name(gf.type) != short_name(wf.type) : gf.type != wf.type))
        fail("field '" + path + "' is a " + describe(gf) + ", not a " + describe(wf));
      if (!nested) continue;
      const MsgType* gt = got_.find(gf.type);
      const MsgType* wt = wanted_.find(wf.type);
      if (!gt) fail("type '" + gf.type + "' of field '" + path + "' is not defined");
      if (wt) check(*gt, *wt, path + ".", depth + 1);
    }
    if (g.fields.size() > w.fields.size())
      fail("unexpected field '" + prefix + g.fields[w.fields.size()].name + "'");
  }

 private:
  const MsgDefinition &got_, &wanted_;
  const std::filesystem::path& source_;

  static std::string describe(const MsgField& f) {
    std::string s = f.type;
    if (f.array >= 0)
      s.append(1, '[').append(f.array > 0 ? std::to_string(f.array) : "").append(1, ']');
    return s;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(source_, "message definition", what);
  }
};

}  // namespace

std::string ros1_type_name(std::string_view ros2_type) {
  std::string t(ros2_type);
  if (const auto at = t.find("/msg/"); at != std::string::npos) t.erase(at, 4);
  return t;
}

MsgDefinition parse_ros2_definition(std::string_view text, std::string_view ros1_type,
                                    const std::filesystem::path& source) {
  std::string ros1;
  for_each_line(text, [&](std::string_view line, std::size_t line_no) {
    ros1 += ros1_line(line, line_no, source);
    ros1 += '\n';
  });
  return parse_msg_definition(ros1, ros1_type, source);
}

void check_conforms(const MsgDefinition& got, const MsgDefinition& wanted,
                    const std::filesystem::path& source) {
  Conformance(got, wanted, source).check(got.types.front(), wanted.types.front(), "", 0);
}

}  // namespace uavtrack::detail
